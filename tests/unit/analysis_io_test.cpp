// The analysis layer's inputs and outputs: a stored run with (or without) its plan, a CSV as
// imported runs and back, the Allan analysis of a record, and the JSON written from the typed
// results.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <random>
#include <sstream>
#include <string>

#include "accelcal/analysis/allan.hpp"
#include "accelcal/analysis/allan_json.hpp"
#include "accelcal/analysis/analysis_json.hpp"
#include "accelcal/analysis/calibration.hpp"
#include "accelcal/analysis/calibration_json.hpp"
#include "accelcal/analysis/curvefit.hpp"
#include "accelcal/analysis/curvefit_json.hpp"
#include "accelcal/analysis/tempco.hpp"
#include "accelcal/analysis/tempco_json.hpp"
#include "accelcal/campaign/stored_report_json.hpp"
#include "accelcal/campaign/stored_run.hpp"
#include "accelcal/core/file.hpp"
#include "accelcal/io/tumble_data.hpp"
#include "accelcal/store/store.hpp"
#include "error_message.hpp"
#include "scratch.hpp"

namespace accelcal::campaign {
namespace {

using namespace analysis;

std::string source(const std::string& relative) {
  return std::string(ACCELCAL_SOURCE_DIR) + "/" + relative;
}

const calibration::Catalogue& catalogue() {
  static const calibration::Catalogue c(source("catalogue"));
  return c;
}

// examples/long-form/sn1042.csv: 3 runs of 4 positions, 3 samples each.
TEST(StoredRun, AnImportedRunReadsAsItsFileAndAsksForItsPlan) {
  const std::string csv = source("examples/long-form/sn1042.csv");
  const std::string text = file::read_text(csv);
  const std::string db_path = testing::scratch_path("stored-run.db");
  std::filesystem::remove(db_path);
  store::Store db(db_path, store::Access::create);
  const auto runs = imported_runs(csv, text, file::sha256_hex(text));
  ASSERT_EQ(runs.size(), 1u);  // one unit
  EXPECT_EQ(runs[0].readings.size(), 36u);
  const long id = db.import_runs(runs).at(0);

  const StoredRun stored = load_stored_run(db, id, catalogue());
  EXPECT_FALSE(stored.plan);
  const io::TumbleData file_data = io::read_tumble_csv_file(csv);
  ASSERT_EQ(stored.data.runs.size(), file_data.runs.size());
  for (std::size_t r = 0; r < file_data.runs.size(); ++r) {
    ASSERT_EQ(stored.data.runs[r].positions.size(), 4u);
    for (std::size_t p = 0; p < 4; ++p) {
      EXPECT_NEAR(stored.data.runs[r].positions[p].mean_output,
                  file_data.runs[r].positions[p].mean_output, 1e-15);
      EXPECT_EQ(stored.data.runs[r].positions[p].samples, 3u);
    }
  }
  // No plan stored: asked for, naming the run and where it came from.
  const std::string message = testing::error_message([&] { plan_of(stored, db.path()); });
  EXPECT_NE(message.find("run " + std::to_string(id) + " has no plan stored"), std::string::npos)
      << message;
  EXPECT_NE(message.find("sn1042.csv"), std::string::npos) << message;
  // A plan given replaces it, and says so.
  const StoredRun with_plan =
      load_stored_run(db, id, catalogue(), source("examples/yu-xiong-2018/plan.toml"));
  EXPECT_TRUE(with_plan.plan_overridden);
  ASSERT_TRUE(with_plan.plan);
  EXPECT_DOUBLE_EQ(plan_of(with_plan, db.path()).resistor_ohm, 500.0);
  // Exported again, the CSV reads back as the stored data.
  std::istringstream again(run_csv(db, id));
  const io::TumbleData back = io::read_tumble_csv(again, "exported.csv");
  ASSERT_EQ(back.runs.size(), 3u);
  EXPECT_NEAR(back.runs[2].positions[1].mean_output, file_data.runs[2].positions[1].mean_output,
              1e-15);
  // An unknown run is named.
  EXPECT_NE(testing::error_message([&] { load_stored_run(db, 99, catalogue()); }).find("no run 99"),
            std::string::npos);
}

// White noise of sigma 1 at 1 Hz: its overlapping Allan deviation at tau is 1/sqrt(tau)
// (IEEE 1139 / [IEEE952]: for white FM noise sigma_y(tau) = sigma / sqrt(tau / tau0)).
TEST(AllanFileResult, WhiteNoiseFallsAsOneOverRootTau) {
  const std::string path = testing::scratch_path("white.csv");
  {
    std::ofstream out(path);
    out << "y\n";
    std::mt19937_64 rng(7);
    std::normal_distribution<double> n(0.0, 1.0);
    for (int i = 0; i < 20000; ++i) out << n(rng) << '\n';
  }
  AllanFileOptions r;
  r.file = path;
  r.rate_hz = 1.0;
  r.taus = "1,16,256";
  const AllanFileResult a = analyse_allan(r);
  ASSERT_EQ(a.points.size(), 3u);
  EXPECT_EQ(a.samples, 20000u);
  // 15 %: at tau = 256 s the overlapping estimate has about 20000 / 256 = 78 degrees of freedom
  // ([Riley2008] Table 5), a relative standard deviation of 1 / sqrt(2 x 78) = 8 %: two of them.
  for (const auto& p : a.points) {
    EXPECT_NEAR(p.deviation, 1.0 / std::sqrt(p.tau_s), 0.15 / std::sqrt(p.tau_s)) << p.tau_s;
  }
  const Json j = allan_json(r, a);
  EXPECT_EQ(j["points"].size(), 3u);
  EXPECT_EQ(j["samples"], 20000);
  // A tau that is not a whole number of samples is refused, in the library's words.
  r.taus = "1.5";
  const std::string message = testing::error_message([&] { analyse_allan(r); });
  EXPECT_NE(message.find("taus: '1.5'"), std::string::npos) << message;
  EXPECT_EQ(message.find("--"), std::string::npos) << message;
}

// The fit document carries what the typed result holds: per set point, one run's U and the
// mean's U, and the warnings.
TEST(AnalysisJson, FitDocumentCarriesTheSummariesUncertainties) {
  const auto plan = calibration::read_plan(source("examples/yu-xiong-2018/plan.toml"), catalogue());
  const auto data = io::read_tumble_csv_file(source("examples/long-form/sn1042.csv"));
  const CalibrationResult a = analyse(data, &plan, {});
  const Json doc = fit_document(data, a);
  ASSERT_EQ(doc["summaries"].size(), a.fit.summaries.size());
  for (std::size_t i = 0; i < a.fit.summaries.size(); ++i) {
    const auto& s = a.fit.summaries[i];
    const auto& j = doc["summaries"][i];
    EXPECT_EQ(j["quantity"], s.quantity);
    EXPECT_EQ(j["one_run"]["expanded_uncertainty"].get<double>(), s.one_run->expanded_uncertainty);
    EXPECT_EQ(j["mean_uncertainty"]["expanded_uncertainty"].get<double>(),
              s.mean->expanded_uncertainty);
    EXPECT_EQ(j["mean_uncertainty"]["random_basis"], to_string(s.mean->random_basis));
    EXPECT_NEAR(j["temperature_C"].get<double>(), *s.temperature_C, 0.0);
  }
  EXPECT_EQ(doc["warnings"].size(), a.fit.warnings.size());
  const Json budget = budget_document(plan, catalogue(), a);
  EXPECT_EQ(budget["runs"].size(), 3u);
  EXPECT_FALSE(budget.contains("unit_monte_carlo"));  // no Monte Carlo was asked for
}

}  // namespace
}  // namespace accelcal::campaign

namespace accelcal::campaign {
namespace {

using namespace analysis;

// A straight line through (0, 1), (1, 3), (2, 5): B0 = 1, B1 = 2 exactly, no residual.
TEST(ColumnFit, TwoColumnsOfAFile) {
  const std::string path = testing::scratch_path("line.csv");
  {
    std::ofstream out(path);
    out << "t,v\n0,1\n1,3\n2,5\n";
  }
  ColumnFitOptions r;
  r.file = path;
  r.x = "t";
  r.y = "v";
  const ColumnFit f = fit_columns(r);
  ASSERT_TRUE(f.fit.usable);
  EXPECT_EQ(f.n, 3u);
  EXPECT_NEAR(f.fit.coefficients[0], 1.0, 1e-12);
  EXPECT_NEAR(f.fit.coefficients[1], 2.0, 1e-12);
  EXPECT_EQ(column_fit_json(r, f)["coefficients"].size(), 2u);
  r.x = "time";
  const std::string message = testing::error_message([&] { fit_columns(r); });
  EXPECT_NE(message.find("no column 'time' (x); the columns are: t, v"), std::string::npos)
      << message;
}

// A file imported as `accelcal db import` does: checked whole before any database is touched,
// and its content stored once unless asked again. examples/long-form/sn1042.csv: one unit, 36
// readings; examples/yu-xiong-2018/table1.csv is the wide form in mV, which import refuses.
TEST(StoredRun, AFileIsCheckedWholeThenStoredOnce) {
  ImportOptions request;
  request.file = source("examples/long-form/sn1042.csv");
  request.plan = source("examples/yu-xiong-2018/plan.toml");
  const CheckedImport checked = check_import(request, catalogue());
  EXPECT_EQ(checked.sha256, file::sha256_hex(file::read_text(request.file)));
  ASSERT_EQ(checked.runs.size(), 1u);
  EXPECT_EQ(checked.runs[0].readings.size(), 36u);
  EXPECT_EQ(checked.runs[0].run.plan_text, file::read_text(request.plan));

  ImportOptions wide;
  wide.file = source("examples/yu-xiong-2018/table1.csv");
  const std::string message = testing::error_message([&] { check_import(wide, catalogue()); });
  EXPECT_NE(message.find("import takes the long form with voltage outputs"), std::string::npos)
      << message;
  EXPECT_NE(message.find("table1.csv:1"), std::string::npos) << message;

  const std::string db_path = testing::scratch_path("import-once.db");
  std::filesystem::remove(db_path);
  store::Store db(db_path, store::Access::create);
  const std::vector<long> first = store_import(db, checked, false);
  ASSERT_EQ(first.size(), 1u);
  const std::string again = testing::error_message([&] { store_import(db, checked, false); });
  EXPECT_NE(again.find("imported before, as run " + std::to_string(first[0])), std::string::npos)
      << again;
  EXPECT_EQ(db.runs().size(), 1u);  // nothing stored by the refusal
  EXPECT_EQ(store_import(db, checked, true).size(), 1u);
  EXPECT_EQ(db.runs().size(), 2u);
}

// The results a complete run stores when it ends (what `accelcal run` does, for any front end):
// examples/long-form/sn1042.csv stored as run under the seed's plan (R = 500 ohm, as the file's
// header says it was made), its header's K1 = 1.2 mA/g.
TEST(StoredRun, AFinishedRunStoresItsFitAndBudget) {
  const std::string csv = source("examples/long-form/sn1042.csv");
  const std::string text = file::read_text(csv);
  const std::string db_path = testing::scratch_path("finished-run.db");
  std::filesystem::remove(db_path);
  store::Store db(db_path, store::Access::create);
  auto runs = imported_runs(csv, text, file::sha256_hex(text));
  ASSERT_EQ(runs.size(), 1u);
  const long without_plan = db.import_runs(runs).at(0);
  runs[0].run.plan_text = file::read_text(source("examples/yu-xiong-2018/plan.toml"));
  const long id = db.import_runs(runs).at(0);

  const FinishedRun done = store_finished_run(db, id, catalogue());
  EXPECT_FALSE(done.static_test);
  ASSERT_TRUE(done.calibration);
  EXPECT_TRUE(done.usable());
  EXPECT_DOUBLE_EQ(done.plan().resistor_ohm, 500.0);
  ASSERT_EQ(done.calibration->fit.fits.size(), 3u);
  // 1.2e-5 mA/g (10 ppm): the file's 0.5 uV noise is under 1 ppm of the 600 mV outputs, and
  // the seed plan's theta0 differs from the file's by well under a milliradian (cos, 1e-7).
  for (const auto& f : done.calibration->fit.fits) {
    EXPECT_NEAR(reported_value(f.result, 0), 1.2, 1.2e-5) << "run " << f.run;
  }
  // Stored with the run: the fit as its document, the four-point runs' budget; no turn-on.
  EXPECT_EQ(db.result(id, "fit"), done.fit.dump());
  const auto budget = db.result(id, "budget");
  ASSERT_TRUE(budget);
  EXPECT_FALSE(budget->empty());
  EXPECT_FALSE(db.result(id, "turn_on_repeatability"));
  EXPECT_TRUE(done.turn_on.is_null());
  // A run without a plan is refused, naming the run, and nothing is stored with it.
  const std::string message =
      testing::error_message([&] { store_finished_run(db, without_plan, catalogue()); });
  EXPECT_NE(message.find("run " + std::to_string(without_plan) + " has no plan stored"),
            std::string::npos)
      << message;
  EXPECT_FALSE(db.result(without_plan, "fit"));
}

// A report's usability: its static test's verdict, else every fitted run's.
TEST(ReportParts, UsableWhenItsTestOrEveryFitIs) {
  ReportParts p;
  EXPECT_FALSE(p.usable());  // no results at all
  p.fit = Json{{"fits", Json::array({Json{{"usable", true}}, Json{{"usable", true}}})}};
  EXPECT_TRUE(p.usable());
  p.fit["fits"][1]["usable"] = false;
  EXPECT_FALSE(p.usable());
  p.fit = nullptr;
  p.static_key = "warm_up";
  p.static_test = Json{{"usable", true}};
  EXPECT_TRUE(p.usable());
  p.static_test["usable"] = false;
  EXPECT_FALSE(p.usable());
}

// `accelcal report --data FILE --plan PLAN --allan RECORD`: the parts of Table 1 under the seed
// plan (its 16 runs, usable, with the station budget) and the record's Allan section.
TEST(ReportParts, OfAFileUnderItsPlanWithAnAllanRecord) {
  const std::string plan_file = source("examples/yu-xiong-2018/plan.toml");
  const calibration::Plan plan = calibration::read_plan(plan_file, catalogue());
  const io::TumbleData data = io::read_tumble_csv_file(source("examples/yu-xiong-2018/table1.csv"));
  ReportOptions o;
  o.monte_carlo_trials = 10000;
  const ReportParts p = file_report_parts(plan, plan_file, data, catalogue(), o);
  EXPECT_EQ(p.source, data.file + " under the plan " + plan_file);
  EXPECT_EQ(p.identification["plan"], plan_file);
  EXPECT_EQ(p.fit["fits"].size(), 16u);
  EXPECT_FALSE(p.budget.is_null());
  EXPECT_TRUE(p.usable());

  AllanFileOptions r;
  r.file = source("examples/allan/static-100hz.csv");
  r.rate_hz = 100.0;
  const Json allan = report_allan_section(r);
  EXPECT_EQ(allan["record_unit"], "record unit");
  EXPECT_FALSE(allan["points"].empty());
  r.unit = "V";
  EXPECT_EQ(report_allan_section(r)["record_unit"], "V");
}

// examples/long-form/sn3003-temperature.csv (its header): K1 = 1.2 mA/g (1 + 40e-6 (T - 25) +
// 0.2e-6 (T - 25)^2), so a quadratic's slope at 25 degC is 40 ppm/degC of K1 and K0's 2 ug/degC.
TEST(Tempco, CoefficientsOfTheSyntheticCampaign) {
  const auto data = io::read_tumble_csv_file(source("examples/long-form/sn3003-temperature.csv"));
  FitOptions s;
  s.resistance_ohm = 500.0;
  TempcoOptions o;
  o.degree = 2;
  const auto units = temperature_curves(data, fit_tumble_data(data, s), o);
  ASSERT_EQ(units.size(), 1u);
  const auto& u = units[0];
  ASSERT_TRUE(u.k1.usable);
  // 1 ppm/degC: the file's 0.5 uV reading noise on 600 mV is 1 ppm of K1 per run, over a 40 degC
  // span with 8 runs that is well under 1 ppm/degC of slope.
  const auto tc = relative_slope(u.k1);
  ASSERT_TRUE(tc);
  EXPECT_NEAR(tc->per_C, 40e-6, 1e-6);
  EXPECT_GT(tc->u_per_C, 0.0);
  EXPECT_LT(tc->u_per_C, 1e-6);
  EXPECT_NEAR(u.k0.slope_per_C, 2.0, 0.1);
  const Json j = tempco_json(data.file, o, units);
  ASSERT_EQ(j["units"].size(), 1u);
  // The JSON's ppm/degC is this coefficient, to the bit.
  EXPECT_EQ(j["units"][0]["scale_factor_tc_ppm_per_C"].get<double>(), tc->per_C * 1e6);
  fit::TemperatureCurve unusable = u.k1;
  unusable.usable = false;
  EXPECT_FALSE(relative_slope(unusable));
}

}  // namespace
}  // namespace accelcal::campaign

namespace accelcal::campaign {
namespace {

using namespace analysis;

// [JCGM101] 9.2.2 (examples/uncertainty/jcgm101-9.2-additive-normal.toml): Y = X1 + X2 + X3 + X4,
// each N(0, 1): u(y) = 2.00 by the GUM and by Monte Carlo (10^5 trials: within 1 %).
TEST(ModelEvaluation, GumAndMonteCarloOfAModelFile) {
  const auto model =
      uncertainty::read_model_file(source("examples/uncertainty/jcgm101-9.2-additive-normal.toml"));
  uncertainty::MonteCarloOptions mc;
  mc.trials = 100000;
  const ModelEvaluation e = evaluate_model(model, model.options, mc);
  ASSERT_EQ(e.guf.outputs.size(), 1u);
  EXPECT_NEAR(e.guf.outputs[0].std_uncertainty, 2.0, 1e-12);
  ASSERT_TRUE(e.monte_carlo);
  // 0.02: the sample standard deviation of 10^5 normal trials scatters by 2 / sqrt(2 x 10^5)
  // = 0.0045, so this is four of those.
  EXPECT_NEAR(e.monte_carlo->outputs[0].std_uncertainty, 2.0, 0.02);
  EXPECT_FALSE(evaluate_model(model, model.options, std::nullopt).monte_carlo);
}

}  // namespace
}  // namespace accelcal::campaign
