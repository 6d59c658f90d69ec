#include "dcc_parts.hpp"

#include <cmath>
#include <stdexcept>

#include "accelcal/units/unit.hpp"
#include "document_text.hpp"

namespace accelcal::certificate::dcc_detail {

namespace {

// A coefficient's reported unit and its SI form ([DSI210]: SI units in D-SI's syntax, a unit
// outside the SI marked by a leading '|'). g is g_n here as everywhere in accelcal.
struct UnitForms {
  std::string reported;  // as the certificate prints it
  const char* udunits_reported;
  const char* udunits_si;
  const char* dsi_si;
  const char* dsi_reported;
};

const UnitForms& forms_of(const std::string& unit) {
  static const std::vector<UnitForms> forms{
      {"mA/g", "mA/g", "A.s2/m", "\\ampere\\second\\tothe{2}\\metre\\tothe{-1}", "|mA/g"},
      {"µg", "ug", "m/s2", "\\metre\\second\\tothe{-2}", "|µg"},
      {"µg/g²", "ug/g2", "s2/m", "\\second\\tothe{2}\\metre\\tothe{-1}", "|µg/g²"},
      {"µg/g³", "ug/g3", "s4/m2", "\\second\\tothe{4}\\metre\\tothe{-2}", "|µg/g³"},
      {"µrad", "urad", "rad", "\\radian", "\\micro\\radian"},
  };
  for (const auto& f : forms)
    if (f.reported == unit) return f;
  throw std::logic_error("no D-SI form for the unit '" + unit + "'");
}

// The factor from the reported unit to its SI form, by UDUNITS-2 ([UDUNITS2]).
double si_factor(const UnitForms& f) {
  return units::Unit::parse(f.udunits_reported).factor_to(units::Unit::parse(f.udunits_si));
}

}  // namespace

const std::vector<std::string>& languages() {
  static const std::vector<std::string> l = label_languages();
  return l;
}

Element words(Element parent, const char* element, std::string_view key) {
  return words_by(parent, element, [&](const std::string& lang) { return label(lang, key); });
}

Element as_written(Element parent, const char* element, const std::string& text) {
  Element t = parent.add(element);
  t.add("content", text);
  return t;
}

std::string name_or_not_stated(const std::string& lang, const std::string& name) {
  return name.empty() ? label(lang, "dcc_not_stated") : name;
}

std::string role_in(const std::string& lang, const std::string& role) {
  const std::string* w = find_label(lang, "roles." + role);
  return w != nullptr ? *w : role;
}

std::string number(double v) {
  if (!std::isfinite(v))
    throw std::logic_error("a DCC value is not finite: " + fmt::format("{}", v));
  return fmt::format("{}", v);
}

void si_real(Element parent, const std::string& label_text, double value, const char* unit,
             const std::optional<double>& expanded, double k, double p) {
  Element real = parent.add_si("real");
  real.add_si("label", label_text);
  real.add_si("value", number(value));
  real.add_si("unit", unit);
  if (!expanded) return;
  Element u = real.add_si("expandedUnc");
  u.add_si("uncertainty", number(*expanded));
  u.add_si("coverageFactor", number(k));
  u.add_si("coverageProbability", number(p));
  u.add_si("distribution", "normal");
}

void hybrid(Element parent, const std::string& label_text, const std::string& unit, double value,
            const std::optional<double>& expanded, double k, double p) {
  const UnitForms& f = forms_of(unit);
  const double to_si = si_factor(f);
  Element h = parent.add_si("hybrid");
  si_real(h, label_text, value * to_si, f.dsi_si,
          expanded ? std::optional<double>(*expanded * to_si) : std::nullopt, k, p);
  si_real(h, label_text, value, f.dsi_reported, expanded, k, p);
}

void software(Element list, const nlohmann::ordered_json& document) {
  const std::string line = detail::text_of(document.at("calibration"), "software");
  const auto space = line.find(' ');
  Element s = list.add("software");
  as_written(s, "name", line.substr(0, space));
  s.add("release", space == std::string::npos ? std::string() : line.substr(space + 1));
  s.add("type", "application");
}

}  // namespace accelcal::certificate::dcc_detail
