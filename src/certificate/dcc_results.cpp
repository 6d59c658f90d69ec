// The measurement results of a DCC ([DCC312] measurementResults): one per set point of the
// certificate's results, with the methods, the software, the measuring equipment with its
// certificates, the influence conditions (the temperature) and every coefficient as a D-SI
// hybrid with its expanded uncertainty, coverage factor and probability.
#include <string>
#include <vector>

#include "basis_text.hpp"
#include "dcc_parts.hpp"
#include "document_text.hpp"

namespace accelcal::certificate::dcc_detail {

namespace {

using Json = nlohmann::ordered_json;
using detail::text_of;

// The results in groups of one set point (temperature_C, null for room), in the order stated.
std::vector<std::vector<const Json*>> by_set_point(const Json& results) {
  std::vector<std::vector<const Json*>> groups;
  for (const auto& r : results) {
    const Json& t = r.at("temperature_C");
    auto g = groups.begin();
    for (; g != groups.end(); ++g)
      if (g->front()->at("temperature_C") == t) break;
    if (g == groups.end()) {
      groups.emplace_back();
      g = groups.end() - 1;
    }
    g->push_back(&r);
  }
  return groups;
}

std::string set_point_in(const std::string& lang, const Json& t) {
  if (t.is_null()) return label(lang, "room");
  return fill(lang, "dcc_set_point", fmt::arg("t", fmt::format("{:g}", t.get<double>())));
}

void used_methods(Element result, const Json& d) {
  const Json& cal = d.at("calibration");
  Element list = result.add("usedMethods");
  Element tumble = list.add("usedMethod");
  tumble.attribute("refType", "accelcal_fourPointTumble");
  as_written(tumble, "name", text_of(cal, "method"));
  words_by(tumble, "description", [&](const std::string& lang) {
    return fill(lang, "method_text", fmt::arg("plan", text_of(cal, "plan")),
                fmt::arg("title", text_of(cal, "method")));
  });
  tumble.add("norm", "IEEE Std 1293-2018");
  Element fit = list.add("usedMethod");
  fit.attribute("refType", "accelcal_fitAndUncertainty");
  words(fit, "name", "dcc_fit_name");
  words(fit, "description", "dcc_fit");
  fit.add("norm", "JCGM 100:2008");
}

// Each instrument with its calibration certificate: the number as an identification, the
// issuer and due date in words, and the certificate's own DCC by its SHA-256 where the
// inventory read the calibration from one.
void measuring_equipment(Element result, const Json& d) {
  Element list = result.add("measuringEquipments");
  for (const auto& i : d.at("instruments")) {
    const std::string role = text_of(i, "role");
    Element e = list.add("measuringEquipment");
    e.attribute("refType", "accelcal_" + role);
    words_by(e, "name", [&](const std::string& lang) { return role_in(lang, role); });
    words_by(e, "description", [&](const std::string& lang) {
      return text_of(i, "identity") + "; " +
             fill(lang, "dcc_calibration_certificate", fmt::arg("by", text_of(i, "calibrated_by")),
                  fmt::arg("due", text_of(i, "due")));
    });
    if (!text_of(i, "certificate_sha256").empty()) {
      Element c = e.add("certificate");
      words(c, "referral", "column_certificate");
      c.add("referralID", text_of(i, "certificate"));
      c.add("procedure", "SHA-256 of the certificate's DCC (FIPS 180-4)");
      c.add("value", text_of(i, "certificate_sha256"));
    }
    Element id = e.add("identifications").add("identification");
    id.add("issuer", "other");
    id.add("value", text_of(i, "certificate"));
    words(id, "name", "column_certificate");
  }
}

void temperature_quantity(Element data, const char* ref_type, const char* key, const Json& v) {
  Element q = data.add("quantity");
  q.attribute("refType", ref_type);
  words(q, "name", key);
  si_real(q, key, v.get<double>(), "\\degreecelsius");
}

// The site's gravity the results are per (certificates whose document states it): its value
// with U at k = 2 where measured or computed, and the page's sentence in every language.
void gravity_condition(Element list, const Json& d) {
  if (!d.contains("basis")) return;
  const Json& g = d.at("basis").at("gravity");
  Element c = list.add("influenceCondition");
  c.attribute("refType", "accelcal_localGravity");
  words(c, "name", "dcc_gravity");
  words_by(c, "description",
           [&](const std::string& lang) { return detail::gravity_statement(lang, g); });
  Element data = c.add("data");
  if (text_of(g, "per") != "g_n") {
    words(data, "text", "gravity_local");
    return;
  }
  Element q = data.add("quantity");
  q.attribute("refType", "accelcal_localGravity");
  words(q, "name", "dcc_gravity");
  const double k = detail::kGravityCoverageFactor;
  si_real(q, "g_L", g.at("value_m_s2").get<double>(), "\\metre\\second\\tothe{-2}",
          k * g.at("std_uncertainty_m_s2").get<double>(), k, 0.9545);
}

// The temperature at the unit during the readings, and the set point of these results.
void influence_conditions(Element result, const Json& d, const Json& set_point) {
  const Json& env = d.at("environment");
  Element list = result.add("influenceConditions");
  Element t = list.add("influenceCondition");
  t.attribute("refType", "accelcal_temperatureAtUnit");
  words(t, "name", "dcc_temperature");
  Element data = t.add("data");
  if (env.at("temperature_mean_C").is_null()) {
    words(data, "text", "environment_not_measured");
  } else {
    temperature_quantity(data, "accelcal_minimum", "dcc_minimum", env.at("temperature_min_C"));
    temperature_quantity(data, "accelcal_maximum", "dcc_maximum", env.at("temperature_max_C"));
    temperature_quantity(data, "accelcal_mean", "dcc_mean", env.at("temperature_mean_C"));
  }
  Element s = list.add("influenceCondition");
  s.attribute("refType", "accelcal_setPoint");
  words(s, "name", "column_set_point");
  Element sd = s.add("data");
  if (set_point.is_null()) {
    words(sd, "text", "room");
  } else {
    Element q = sd.add("quantity");
    words(q, "name", "column_set_point");
    si_real(q, "set point", set_point.get<double>(), "\\degreecelsius");
  }
  gravity_condition(list, d);
}

// [DCC312] stringConformityStatementStatusType: conditionalPass, conditionalFail. A document of
// an earlier version says "conditional" alone: a pass inside the limits, a fail outside them.
std::string conformity_status(const Json& c, double value) {
  const std::string v = text_of(c, "verdict");
  if (v == "conditional_pass") return "conditionalPass";
  if (v == "conditional_fail") return "conditionalFail";
  if (v != "conditional") return v;
  const bool inside = (c.at("lower").is_null() || value >= c.at("lower").get<double>()) &&
                      (c.at("upper").is_null() || value <= c.at("upper").get<double>());
  return inside ? "conditionalPass" : "conditionalFail";
}

void conformity_metadata(Element list, const Json& r) {
  const Json& c = r.at("conformity");
  if (c.is_null()) return;
  const std::string unit = text_of(r, "unit");
  Element m = list.add("metaData");
  m.attribute("refType", "accelcal_conformity");
  words(m, "declaration", "conformity");
  m.add("conformity", conformity_status(c, r.at("value").get<double>()));
  Element data = m.add("data");
  for (const char* limit : {"lower", "upper"}) {
    if (c.at(limit).is_null()) continue;
    Element q = data.add("quantity");
    q.attribute("refType", std::string("accelcal_") + limit + "Limit");
    hybrid(q, limit, unit, c.at(limit).get<double>());
  }
  Element p = data.add("quantity");
  p.attribute("refType", "accelcal_conformanceProbability");
  words(p, "name", "column_conformance");
  si_real(p, "p_c", c.at("conformance_probability").get<double>(), "\\one");
  if (!c.at("specific_risk").is_null()) {
    Element k = data.add("quantity");
    k.attribute("refType", "accelcal_specificRisk");
    words(k, "name", "column_risk");
    si_real(k, "risk", c.at("specific_risk").get<double>(), "\\one");
  }
}

void coefficient(Element results, const Json& r) {
  const std::string quantity = text_of(r, "quantity");
  const std::string symbol = text_of(r, "symbol");
  Element result = results.add("result");
  result.attribute("refType", "accelcal_" + quantity);
  words_by(result, "name", [&](const std::string& lang) {
    const std::string* n = find_label(lang, "coefficients." + quantity);
    return (n != nullptr ? *n + " " : std::string()) + symbol;
  });
  Element q = result.add("data").add("quantity");
  q.attribute("refType", "accelcal_" + quantity);
  hybrid(q, symbol, text_of(r, "unit"), r.at("value").get<double>(),
         r.at("expanded_uncertainty").get<double>(), r.at("coverage_factor").get<double>(),
         r.at("coverage_probability").get<double>());
  Element meta = q.add("measurementMetaData");
  Element runs = meta.add("metaData");
  runs.attribute("refType", "accelcal_runs");
  words(runs, "declaration", "column_runs");
  Element n = runs.add("data").add("quantity");
  si_real(n, "runs", static_cast<double>(r.at("runs").get<long>()), "\\one");
  conformity_metadata(meta, r);
}

}  // namespace

void measurement_results(Element root, const Json& d) {
  Element list = root.add("measurementResults");
  for (const auto& group : by_set_point(d.at("results"))) {
    const Json& t = group.front()->at("temperature_C");
    Element m = list.add("measurementResult");
    words_by(m, "name", [&](const std::string& lang) {
      return fill(lang, "dcc_results", fmt::arg("set_point", set_point_in(lang, t)));
    });
    used_methods(m, d);
    software(m.add("usedSoftware"), d);
    measuring_equipment(m, d);
    influence_conditions(m, d, t);
    Element results = m.add("results");
    for (const Json* r : group) coefficient(results, *r);
  }
}

}  // namespace accelcal::certificate::dcc_detail
