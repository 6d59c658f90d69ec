// `accelcal curvefit FILE --x COL --y COL --degree N`: polynomial least squares of two columns.
#include <fmt/format.h>

#include <iomanip>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include "accelcal/analysis/curvefit.hpp"
#include "accelcal/analysis/tables.hpp"
#include "commands.hpp"
#include "json_output.hpp"
#include "table_output.hpp"
#include "text_table.hpp"

namespace accelcal::cli {

namespace {

struct CurvefitArgs : analysis::ColumnFitRequest {
  bool json = false;
  TableOutputArgs tables;
};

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
  std::cout << "accelcal curvefit: " << a.file << ", " << a.y << " = B0 + B1 " << a.x
            << (a.degree > 1 ? " + ... + B" + std::to_string(a.degree) + " " + a.x + "^" +
                                   std::to_string(a.degree)
                             : "")
            << (f.weighted ? ", weighted by 1/u(" + a.y + ")^2" : "") << "\n\n";
  if (!f.usable) {
    std::cout << "  not usable: " << f.reason << '\n';
    return 1;
  }
  TextTable table;
  table.column("coefficient", TextTable::Align::left).column("value").column("std. uncertainty");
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
  auto* json = cmd->add_flag("--json", args->json, "Write JSON (docs/json.md) instead of tables");
  add_table_output_options(cmd, args->tables, json, "one row per coefficient");
  cmd->add_option(
      "--encoding", args->encoding,
      "The data file's character encoding if not UTF-8 (an iconv name: gbk, latin1, ...)");
  cmd->footer(
      "Example:\n"
      "  accelcal curvefit tests/reference/data/nist-strd/pontius.csv --x x --y y --degree 2\n"
      "  accelcal curvefit tests/reference/data/nist-strd/wampler1.csv --x x --y y --degree 5 "
      "--json");
  cmd->callback([args, &action] { action = [args] { return run_curvefit(*args); }; });
}

}  // namespace accelcal::cli
