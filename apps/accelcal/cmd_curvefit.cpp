// `accelcal curvefit FILE --x COL --y COL --degree N`: polynomial least squares of two columns.
#include "accelcal/analysis/curvefit.hpp"
#include "accelcal/analysis/curvefit_json.hpp"
#include "accelcal/analysis/curvefit_text.hpp"
#include "accelcal/analysis/tables.hpp"
#include "commands.hpp"

namespace accelcal::cli {

namespace {

struct CurvefitArgs : analysis::ColumnFitOptions {
  bool json = false;
  bool new_observation = false;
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
  return analysis::print_column_fit(std::cout, a, cf, a.new_observation) ? 0 : 1;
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
