#include "accelcal/history/unit_history.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <optional>
#include <string>

#include "accelcal/analysis/analysis_json.hpp"
#include "accelcal/analysis/calibration.hpp"
#include "accelcal/campaign/stored_run.hpp"
#include "accelcal/core/error.hpp"
#include "accelcal/core/text.hpp"
#include "accelcal/core/utc.hpp"
#include "accelcal/core/version.hpp"
#include "accelcal/history/history_json.hpp"
#include "accelcal/store/unit_names.hpp"

namespace accelcal::history {

namespace {

using Json = nlohmann::ordered_json;

std::string last_reading_utc(const store::Store& db, long run_id) {
  std::string last;
  for (const auto& r : db.readings(run_id)) last = std::max(last, r.time_utc);
  return last;
}

// Names compared as they are kept now (NFC, trimmed): runs stored before names were normalised
// where they enter join their unit's history.
bool same_name(const std::string& stored, const std::string& serial) {
  return stored == serial || text::normalise_name(stored).value == serial;
}

bool is_of_unit(const campaign::StoredRun& run, const std::string& serial) {
  if (same_name(run.record.unit, serial)) return true;
  return run.plan && run.plan->item && same_name(run.plan->item->serial, serial);
}

// The serial asked for, as serials are kept.
std::string normalised_serial(const std::string& serial) {
  const text::Name n = text::normalise_name(serial);
  if (!n.problem.empty()) {
    throw Error("the serial \"" + text::printable(serial) +
                "\" is not a usable name: " + n.problem + " (write it as printable text)");
  }
  return n.value;
}

// Other spellings of the unit's name in the database, differing only by case, width or white
// space: possibly the same unit, whose runs this history would then leave out.
std::vector<std::string> lookalikes_of(const store::Store& db, const std::string& serial) {
  std::vector<std::string> out;
  const std::string key = text::name_key(serial);
  for (const auto& group : store::lookalike_units(db.runs())) {
    const auto& s = group.spellings;
    const bool ours = std::any_of(s.begin(), s.end(), [&](const store::UnitSpelling& u) {
      return text::name_key(u.unit) == key;
    });
    if (ours) out.push_back(store::describe(group));
  }
  return out;
}

// Calibrations at room temperature differ by a degree or so from one year to the next; set
// points within this of a history's first are the same set point (as a fit groups runs).
constexpr double kSetPointTolerance_C = 2.0;

// The history of `coefficient` at `temperature_C` among `all`, begun if there is none yet.
CoefficientHistory& history_of(std::vector<CoefficientHistory>& all, model::Coefficient coefficient,
                               const std::optional<double>& temperature_C) {
  for (auto& h : all) {
    if (h.coefficient != coefficient || h.temperature_C.has_value() != temperature_C.has_value())
      continue;
    if (!temperature_C || std::abs(*h.temperature_C - *temperature_C) <= kSetPointTolerance_C)
      return h;
  }
  CoefficientHistory h;
  h.coefficient = coefficient;
  if (temperature_C) h.temperature_C = std::round(*temperature_C * 10.0) / 10.0;
  all.push_back(std::move(h));
  return all.back();
}

void add_points(const analysis::CalibrationResult& a, const Calibration& c,
                std::vector<CoefficientHistory>& all) {
  for (const auto& q : a.fit.summaries) {
    if (!q.coefficient || !q.mean || !(q.mean->expanded_uncertainty > 0.0)) continue;
    CoefficientHistory& h = history_of(all, *q.coefficient, q.temperature_C);
    Point p;
    p.run_id = c.run_id;
    p.date_utc = c.date_utc;
    p.value = q.summary.mean;
    p.expanded_uncertainty = q.mean->expanded_uncertainty;
    p.coverage_factor = q.mean->coverage_factor;
    for (const auto& part : q.mean->systematic_parts) {
      p.shared.push_back({part.source, part.contribution});
    }
    h.points.push_back(p);
  }
}

std::optional<calibration::ToleranceLimits> tolerance_of(const calibration::Plan& plan,
                                                         model::Coefficient c) {
  for (const auto& l : plan.limits) {
    if (l.coefficient == c) return l.limits;
  }
  return std::nullopt;
}

void choose_next_calibration(UnitHistory& h) {
  for (const auto& c : h.coefficients) {
    if (!c.interval.available) continue;
    if (h.next_calibration_utc.empty() || c.interval.next_date_utc < h.next_calibration_utc) {
      h.next_calibration_utc = c.interval.next_date_utc;
      h.next_calibration_basis =
          std::string(model::info(c.coefficient).name) +
          (c.interval.capped ? " (capped at the longest interval)"
                             : " reaching its " + c.interval.limit + " tolerance limit");
    }
  }
  if (h.next_calibration_utc.empty()) {
    h.next_calibration_basis = h.coefficients.empty() ? "no coefficient with an uncertainty"
                                                      : "no coefficient has an interval: " +
                                                            h.coefficients.front().interval.reason;
  }
}

std::string run_list(const std::vector<std::pair<Calibration, analysis::CalibrationResult>>& a,
                     const std::string& per) {
  std::string out;
  for (const auto& [c, unused] : a) {
    if (c.gravity_per == per) out += (out.empty() ? "" : ", ") + std::to_string(c.run_id);
  }
  return out;
}

// Coefficients per local g and per g_n are not one quantity: mixed, they are refused, or (when
// asked) those per local g are analysed again with the site gravity of the newest run per g_n.
void join_gravity_bases(UnitHistory& h,
                        std::vector<std::pair<Calibration, analysis::CalibrationResult>>& a,
                        std::vector<campaign::StoredRun>& runs, const HistoryOptions& options) {
  const std::string local = run_list(a, "local_g");
  const std::string standard = run_list(a, "g_n");
  if (local.empty() || standard.empty()) return;
  if (!options.convert_local_g) {
    throw Error("the calibrations of unit '" + h.serial + "' are per different g: run(s) " + local +
                " per local g (their plan does not state the site's gravity), run(s) " + standard +
                " per g_n. Give --convert-local-g to analyse the former again with "
                "the site gravity of the newest run per g_n (if they were made at that site)");
  }
  std::size_t newest = a.size();
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (a[i].first.gravity_per == "g_n" &&
        (newest == a.size() || a[i].first.date_utc >= a[newest].first.date_utc)) {
      newest = i;
    }
  }
  const gravity::SiteGravity site = runs[newest].plan->gravity;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (a[i].first.gravity_per != "local_g") continue;
    runs[i].plan->gravity = site;
    runs[i].plan->gravity_stated = true;
    a[i].first.gravity_per = "g_n";
    a[i].first.gravity = site;
    h.notes.push_back("run " + std::to_string(a[i].first.run_id) +
                      " (per local g) converted to per g_n with the site gravity of run " +
                      std::to_string(a[newest].first.run_id) + ": " + gravity::describe(site));
  }
}

}  // namespace

UnitHistory unit_history(const store::Store& db, const std::string& given_serial,
                         const calibration::Catalogue& catalogue, const HistoryOptions& options) {
  options.validate();
  UnitHistory h;
  h.serial = normalised_serial(given_serial);
  const std::string& serial = h.serial;
  for (const std::string& l : lookalikes_of(db, serial)) {
    h.possible_duplicates.push_back(l);
    h.notes.push_back("unit names that differ only by case, width or white space: " + l +
                      "; if they are one unit, correct the records; this history has the runs "
                      "of '" +
                      text::printable(serial) + "' alone");
  }
  std::vector<std::pair<Calibration, analysis::CalibrationResult>> analysed;
  std::vector<campaign::StoredRun> loaded_runs;  // beside analysed, index for index
  std::optional<calibration::Plan> latest_plan;
  std::string latest_date;
  for (const auto& record : db.runs()) {
    if (record.status != store::RunStatus::complete) continue;
    if (record.voided) {
      if (same_name(record.unit, serial)) {
        h.notes.push_back("run " + std::to_string(record.id) + " is void (" +
                          record.voided->reason + "): left out of the history");
      }
      continue;
    }
    std::optional<campaign::StoredRun> loaded;
    try {
      loaded = campaign::load_stored_run(db, record.id, catalogue);
    } catch (const Error& e) {
      // A run whose stored plan no longer reads (a catalogue entry since removed, say) is
      // named, not allowed to hide the rest of the unit's history.
      if (same_name(record.unit, serial)) {
        h.notes.push_back("run " + std::to_string(record.id) + " cannot be analysed (" +
                          e.message() + "): left out of the history");
      }
      continue;
    }
    const campaign::StoredRun& run = *loaded;
    if (!is_of_unit(run, serial)) continue;
    if (!run.plan) {
      h.notes.push_back("run " + std::to_string(record.id) +
                        " has no plan, so no uncertainty: left out of the history");
      continue;
    }
    Calibration c{record.id, last_reading_utc(db, record.id),
                  std::filesystem::path(record.plan_file).filename().string(),
                  run.plan->gravity.per_standard_gravity() ? "g_n" : "local_g", run.plan->gravity};
    if (!options.until_utc.empty() && c.date_utc > options.until_utc) continue;
    if (c.date_utc >= latest_date) {
      latest_date = c.date_utc;
      latest_plan = run.plan;
    }
    loaded_runs.push_back(std::move(*loaded));  // its readings, not copied
    analysed.emplace_back(c, analysis::CalibrationResult{});
  }
  join_gravity_bases(h, analysed, loaded_runs, options);
  for (std::size_t i = 0; i < analysed.size(); ++i) {
    // The fit alone: analyse_stored_run would also analyse the run before it for its warning,
    // which the history does itself, step by step.
    analysed[i].second = analysis::analyse(loaded_runs[i].data, &*loaded_runs[i].plan, {});
  }
  if (analysed.empty()) {
    throw Error("no complete run of unit '" + serial + "' with its plan in " + db.path() +
                " (a run's unit, or the serial of its plan's [item]; db list shows the runs)");
  }
  std::stable_sort(analysed.begin(), analysed.end(), [](const auto& a, const auto& b) {
    return a.first.date_utc < b.first.date_utc;
  });
  const std::string first = analysed.front().first.date_utc;
  const auto first_instant = utc::parse(first);
  std::vector<CoefficientHistory> all;
  for (const auto& [c, a] : analysed) {
    h.calibrations.push_back(c);
    add_points(a, c, all);
  }
  // In the registry's order of coefficients, set points rising.
  std::stable_sort(all.begin(), all.end(), [](const auto& x, const auto& y) {
    return std::pair(x.coefficient, x.temperature_C) < std::pair(y.coefficient, y.temperature_C);
  });
  for (auto& coefficient : all) {
    for (auto& p : coefficient.points) {
      const auto t = utc::parse(p.date_utc);
      p.years = t && first_instant ? utc::years_between(*first_instant, *t) : 0.0;
    }
    coefficient.tolerance = tolerance_of(*latest_plan, coefficient.coefficient);
    evaluate(coefficient, first, options);
    h.coefficients.push_back(std::move(coefficient));
  }
  choose_next_calibration(h);
  return h;
}

namespace {

Json point_json(const Point& p) {
  Json shared = Json::array();
  for (const auto& s : p.shared) {
    shared.push_back({{"source", s.source}, {"contribution", s.contribution}});
  }
  return Json{{"run_id", p.run_id},
              {"date_utc", p.date_utc},
              {"years", p.years},
              {"value", p.value},
              {"expanded_uncertainty", p.expanded_uncertainty},
              {"coverage_factor", p.coverage_factor},
              {"shared", std::move(shared)}};
}

Json step_json(const Step& s) {
  return Json{{"from_run", s.from_run},
              {"to_run", s.to_run},
              {"change", s.change},
              {"expanded_uncertainty", s.expanded_uncertainty},
              {"normalised_error", s.normalised_error},
              {"consistent", s.consistent}};
}

Json drift_json(const std::optional<Drift>& d, const std::string& reason) {
  if (!d) return Json{{"available", false}, {"reason", reason}};
  return Json{
      {"available", true},
      {"rate_per_year", d->rate_per_year},
      {"u_rate_per_year", d->u_rate},
      {"intercept", d->intercept},
      {"u_intercept", d->u_intercept},
      {"covariance", d->covariance},
      {"chi_squared", d->chi_squared},
      {"dof", d->dof},
      {"birge_ratio", d->birge_ratio},
      {"scale", d->scale},
      {"t_statistic", d->t_statistic},
      {"critical", d->critical},
      {"significant", d->significant},
      {"method", d->shared_sources > 0 ? "generalised least squares" : "weighted least squares"},
      {"shared_sources", d->shared_sources}};
}

// The line's confidence band and the next calibration's prediction band at the last
// calibration and at the recommended date (or the last calibration's where there is none).
Json bands_json(const CoefficientHistory& c) {
  if (!c.drift || c.points.empty()) return nullptr;
  Json out = Json::array();
  const double last = c.points.back().years;
  for (const double t : {last, last + (c.interval.available ? c.interval.years_after_last : 0.0)}) {
    out.push_back({{"years", t},
                   {"value", c.drift->intercept + c.drift->rate_per_year * t},
                   {"u_line", c.drift->prediction_u(t)},
                   {"u_next_calibration", c.drift->next_calibration_u(t)}});
  }
  return out;
}

Json stability_json(const std::optional<Stability>& s) {
  if (!s) return nullptr;
  return Json{{"s_about_mean", s->s_about_mean},
              {"s_about_drift", analysis::json_number(s->s_about_drift)},
              {"relative_ppm", analysis::json_number(s->relative_ppm)}};
}

Json chart_json(const std::optional<ControlChart>& c) {
  if (!c) return nullptr;
  return Json{{"centre", c->centre},   {"sigma", c->sigma},
              {"lower", c->lower},     {"upper", c->upper},
              {"outside", c->outside}, {"run_on_one_side", c->run_on_one_side},
              {"trend", c->trend}};
}

Json interval_json(const Interval& i) {
  Json j{{"available", i.available}, {"reason", i.reason.empty() ? Json(nullptr) : Json(i.reason)}};
  if (i.available) {
    j["next_date_utc"] = i.next_date_utc;
    j["years_after_last"] = i.years_after_last;
    j["limit"] = i.limit.empty() ? Json(nullptr) : Json(i.limit);
    j["capped"] = i.capped;
  }
  return j;
}

}  // namespace

Json history_json(const UnitHistory& h, const HistoryOptions& options) {
  Json calibrations = Json::array();
  for (const auto& c : h.calibrations) {
    calibrations.push_back({{"run_id", c.run_id},
                            {"date_utc", c.date_utc},
                            {"plan", c.plan},
                            {"gravity_per", c.gravity_per},
                            {"gravity", analysis::gravity_json(c.gravity)}});
  }
  Json coefficients = Json::array();
  for (const auto& c : h.coefficients) {
    const model::CoefficientInfo& info = model::info(c.coefficient);
    Json points = Json::array(), steps = Json::array();
    for (const auto& p : c.points) points.push_back(point_json(p));
    for (const auto& s : c.steps) steps.push_back(step_json(s));
    Json tolerance = nullptr;
    if (c.tolerance) {
      tolerance = Json{{"lower", analysis::json_number(c.tolerance->lower)},
                       {"upper", analysis::json_number(c.tolerance->upper)}};
    }
    coefficients.push_back(Json{{"quantity", info.name},
                                {"symbol", info.symbol},
                                {"unit", info.unit},
                                {"temperature_C", analysis::json_number(c.temperature_C)},
                                {"points", std::move(points)},
                                {"steps", std::move(steps)},
                                {"drift", drift_json(c.drift, c.drift_reason)},
                                {"bands", bands_json(c)},
                                {"stability", stability_json(c.stability)},
                                {"control_chart", chart_json(c.chart)},
                                {"tolerance", std::move(tolerance)},
                                {"interval", interval_json(c.interval)}});
  }
  return Json{{"serial", h.serial},
              {"calibrations", std::move(calibrations)},
              {"coefficients", std::move(coefficients)},
              {"next_calibration_utc",
               h.next_calibration_utc.empty() ? Json(nullptr) : Json(h.next_calibration_utc)},
              {"next_calibration_basis", h.next_calibration_basis},
              {"interval_method",
               {{"method",
                 "ILAC-G24:2007 method 2 (control chart, calendar time) on the drift "
                 "line"},
                {"confidence", options.confidence},
                {"sided", "one-sided"},
                {"max_interval_years", options.max_interval_years}}},
              {"notes", h.notes},
              {"possible_duplicates", h.possible_duplicates},
              {"accelcal_version", version_line()}};
}

}  // namespace accelcal::history
