#include "page_parts.hpp"

#include <fmt/format.h>

#include "accelcal/report/svg_chart.hpp"

namespace accelcal::report::detail {

std::string esc(const std::string& s) {
  return xml_escape(s);
}

std::optional<double> number(const Json& j, const char* key) {
  if (!j.is_object() || !j.contains(key) || !j[key].is_number()) return std::nullopt;
  return j[key].get<double>();
}

std::string text(const Json& j, const char* key, const std::string& otherwise) {
  if (!j.is_object() || !j.contains(key) || j[key].is_null()) return otherwise;
  if (j[key].is_string()) return j[key].get<std::string>();
  return j[key].dump();
}

const Json* section(const Json& doc, const char* key) {
  if (!doc.contains(key) || doc[key].is_null()) return nullptr;
  return &doc[key];
}

const Json* run_output(const Json* budget, const std::string& unit, long run, const char* name) {
  if (budget == nullptr || !budget->contains("runs")) return nullptr;
  for (const auto& r : (*budget)["runs"]) {
    if (text(r, "unit") != unit || r.value("run", -1L) != run) continue;
    for (const auto& o : r["budget"]["outputs"])
      if (o.value("name", "") == name) return &o;
  }
  return nullptr;
}

const Json& unit_budget(const Json& budget) {
  if (const Json* u = section(budget, "unit_monte_carlo")) return (*u)["budget"];
  return budget["proper_budget"];
}

const Json* unit_output(const Json* budget, const char* name) {
  if (budget == nullptr) return nullptr;
  for (const auto& o : unit_budget(*budget)["outputs"])
    if (o.value("name", "") == name) return &o;
  return nullptr;
}

std::string readings_text(const Json& budget) {
  const Json* u = section(budget, "unit_monte_carlo");
  if (u == nullptr) return "the plan's nominal readings";
  std::string t = "the mean readings of unit " + text(*u, "unit");
  if (const auto c = number(*u, "temperature_C")) t += fmt::format(" at {:.1f} °C", *c);
  return t;
}

std::vector<std::string> units_of(const Json& fits) {
  std::vector<std::string> out;
  for (const auto& f : fits) {
    const std::string u = text(f, "unit");
    if (std::find(out.begin(), out.end(), u) == out.end()) out.push_back(u);
  }
  return out;
}

std::string row(std::initializer_list<std::string> cells, bool header) {
  std::string o = "<tr>";
  for (const auto& c : cells) o += (header ? "<th>" : "<td>") + c + (header ? "</th>" : "</td>");
  return o + "</tr>\n";
}

std::string figure(const std::string& svg, const std::string& caption) {
  return "<figure>\n" + svg + "<figcaption>" + esc(caption) + "</figcaption>\n</figure>\n";
}

const char* const kColors[8] = {"#1f4e79", "#c55a11", "#548235", "#7030a0",
                                "#bf9000", "#2e75b6", "#a5001e", "#3b3838"};

}  // namespace accelcal::report::detail
