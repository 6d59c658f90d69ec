#include "accelcal/analysis/tempco.hpp"

#include <algorithm>

#include "accelcal/analysis/analysis_json.hpp"
#include "accelcal/analysis/tempco_json.hpp"
#include "accelcal/core/error.hpp"
#include "accelcal/core/units.hpp"

namespace accelcal::analysis {

namespace {

Json curve_json(const fit::TemperatureCurve& c) {
  Json coeffs = Json::array();
  for (std::size_t j = 0; j < c.fit.coefficients.size(); ++j) {
    coeffs.push_back({{"name", "B" + std::to_string(j)},
                      {"value", c.fit.coefficients[j]},
                      {"std_uncertainty", c.fit.std_uncertainty[j]}});
  }
  return Json{{"usable", c.usable},
              {"reason", c.usable ? Json(nullptr) : Json(c.reason)},
              {"coefficients", std::move(coeffs)},
              {"residual_std", c.fit.residual_std},
              {"value_at_reference", c.value},
              {"value_std_uncertainty", c.u_value},
              {"slope_per_C", c.slope_per_C},
              {"slope_std_uncertainty", c.u_slope_per_C}};
}

Json hysteresis_json(const std::optional<fit::Hysteresis>& h) {
  if (!h) return nullptr;
  return Json{{"temperature_C", h->temperature_C},
              {"rising", h->rising},
              {"falling", h->falling},
              {"difference", h->difference}};
}

}  // namespace

std::vector<UnitCurves> temperature_curves(const io::TumbleData& data, const FitResult& report,
                                           const TempcoOptions& options) {
  std::vector<UnitCurves> units;
  for (std::size_t i = 0; i < data.runs.size(); ++i) {
    const auto& run = data.runs[i];
    const auto& f = report.fits[i];
    double t = 0.0;
    for (const auto& p : run.positions) {
      if (!p.temperature_C) {
        throw Error("no temperature for unit " + run.unit + " run " + std::to_string(run.run) +
                        ": the file needs a temperature_C column",
                    run.where);
      }
      t += *p.temperature_C / static_cast<double>(run.positions.size());
    }
    if (!f.usable) continue;
    auto it = std::find_if(units.begin(), units.end(),
                           [&](const UnitCurves& u) { return u.unit == run.unit; });
    if (it == units.end()) {
      units.push_back({run.unit, {}, {}, {}, {}, {}, {}, {}});
      it = units.end() - 1;
    }
    it->temperature_C.push_back(t);
    it->k1_mA_per_g.push_back(f.find("k1_mA_per_g")->value);
    it->k0_ug.push_back(f.find("k0_ug")->value);
  }
  for (auto& u : units) {
    u.k1 =
        fit::temperature_curve(u.temperature_C, u.k1_mA_per_g, options.degree, options.reference_C);
    u.k0 = fit::temperature_curve(u.temperature_C, u.k0_ug, options.degree, options.reference_C);
    u.k1_hysteresis = fit::thermal_hysteresis(u.temperature_C, u.k1_mA_per_g);
    u.k0_hysteresis = fit::thermal_hysteresis(u.temperature_C, u.k0_ug);
  }
  return units;
}

std::optional<RelativeSlope> relative_slope(const fit::TemperatureCurve& curve) {
  if (!curve.usable) return std::nullopt;
  return RelativeSlope{curve.slope_per_C / curve.value, curve.u_slope_per_C / curve.value};
}

std::optional<double> k1_relative_hysteresis(const UnitCurves& unit) {
  if (!unit.k1_hysteresis || !unit.k1.usable) return std::nullopt;
  return unit.k1_hysteresis->difference / unit.k1.value;
}

Json tempco_json(const std::string& file, const TempcoOptions& options,
                 const std::vector<UnitCurves>& units,
                 const std::optional<gravity::SiteGravity>& gravity) {
  Json out = Json::array();
  for (const auto& u : units) {
    const std::optional<RelativeSlope> tc = relative_slope(u.k1);
    out.push_back(Json{
        {"unit", u.unit},
        {"runs", u.temperature_C.size()},
        {"reference_C", options.reference_C},
        {"k1_mA_per_g", curve_json(u.k1)},
        {"k0_ug", curve_json(u.k0)},
        {"scale_factor_tc_ppm_per_C", tc ? Json(units::relative_to_ppm(tc->per_C)) : Json(nullptr)},
        {"scale_factor_tc_std_uncertainty",
         tc ? Json(units::relative_to_ppm(tc->u_per_C)) : Json(nullptr)},
        {"bias_tc_ug_per_C", u.k0.usable ? Json(u.k0.slope_per_C) : Json(nullptr)},
        {"bias_tc_std_uncertainty", u.k0.usable ? Json(u.k0.u_slope_per_C) : Json(nullptr)},
        {"k1_hysteresis_mA_per_g", hysteresis_json(u.k1_hysteresis)},
        {"k0_hysteresis_ug", hysteresis_json(u.k0_hysteresis)}});
  }
  Json doc{{"file", file}, {"degree", options.degree}, {"units", std::move(out)}};
  if (gravity) doc["gravity"] = gravity_json(*gravity);
  return doc;
}

namespace {

// Whether some unit has runs whose mean temperatures differ by more than `tolerance_C`, every
// run having a temperature.
bool at_two_set_points(const io::TumbleData& data, double tolerance_C) {
  std::vector<std::pair<std::string, std::pair<double, double>>> range;  // unit: min, max
  for (const auto& run : data.runs) {
    if (run.positions.empty()) return false;
    double t = 0.0;
    for (const auto& p : run.positions) {
      if (!p.temperature_C) return false;
      t += *p.temperature_C / static_cast<double>(run.positions.size());
    }
    auto it = std::find_if(range.begin(), range.end(),
                           [&](const auto& r) { return r.first == run.unit; });
    if (it == range.end()) {
      range.push_back({run.unit, {t, t}});
    } else {
      it->second.first = std::min(it->second.first, t);
      it->second.second = std::max(it->second.second, t);
    }
  }
  return std::any_of(range.begin(), range.end(),
                     [&](const auto& r) { return r.second.second - r.second.first > tolerance_C; });
}

}  // namespace

Json temperature_section(const io::TumbleData& data, const FitResult& fits, double reference_C) {
  if (!at_two_set_points(data, 2.0)) return nullptr;
  TempcoOptions o;
  o.reference_C = reference_C;
  const std::vector<UnitCurves> units = temperature_curves(data, fits, o);
  Json doc = tempco_json(data.file, o, units);
  for (std::size_t i = 0; i < units.size(); ++i) {
    doc["units"][i]["runs_in_order"] = Json{{"temperature_C", units[i].temperature_C},
                                            {"k1_mA_per_g", units[i].k1_mA_per_g},
                                            {"k0_ug", units[i].k0_ug}};
  }
  doc["reference_C"] = reference_C;
  return doc;
}

}  // namespace accelcal::analysis
