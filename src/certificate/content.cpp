#include "accelcal/certificate/content.hpp"
#include "accelcal/core/version.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <string>
#include <vector>

#include "accelcal/analysis/analysis_json.hpp"
#include "accelcal/certificate/content_json.hpp"
#include "accelcal/certificate/labels.hpp"
#include "accelcal/core/error.hpp"
#include "accelcal/core/file.hpp"
#include "accelcal/core/rounding.hpp"
#include "accelcal/core/text.hpp"
#include "accelcal/core/utc.hpp"
#include "accelcal/model/coefficient.hpp"
#include "accelcal/store/clock_check.hpp"
#include "document_text.hpp"

namespace accelcal::certificate {

using detail::date_of;
using detail::text_of;

namespace {

Environment environment_of(const std::vector<store::Reading>& readings) {
  Environment e;
  double sum = 0.0;
  for (const auto& r : readings) {
    if (!r.temperature_C) continue;
    const double t = *r.temperature_C;
    e.min_C = e.min_C ? std::min(*e.min_C, t) : t;
    e.max_C = e.max_C ? std::max(*e.max_C, t) : t;
    sum += t;
    ++e.readings_with_temperature;
  }
  if (e.readings_with_temperature > 0) {
    e.mean_C = sum / static_cast<double>(e.readings_with_temperature);
  }
  return e;
}

std::vector<ResultLine> results_of(const analysis::CalibrationResult& a,
                                   const calibration::Plan& plan) {
  std::vector<ResultLine> out;
  for (const auto& q : a.fit.summaries) {
    if (!q.mean || !(q.mean->expanded_uncertainty > 0.0)) continue;
    if (!q.coefficient) continue;
    const model::CoefficientInfo* info = &model::info(*q.coefficient);
    ResultLine r;
    r.quantity = std::string(info->name);
    r.symbol = std::string(info->symbol);
    r.unit = std::string(info->unit);
    r.temperature_C = q.temperature_C;
    r.runs = q.summary.n;
    r.value = q.summary.mean;
    r.expanded_uncertainty = q.mean->expanded_uncertainty;
    r.coverage_factor = q.mean->coverage_factor;
    r.coverage_probability = plan.coverage_probability;
    const auto stated = rounding::round_result(r.value, r.expanded_uncertainty);
    r.stated_value = stated.value;
    r.stated_uncertainty = stated.uncertainty;
    out.push_back(r);
  }
  return out;
}

}  // namespace

namespace {

// The instrument of `role` in the inventory: the one whose *IDN? identity matches where the run
// recorded one, else the only one of that role.
const InventoryEntry& inventory_entry(const Inventory& inv, const std::string& role,
                                      const std::string& identity) {
  const std::string where = " in the inventory " + inv.file;
  if (!identity.empty()) {
    if (const InventoryEntry* e = inv.find(role, identity)) return *e;
    throw Error("the run's " + role + " answered *IDN? as '" + identity +
                "', and no [[instrument]] with role = \"" + role +
                "\" and that manufacturer, model and serial is" + where +
                ": a certificate states each instrument's calibration");
  }
  const InventoryEntry* found = nullptr;
  for (const auto& e : inv.instruments) {
    if (e.role != role) continue;
    if (found != nullptr) {
      throw Error("the inventory " + inv.file + " lists more than one " + role + " (lines " +
                  std::to_string(found->line) + " and " + std::to_string(e.line) +
                  ") and the run does not record which it used: keep the station's own");
    }
    found = &e;
  }
  if (found == nullptr) {
    throw Error("no [[instrument]] with role = \"" + role + "\"" + where +
                ": the run used one, and a certificate states each instrument's calibration");
  }
  return *found;
}

// [ISO17025] §6.5, §7.8.4.1: every instrument the result depends on, with its calibration. The
// DMM answered *IDN?; the level and the head's encoder enter the budget; the thermometer gave
// the stated conditions; a resistor calibrated by certificate (not measured by the DMM).
std::vector<TracedInstrument> traced_instruments(const store::Store& db, long run_id,
                                                 const calibration::Plan& plan,
                                                 bool temperature_measured, const Inventory& inv,
                                                 const std::string& last_reading_date) {
  std::vector<std::pair<std::string, std::string>> used = db.instruments(run_id);
  used.emplace_back("level", "");
  used.emplace_back("encoder", "");
  if (temperature_measured) used.emplace_back("thermometer", "");
  if (plan.resistor_certificate_u_ohm > 0.0) used.emplace_back("resistor", "");
  std::vector<TracedInstrument> out;
  for (const auto& [role, identity] : used) {
    const InventoryEntry& e = inventory_entry(inv, role, identity);
    out.push_back(TracedInstrument{role, identity.empty() ? e.identity : identity, e.certificate,
                                   e.calibrated_by, e.due, e.due < last_reading_date,
                                   e.dcc_sha256});
  }
  return out;
}

void attach_conformity(std::vector<ResultLine>& results, const calibration::Plan& plan,
                       DecisionRule rule) {
  for (auto& r : results) {
    for (const auto& l : plan.limits) {
      if (model::info(l.coefficient).name != r.quantity) continue;
      r.conformity = decide(r.value, r.expanded_uncertainty, r.coverage_factor, l.limits, rule);
    }
  }
}

void take(std::string& field, const std::string& given) {
  if (!given.empty()) field = given;
}

// A --serial as serials are kept (NFC, trimmed), so that one typed in another form of the
// same characters is the same serial; refused when no serial could hold it.
std::string given_serial(const std::string& serial) {
  if (serial.empty()) return serial;
  const text::Name n = text::normalise_name(serial);
  if (!n.problem.empty()) {
    throw Error("--serial \"" + text::printable(serial) +
                "\" is not a usable serial number: " + n.problem + " (write it as printable text)");
  }
  return n.value;
}

calibration::Item item_of(calibration::Item item, const calibration::Item& given) {
  take(item.manufacturer, given.manufacturer);
  take(item.model, given.model);
  take(item.serial, given_serial(given.serial));
  take(item.description, given.description);
  return item;
}

std::optional<calibration::Customer> customer_of(std::optional<calibration::Customer> planned,
                                                 const calibration::Customer& given) {
  if (!planned && given.name.empty()) {
    if (!given.address.empty()) {
      throw Error(
          "a customer's address was given without the customer's name, and the plan "
          "has no [customer] to take it from");
    }
    return std::nullopt;
  }
  calibration::Customer c = planned.value_or(calibration::Customer{});
  take(c.name, given.name);
  take(c.address, given.address);
  return c;
}

void refuse_overdue(const std::vector<TracedInstrument>& instruments, const std::string& date) {
  for (const auto& i : instruments) {
    if (!i.overdue) continue;
    throw Error("the " + i.role + " '" + i.identity + "' (certificate " + i.certificate +
                ") was due for calibration on " + i.due + ", before the run's readings of " + date +
                ": its results are not traceable. Calibrate it and measure again, or issue "
                "with --allow-overdue: the certificate then says so");
  }
}

// A tumble that could not be fitted (an overload, a reading beyond any unit's output, a
// position missing) leaves the calibration incomplete: no certificate states the others alone.
void refuse_unusable(const analysis::CalibrationResult& a, long run_id) {
  for (const auto& f : a.fit.fits) {
    if (f.usable) continue;
    throw Error("run " + std::to_string(run_id) + ": tumble " + std::to_string(f.run) +
                " of unit " + f.unit + " is not usable (" + f.reason +
                "): a certificate states complete calibrations only; measure the unit again");
  }
}

// Results per local g are not per the g = g_n they are printed with: issued only when asked.
void refuse_local_g(const calibration::Plan& plan, const GatherOptions& options) {
  if (plan.gravity.per_standard_gravity() || options.allow_local_g) return;
  throw Error("the plan " + plan.file +
                  " takes the site's gravity as g_n without measuring it, so the results are "
                  "per local g, not per g_n = 9.80665 m/s^2: state it in the plan's [gravity] "
                  "or the station's [site] (measured, or latitude_deg and height_m; "
                  "docs/plan-file.md), or issue with --per-local-g: the certificate then says so",
              SourceLocation{plan.file, 0, 0, "gravity"});
}

}  // namespace

Content gather(const store::Store& db, const store::RunRecord& run, const calibration::Plan& plan,
               const analysis::CalibrationResult& analysis, const LabProfile& lab,
               const GatherOptions& options) {
  refuse_local_g(plan, options);
  refuse_unusable(analysis, run.id);
  Content c;
  c.lab = lab;
  c.run_id = run.id;
  c.gravity = plan.gravity;
  c.mounting = plan.mounting;
  const calibration::Item measured = plan.item.value_or(calibration::Item{"", "", run.unit, ""});
  c.item = item_of(measured, options.item);
  if (c.item.serial != measured.serial) {
    if (options.serial_correction.empty()) {
      throw Error("--serial " + c.item.serial + " is not the unit measured in run " +
                  std::to_string(run.id) + " (serial " + measured.serial +
                  (plan.item ? ", the plan's [item]" : ", the run's unit") +
                  "): a certificate names the unit that was measured. If the record is wrong, "
                  "give the reason with --serial-correction \"...\": the certificate states it");
    }
    c.deviations.push_back("serial number " + c.item.serial + " stated instead of " +
                           measured.serial + " as recorded: " + options.serial_correction);
  }
  c.customer = customer_of(plan.customer, options.customer);
  c.method = plan.title;
  c.plan_name = std::filesystem::path(run.plan_file).filename().string();
  c.software = std::string("accelcal ") + version_line();
  const std::vector<store::Reading> readings = db.readings(run.id);
  for (const auto& r : readings) {
    if (c.calibrated_from_utc.empty() || r.time_utc < c.calibrated_from_utc)
      c.calibrated_from_utc = r.time_utc;
    if (r.time_utc > c.calibrated_to_utc) c.calibrated_to_utc = r.time_utc;
  }
  c.environment = environment_of(readings);
  const std::vector<std::string> findings = store::clock_findings(readings, store::utc_now());
  if (!findings.empty()) {
    const std::string& clock = findings.front();
    if (options.clock_deviation.empty()) {
      throw Error("run " + std::to_string(run.id) + ": " + clock +
                      ". The dates of calibration would be wrong: correct the record, or state "
                      "the deviation with --clock-deviation \"...\" (the certificate then says so)",
                  SourceLocation{db.path(), 0, 0, "readings"});
    }
    c.deviations.push_back("the dates of calibration: " + clock + "; " + options.clock_deviation);
  }
  c.decision_rule = options.decision_rule.value_or(lab.decision_rule);
  c.language = options.language.empty() ? lab.language : options.language;
  if (!has_labels(c.language)) {
    throw Error("no certificate in language '" + c.language + "': the languages are en and zh");
  }
  c.results = results_of(analysis, plan);
  if (c.results.empty()) {
    throw Error("run " + std::to_string(run.id) +
                " has no result with an uncertainty to state: a certificate needs the run's "
                "plan (its instruments' budget)");
  }
  attach_conformity(c.results, plan, c.decision_rule);
  if (options.inventory == nullptr) {
    throw Error(
        "no instrument inventory: give the lab's [lab] inventory file or --inventory "
        "(docs/lab-profile.md); a certificate states each instrument's calibration");
  }
  const std::string last_date = date_of(c.calibrated_to_utc);
  c.instruments = traced_instruments(db, run.id, plan, c.environment.readings_with_temperature > 0,
                                     *options.inventory, last_date);
  if (!options.allow_overdue) refuse_overdue(c.instruments, last_date);
  return c;
}

namespace {

Json conformity_json(const std::optional<Conformity>& c) {
  if (!c) return nullptr;
  return Json{{"lower", analysis::json_number(c->limits.lower)},
              {"upper", analysis::json_number(c->limits.upper)},
              {"guard_band", c->guard_band},
              {"verdict", to_string(c->verdict)},
              {"conformance_probability", c->conformance_probability},
              {"specific_risk", analysis::json_number(c->specific_risk)}};
}

Json results_json(const std::vector<ResultLine>& lines) {
  Json results = Json::array();
  for (const auto& r : lines) {
    results.push_back(Json{{"quantity", r.quantity},
                           {"symbol", r.symbol},
                           {"unit", r.unit},
                           {"temperature_C", analysis::json_number(r.temperature_C)},
                           {"runs", r.runs},
                           {"value", r.value},
                           {"expanded_uncertainty", r.expanded_uncertainty},
                           {"coverage_factor", r.coverage_factor},
                           {"coverage_probability", r.coverage_probability},
                           {"stated_value", r.stated_value},
                           {"stated_uncertainty", r.stated_uncertainty},
                           {"conformity", conformity_json(r.conformity)}});
  }
  return results;
}

Json instruments_json(const std::vector<TracedInstrument>& list) {
  Json instruments = Json::array();
  for (const auto& i : list) {
    instruments.push_back(
        {{"role", i.role},
         {"identity", i.identity},
         {"certificate", i.certificate},
         {"calibrated_by", i.calibrated_by},
         {"due", i.due},
         {"overdue", i.overdue},
         {"certificate_sha256",
          i.certificate_sha256.empty() ? Json(nullptr) : Json(i.certificate_sha256)}});
  }
  return instruments;
}

}  // namespace

Json document(const Content& c) {
  Json signatories = Json::array();
  for (const auto& s : c.lab.signatories)
    signatories.push_back({{"name", s.name}, {"role", s.role}});
  Json customer = nullptr;
  if (c.customer) customer = Json{{"name", c.customer->name}, {"address", c.customer->address}};
  Json d{
      {"certificate",
       Json{
           {"number", c.number},
           {"replaces", c.replaces.empty() ? Json(nullptr) : Json(c.replaces)},
           {"replaces_sha256", c.replaces_sha256.empty() ? Json(nullptr) : Json(c.replaces_sha256)},
           {"issued_utc", c.issued_utc},
           {"language", c.language},
           {"decision_rule",
            c.decision_rule == DecisionRule::guarded_acceptance ? "guarded" : "simple"}}},
      {"lab", Json{{"id", c.lab.id},
                   {"name", c.lab.name},
                   {"address", c.lab.address},
                   {"country", c.lab.country},
                   {"city", c.lab.city},
                   {"email", c.lab.email},
                   {"accreditation_body", c.lab.accreditation_body},
                   {"accreditation_number", c.lab.accreditation_number},
                   {"logo", c.lab.logo},
                   {"signatories", std::move(signatories)}}},
      {"customer", std::move(customer)},
      {"item", Json{{"manufacturer", c.item.manufacturer},
                    {"model", c.item.model},
                    {"serial", c.item.serial},
                    {"description", c.item.description}}},
      {"calibration",
       Json{{"run_id", c.run_id},
            {"from_utc", c.calibrated_from_utc},
            {"to_utc", c.calibrated_to_utc},
            {"method", c.method},
            {"plan", c.plan_name},
            {"software", c.software},
            {"next_calibration_utc",
             c.next_calibration_utc.empty() ? Json(nullptr) : Json(c.next_calibration_utc)},
            {"next_calibration_basis",
             c.next_calibration_basis.empty() ? Json(nullptr) : Json(c.next_calibration_basis)}}},
      {"environment", Json{{"temperature_min_C", analysis::json_number(c.environment.min_C)},
                           {"temperature_max_C", analysis::json_number(c.environment.max_C)},
                           {"temperature_mean_C", analysis::json_number(c.environment.mean_C)},
                           {"readings_with_temperature", c.environment.readings_with_temperature}}},
      {"basis", Json{{"mounting", model::to_string(c.mounting)},
                     {"gravity", analysis::gravity_json(c.gravity)}}},
      {"results", results_json(c.results)},
      {"instruments", instruments_json(c.instruments)}};
  if (!c.deviations.empty()) d["deviations"] = c.deviations;  // older documents have none
  return d;
}

std::string document_sha256(const Json& document) {
  return file::sha256_hex(document.dump());
}

}  // namespace accelcal::certificate
