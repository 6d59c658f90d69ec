#include "accelcal/certificate/content.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include "accelcal/analysis/json.hpp"
#include "accelcal/core/error.hpp"
#include "accelcal/core/file.hpp"
#include "accelcal/core/rounding.hpp"
#include "accelcal/model/coefficient.hpp"
#include "accelcal/report/certificate.hpp"
#include "accelcal/report/svg_chart.hpp"

namespace accelcal::certificate {

namespace {

constexpr const char* kDocumentOpen =
    "<script type=\"application/json\" id=\"certificate-document\">";
constexpr const char* kDocumentClose = "</script>";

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

std::vector<ResultLine> results_of(const analysis::CalibrationAnalysis& a,
                                   const calibration::Plan& plan) {
  std::vector<ResultLine> out;
  for (const auto& q : a.fit.summaries) {
    if (!q.mean || !(q.mean->expanded_uncertainty > 0.0)) continue;
    const model::CoefficientInfo* info = model::coefficient_by_key(q.quantity);
    if (info == nullptr) continue;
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

std::string text_of(const Json& j, const char* key) {
  return j.contains(key) && j[key].is_string() ? j[key].get<std::string>() : std::string();
}

// A date people read: 2026-12-18 (UTC), from 2026-12-18T14:21:36.044Z.
std::string date_of(const std::string& utc) {
  return utc.size() >= 10 ? utc.substr(0, 10) : utc;
}

}  // namespace

Content gather(const store::Store& db, const store::RunRecord& run, const calibration::Plan& plan,
               const analysis::CalibrationAnalysis& analysis, const LabProfile& lab) {
  Content c;
  c.lab = lab;
  c.run_id = run.id;
  c.item = plan.item.value_or(calibration::Item{"", "", run.unit, ""});
  c.customer = plan.customer;
  c.method = plan.title;
  c.plan_name = std::filesystem::path(run.plan_file).filename().string();
  const std::vector<store::Reading> readings = db.readings(run.id);
  for (const auto& r : readings) {
    if (c.calibrated_from_utc.empty() || r.time_utc < c.calibrated_from_utc)
      c.calibrated_from_utc = r.time_utc;
    if (r.time_utc > c.calibrated_to_utc) c.calibrated_to_utc = r.time_utc;
  }
  c.environment = environment_of(readings);
  c.results = results_of(analysis, plan);
  if (c.results.empty()) {
    throw Error("run " + std::to_string(run.id) +
                " has no result with an uncertainty to state: a certificate needs the run's "
                "plan (its instruments' budget)");
  }
  c.instruments = db.instruments(run.id);
  return c;
}

Json document(const Content& c) {
  Json signatories = Json::array();
  for (const auto& s : c.lab.signatories)
    signatories.push_back({{"name", s.name}, {"role", s.role}});
  Json results = Json::array();
  for (const auto& r : c.results) {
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
                           {"stated_uncertainty", r.stated_uncertainty}});
  }
  Json instruments = Json::array();
  for (const auto& [role, identity] : c.instruments)
    instruments.push_back({{"role", role}, {"identity", identity}});
  Json customer = nullptr;
  if (c.customer) customer = Json{{"name", c.customer->name}, {"address", c.customer->address}};
  return Json{
      {"certificate", Json{{"number", c.number},
                           {"replaces", c.replaces.empty() ? Json(nullptr) : Json(c.replaces)},
                           {"issued_utc", c.issued_utc},
                           {"language", c.lab.language}}},
      {"lab", Json{{"id", c.lab.id},
                   {"name", c.lab.name},
                   {"address", c.lab.address},
                   {"accreditation_body", c.lab.accreditation_body},
                   {"accreditation_number", c.lab.accreditation_number},
                   {"logo", c.lab.logo},
                   {"signatories", std::move(signatories)}}},
      {"customer", std::move(customer)},
      {"item", Json{{"manufacturer", c.item.manufacturer},
                    {"model", c.item.model},
                    {"serial", c.item.serial},
                    {"description", c.item.description}}},
      {"calibration", Json{{"run_id", c.run_id},
                           {"from_utc", c.calibrated_from_utc},
                           {"to_utc", c.calibrated_to_utc},
                           {"method", c.method},
                           {"plan", c.plan_name}}},
      {"environment", Json{{"temperature_min_C", analysis::json_number(c.environment.min_C)},
                           {"temperature_max_C", analysis::json_number(c.environment.max_C)},
                           {"temperature_mean_C", analysis::json_number(c.environment.mean_C)},
                           {"readings_with_temperature", c.environment.readings_with_temperature}}},
      {"results", std::move(results)},
      {"instruments", std::move(instruments)}};
}

std::string document_sha256(const Json& document) {
  return file::sha256_hex(document.dump());
}

namespace {

void section(std::string& out, const std::string& title, const std::string& body) {
  out += "<section><h2>" + report::xml_escape(title) + "</h2>" + body + "</section>\n";
}

std::string row(const std::string& label, const std::string& value) {
  return "<tr><th>" + report::xml_escape(label) + "</th><td>" + report::xml_escape(value) +
         "</td></tr>";
}

std::string environment_text(const Json& e) {
  if (e["temperature_min_C"].is_null()) {
    return "The temperature at the unit was not measured during this calibration.";
  }
  return fmt::format(
      "Temperature at the unit {:.1f} °C to {:.1f} °C (mean {:.1f} °C, {} readings).",
      e["temperature_min_C"].get<double>(), e["temperature_max_C"].get<double>(),
      e["temperature_mean_C"].get<double>(), e["readings_with_temperature"].get<long>());
}

std::string results_table(const Json& results) {
  std::string t =
      "<table class=\"results\"><thead><tr><th>quantity</th><th>set point</th><th>runs</th>"
      "<th>value</th><th>U</th><th>k</th><th>p</th></tr></thead><tbody>";
  for (const auto& r : results) {
    const std::string unit = r["unit"].get<std::string>();
    t += "<tr><td>" + report::xml_escape(r["symbol"].get<std::string>()) + "</td><td>" +
         (r["temperature_C"].is_null()
              ? std::string("room")
              : fmt::format("{:.1f} °C", r["temperature_C"].get<double>())) +
         "</td><td>" + std::to_string(r["runs"].get<long>()) + "</td><td>" +
         report::xml_escape(r["stated_value"].get<std::string>() + " " + unit) + "</td><td>" +
         report::xml_escape(r["stated_uncertainty"].get<std::string>() + " " + unit) + "</td><td>" +
         fmt::format("{:.2f}", r["coverage_factor"].get<double>()) + "</td><td>" +
         fmt::format("{:g} %", 100.0 * r["coverage_probability"].get<double>()) + "</td></tr>";
  }
  return t + "</tbody></table>";
}

}  // namespace

std::string render_html(const Json& d) {
  const Json& cert = d["certificate"];
  const Json& lab = d["lab"];
  const std::string number = text_of(cert, "number");
  const std::string sha = document_sha256(d);
  std::string out =
      "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>Calibration "
      "certificate " +
      report::xml_escape(number) + "</title>\n<style>\n";
  // The number, the document's hash and "Page x of y" on every printed page (CSS paged media;
  // the number's characters are letters, digits and - _ . / only: NumberPattern).
  out += "@page { size: A4; margin: 22mm 16mm 24mm 16mm;\n  @top-right { content: \"Certificate " +
         number + "\"; font: 9pt sans-serif; }\n  @bottom-left { content: \"SHA-256 " + sha +
         "\"; font: 6pt monospace; }\n  @bottom-right { content: \"Page \" counter(page) \" of \" "
         "counter(pages); font: 9pt sans-serif; } }\n"
         "body { font: 10pt sans-serif; color: #000; }\n"
         "table { border-collapse: collapse; width: 100%; }\n"
         "th, td { border: 1px solid #999; padding: 2px 6px; text-align: left; }\n"
         "thead { display: table-header-group; } tr { break-inside: avoid; }\n"
         "h1 { font-size: 16pt; } h2 { font-size: 11pt; margin: 10px 0 4px; }\n"
         ".hash { font: 7pt monospace; }\n</style></head><body>\n";
  out += "<header>";
  if (!text_of(lab, "logo").empty())
    out += "<img alt=\"\" src=\"" + report::xml_escape(lab["logo"]) + "\">";
  out += "<p><strong>" + report::xml_escape(text_of(lab, "name")) + "</strong><br>" +
         report::xml_escape(text_of(lab, "address")) + "</p>";
  if (!text_of(lab, "accreditation_body").empty()) {
    out += "<p>Accredited by " + report::xml_escape(text_of(lab, "accreditation_body")) + ", " +
           report::xml_escape(text_of(lab, "accreditation_number")) + "</p>";
  }
  out += "</header>\n<h1>Calibration certificate " + report::xml_escape(number) + "</h1>\n";
  if (!cert["replaces"].is_null()) {
    out += "<p>This certificate replaces certificate " +
           report::xml_escape(cert["replaces"].get<std::string>()) + ", which is withdrawn.</p>\n";
  }
  const Json& cal = d["calibration"];
  std::string id = "<table>" +
                   row("date of issue", date_of(text_of(cert, "issued_utc")) + " (UTC)") +
                   row("date of calibration",
                       date_of(text_of(cal, "from_utc")) +
                           (date_of(text_of(cal, "to_utc")) != date_of(text_of(cal, "from_utc"))
                                ? " to " + date_of(text_of(cal, "to_utc"))
                                : std::string()) +
                           " (UTC)");
  if (!d["customer"].is_null()) {
    id +=
        row("customer", text_of(d["customer"], "name") + ", " + text_of(d["customer"], "address"));
  }
  const Json& item = d["item"];
  id += row("item", text_of(item, "description")) +
        row("manufacturer", text_of(item, "manufacturer")) + row("model", text_of(item, "model")) +
        row("serial number", text_of(item, "serial")) + "</table>";
  section(out, "Identification", id);
  section(out, "Method",
          "<p>Static calibration in the Earth's gravity field by the four-point tumble on a "
          "dividing head (plan " +
              report::xml_escape(text_of(cal, "plan")) + ": " +
              report::xml_escape(text_of(cal, "method")) + ").</p>");
  section(out, "Environmental conditions",
          "<p>" + report::xml_escape(environment_text(d["environment"])) + "</p>");
  section(out, "Results",
          results_table(d["results"]) +
              "<p>The expanded uncertainty U is the standard uncertainty multiplied by the "
              "coverage factor k, for the coverage probability p (JCGM 100:2008); it is stated "
              "to two significant digits and the value to the same decimal place. The results "
              "relate only to the item calibrated.</p>");
  std::string instruments =
      "<table><thead><tr><th>role</th><th>identity (as it answered *IDN?)</th></tr></thead><tbody>";
  for (const auto& i : d["instruments"]) {
    instruments += "<tr><td>" + report::xml_escape(text_of(i, "role")) + "</td><td>" +
                   report::xml_escape(text_of(i, "identity")) + "</td></tr>";
  }
  section(out, "Measuring instruments", instruments + "</tbody></table>");
  std::string signed_by = "<table>";
  for (const auto& s : lab["signatories"]) signed_by += row(text_of(s, "role"), text_of(s, "name"));
  section(out, "Authorisation", signed_by + "</table>");
  out += "<p class=\"hash\">Document SHA-256 " + sha + "</p>\n";
  out +=
      std::string(kDocumentOpen) + report::data_island(d) + kDocumentClose + "\n</body></html>\n";
  return out;
}

Verification verify_html(const std::string& html) {
  Verification v;
  const auto open = html.find(kDocumentOpen);
  if (open == std::string::npos) {
    v.reason = "no embedded certificate document: this is not a certificate accelcal issued";
    return v;
  }
  const auto start = open + std::string(kDocumentOpen).size();
  const auto close = html.find(kDocumentClose, start);
  if (close == std::string::npos) {
    v.reason = "the embedded document is cut off";
    return v;
  }
  Json d;
  try {
    d = Json::parse(html.substr(start, close - start));
  } catch (const std::exception&) {
    v.reason = "the embedded document is not valid JSON: it was changed";
    return v;
  }
  if (!d.contains("certificate") || !d["certificate"].is_object()) {
    v.reason = "the embedded document is not a certificate's";
    return v;
  }
  v.number = text_of(d["certificate"], "number");
  v.document_sha256 = document_sha256(d);
  std::string again;
  try {
    again = render_html(d);
  } catch (const std::exception&) {
    v.reason = "the embedded document does not make a certificate: it was changed";
    return v;
  }
  if (again != html) {
    v.reason =
        "the file differs from the certificate its embedded document makes: it was "
        "changed after issue";
    return v;
  }
  v.intact = true;
  return v;
}

}  // namespace accelcal::certificate
