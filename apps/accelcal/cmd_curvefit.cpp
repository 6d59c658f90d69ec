// `accelcal curvefit FILE --x COL --y COL --degree N`: polynomial least squares of two columns.
#include <fmt/format.h>

#include <iomanip>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include "accelcal/analysis/curvefit.hpp"
#include "accelcal/analysis/curvefit_json.hpp"
#include "accelcal/analysis/tables.hpp"
#include "accelcal/core/rounding.hpp"
#include "accelcal/io/text_table.hpp"
#include "commands.hpp"
#include "json_output.hpp"
#include "table_output.hpp"

namespace accelcal::cli {

namespace {

struct CurvefitArgs : analysis::ColumnFitOptions {
  bool json = false;
  bool new_observation = false;
  TableOutputArgs tables;
};

// The coefficients' correlation matrix, three decimals (GUM H.3 states r = -0.930).
void print_correlation(const Eigen::MatrixXd& r) {
  io::TextTable t;
  t.column("r", io::TextTable::Align::left);
  for (Eigen::Index j = 0; j < r.cols(); ++j) t.column("B" + std::to_string(j));
  for (Eigen::Index i = 0; i < r.rows(); ++i) {
    std::vector<std::string> row{"B" + std::to_string(i)};
    for (Eigen::Index j = 0; j < r.cols(); ++j) row.push_back(fmt::format("{:.3f}", r(i, j)));
    t.row(std::move(row));
  }
  std::cout << "\nCorrelation of the coefficients:\n";
  t.print(std::cout);
}

// The curve at the x asked for: y with its u (two digits, y to its place, JCGM 100 7.2.6).
void print_predictions(const CurvefitArgs& a, const std::vector<fit::Prediction>& predictions) {
  if (predictions.empty()) return;
  io::TextTable t;
  t.column(a.x).column(a.y).column("u");
  if (a.new_observation) t.column("u of a new observation");
  for (const auto& p : predictions) {
    const rounding::RoundedResult r = rounding::round_result(p.value, p.std_uncertainty);
    std::vector<std::string> row{fmt::format("{:g}", p.x), r.value, r.uncertainty};
    if (a.new_observation) {
      row.push_back(p.new_observation_std_uncertainty
                        ? rounding::uncertainty_text(*p.new_observation_std_uncertainty)
                        : "— (weighted fit)");
    }
    t.row(std::move(row));
  }
  std::cout << "\nPredicted (u from the coefficients' covariance, JCGM 100 eq. 13):\n";
  t.print(std::cout);
}

int run_curvefit(CurvefitArgs a) {
  a.tables.inputs = {a.file};
  check_table_outputs(a.tables);
  const analysis::ColumnFit cf = analysis::fit_columns(a);
  const fit::PolynomialFit& f = cf.fit;
  if ((a.tables.csv || !a.tables.xlsx.empty()) && !f.usable) {
    // A failed check, as with --json: exit 1, and no table.
    std::cerr << "accelcal curvefit: " << a.file << ": the fit is not usable: " << f.reason << '\n';
    return 1;
  }
  if (write_table_outputs(a.tables, {analysis::curvefit_table(cf)})) return 0;
  if (a.json) {
    print_json(analysis::column_fit_json(a, cf));
    return f.usable ? 0 : 1;
  }
  const std::string x = a.x0 == 0.0 ? a.x : "(" + a.x + " - " + fmt::format("{:g}", a.x0) + ")";
  std::cout << "accelcal curvefit: " << a.file << ", " << a.y << " = B0 + B1 " << x
            << (a.degree > 1 ? " + ... + B" + std::to_string(a.degree) + " " + x + "^" +
                                   std::to_string(a.degree)
                             : "")
            << (f.weighted ? ", weighted by 1/u(" + a.y + ")^2" : "") << "\n\n";
  if (!f.usable) {
    std::cout << "  not usable: " << f.reason << '\n';
    return 1;
  }
  io::TextTable table;
  table.column("coefficient", io::TextTable::Align::left)
      .column("value")
      .column("std. uncertainty");
  for (std::size_t j = 0; j < f.coefficients.size(); ++j) {
    table.row({"B" + std::to_string(j), fmt::format("{:.15g}", f.coefficients[j]),
               fmt::format("{:.6g}", f.std_uncertainty[j])});
  }
  table.print(std::cout);
  std::cout << fmt::format(
      "\n  n = {}, dof = {}, residual standard deviation = {:.6g}, condition of the "
      "scaled design = {:.3g}\n",
      cf.n, f.dof, f.residual_std, f.condition);
  for (const auto& w : f.warnings) std::cout << "  warning: " << w << '\n';
  if (f.coefficients.size() > 1) print_correlation(cf.correlation);
  print_predictions(a, cf.predictions);
  return 0;
}

}  // namespace

void add_curvefit_command(CLI::App& app, Action& action) {
  auto args = std::make_shared<CurvefitArgs>();
  CLI::App* cmd =
      app.add_subcommand("curvefit", "Polynomial least squares of one column on another");
  cmd->add_option("FILE", args->file, "CSV with a header line")->required();
  cmd->add_option("--x", args->x, "Column of the independent variable")->required();
  cmd->add_option("--y", args->y, "Column of the dependent variable")->required();
  cmd->add_option("--degree", args->degree, "Degree of the polynomial (default 1)")
      ->check(CLI::Range(0, 20));
  cmd->add_option(
      "--weights", args->weights,
      "Column of the standard uncertainty of each y: weighted fit, covariance from them");
  cmd->add_option("--x0", args->x0,
                  "Fit in x - x0 (GUM H.3's t0): the coefficients are those about x0");
  cmd->add_option("--at", args->at, "x at which to predict y with its uncertainty (repeatable)")
      ->allow_extra_args(false);
  cmd->add_flag("--new-observation", args->new_observation,
                "With --at: also the u of one new observation there (covariance and residuals)");
  auto* json = cmd->add_flag("--json", args->json, "Write JSON (docs/json.md) instead of tables");
  add_table_output_options(cmd, args->tables, json, "one row per coefficient");
  cmd->add_option(
      "--encoding", args->encoding,
      "The data file's character encoding if not UTF-8 (an iconv name: gbk, latin1, ...)");
  cmd->footer(
      "Example:\n"
      "  accelcal curvefit tests/reference/data/nist-strd/pontius.csv --x x --y y --degree 2\n"
      "  accelcal curvefit tests/reference/data/nist-strd/wampler1.csv --x x --y y --degree 5 "
      "--json\n"
      "  accelcal curvefit tests/reference/data/gum-h3-thermometer.csv --x t_C --y b_C --x0 20 "
      "--at 30");
  cmd->callback([args, &action] { action = [args] { return run_curvefit(*args); }; });
}

}  // namespace accelcal::cli
