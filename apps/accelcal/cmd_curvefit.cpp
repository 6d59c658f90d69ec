// `accelcal curvefit FILE --x COL --y COL --degree N`: polynomial least squares of two columns.
#include <fmt/format.h>

#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "accelcal/fit/polynomial.hpp"
#include "accelcal/io/csv.hpp"
#include "commands.hpp"
#include "text_table.hpp"

namespace accelcal::cli {

namespace {

struct CurvefitArgs {
  std::string file;
  std::string x;
  std::string y;
  int degree = 1;
  std::string weights;
  bool json = false;
  std::string encoding;
};

std::vector<double> column(const io::CsvTable& t, const std::string& name, const char* option) {
  const int c = t.column_index(name);
  if (c < 0) {
    std::string list;
    for (const auto& f : t.header.fields) list += (list.empty() ? "" : ", ") + f.text;
    throw Error("no column '" + name + "' (" + option + "); the columns are: " + list,
                SourceLocation{t.file, t.header.line, 1, name});
  }
  std::vector<double> v;
  for (const auto& row : t.rows) v.push_back(io::parse_number(t, row, static_cast<std::size_t>(c)));
  return v;
}

int run_curvefit(const CurvefitArgs& a) {
  const io::CsvTable t = io::read_csv_file(a.file, a.encoding);
  if (t.rows.empty()) {
    throw Error("no data rows after the header", SourceLocation{t.file, t.header.line + 1, 1, ""});
  }
  const auto x = column(t, a.x, "--x");
  const auto y = column(t, a.y, "--y");
  std::optional<std::vector<double>> u;
  if (!a.weights.empty()) {
    u = column(t, a.weights, "--weights");
    for (std::size_t i = 0; i < u->size(); ++i) {
      if (!((*u)[i] > 0.0)) {
        throw Error("an uncertainty of y must be > 0",
                    t.where(t.rows[i], static_cast<std::size_t>(t.column_index(a.weights))));
      }
    }
  }
  const auto f = about_file(a.file, [&] {
    return u ? fit::fit_polynomial(x, y, a.degree, std::span<const double>(*u))
             : fit::fit_polynomial(x, y, a.degree);
  });
  if (a.json) {
    nlohmann::ordered_json coefficients = nlohmann::ordered_json::array();
    for (std::size_t j = 0; j < f.coefficients.size(); ++j) {
      coefficients.push_back({{"name", "B" + std::to_string(j)},
                              {"value", f.coefficients[j]},
                              {"std_uncertainty", f.std_uncertainty[j]}});
    }
    nlohmann::ordered_json cov = nlohmann::ordered_json::array();
    for (Eigen::Index i = 0; i < f.covariance.rows(); ++i) {
      nlohmann::ordered_json row = nlohmann::ordered_json::array();
      for (Eigen::Index j = 0; j < f.covariance.cols(); ++j) row.push_back(f.covariance(i, j));
      cov.push_back(std::move(row));
    }
    nlohmann::ordered_json j{
        {"file", a.file},
        {"x", a.x},
        {"y", a.y},
        {"degree", a.degree},
        {"n", x.size()},
        {"dof", f.dof},
        {"weighted", f.weighted},
        {"usable", f.usable},
        {"reason", f.usable ? nlohmann::ordered_json(nullptr) : nlohmann::ordered_json(f.reason)},
        {"coefficients", std::move(coefficients)},
        {"covariance", std::move(cov)},
        {"residual_std", f.residual_std},
        {"condition", f.condition},
        {"warnings", f.warnings}};
    std::cout << std::setw(2) << j << '\n';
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
      x.size(), f.dof, f.residual_std, f.condition);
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
  cmd->add_flag("--json", args->json, "Write JSON (docs/json.md) instead of tables");
  cmd->add_option(
      "--encoding", args->encoding,
      "The data file's character encoding if not UTF-8 (an iconv name: gbk, latin1, ...)");
  cmd->footer(
      "Example:\n"
      "  accelcal curvefit tests/reference/data/nist-strd/pontius.csv --x x --y y --degree 2\n"
      "  accelcal curvefit calibration.csv --x input_g --y output_V --degree 3 --json");
  cmd->callback([args, &action] { action = [args] { return run_curvefit(*args); }; });
}

}  // namespace accelcal::cli
