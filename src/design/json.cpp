#include "accelcal/design/design_json.hpp"

namespace accelcal::design {

namespace {

using J = nlohmann::ordered_json;

J settings_json(const Settings& s) {
  return J{{"mounting", s.mounting ? J(std::string(model::code(*s.mounting))) : J("the plan's")},
           {"dmm_range", s.dmm_range},
           {"dmm_interval", s.dmm_interval},
           {"nplc", s.nplc},
           {"resistor", s.resistor_name},
           {"level", s.level_name},
           {"encoder", s.encoder_name}};
}

// K1's uncertainties also in ppm of the unit's expected K1.
void add_ppm(J& j, const Prediction& p, const DesignSpec& spec) {
  if (p.coefficient != model::Coefficient::k1) return;
  j["expanded_ppm"] = k1_ppm(p.expanded, spec);
  j["target_ppm"] = k1_ppm(p.target, spec);
}

}  // namespace

J design_json(const Design& d, const DesignSpec& spec) {
  J preds = J::array();
  for (const auto& p : d.predictions) {
    J j{{"coefficient", p.name},
        {"unit", p.unit},
        {"target", p.target},
        {"expanded_uncertainty", p.expanded},
        {"coverage_factor", p.coverage_factor},
        {"std_uncertainty", p.std_uncertainty},
        {"u_systematic", p.u_systematic},
        {"u_random_per_run", p.u_random_run},
        {"met", p.met()},
        {"largest_systematic",
         {{"component", p.dominant.name}, {"std_uncertainty", p.dominant.std_uncertainty}}}};
    add_ppm(j, p, spec);
    preds.push_back(std::move(j));
  }
  return J{{"settings", settings_json(d.settings)},
           {"position_set", d.position_set},
           {"positions_deg", d.positions_deg},
           {"samples", d.samples},
           {"runs", d.runs},
           {"run_time_s", d.run_time_s},
           {"station_time_s", d.total_time_s},
           {"fitted_terms", d.fitted_terms},
           {"worst_ratio", d.worst_ratio()},
           {"predictions", std::move(preds)}};
}

J verify_json(const VerifyResult& v) {
  J coefficients = J::array();
  for (const auto& c : v.coefficients) {
    coefficients.push_back(J{{"coefficient", c.name},
                             {"unit", c.unit},
                             {"truth", c.truth},
                             {"predicted_std_uncertainty", c.predicted_u},
                             {"predicted_expanded_uncertainty", c.predicted_U},
                             {"mean_error", c.mean_error},
                             {"spread", c.spread},
                             {"within", c.within},
                             {"coverage", c.coverage},
                             {"coverage_std_uncertainty", c.coverage_u},
                             {"within_stated", c.within_stated},
                             {"coverage_stated", c.coverage_stated},
                             {"mean_stated_expanded_uncertainty", c.mean_stated_U}});
  }
  return J{{"campaigns", v.campaigns},
           {"coverage_probability", v.coverage_probability},
           {"station_time_s", v.station_time_s},
           {"coefficients", std::move(coefficients)}};
}

J result_json(const DesignSpec& spec, const DesignResult& r,
              const std::optional<VerifyResult>& verified) {
  J targets = J::array();
  for (const auto& t : spec.targets) {
    targets.push_back(J{{"coefficient", std::string(model::info(t.coefficient).name)},
                        {"unit", std::string(model::info(t.coefficient).unit)},
                        {"expanded_uncertainty", t.expanded},
                        {"as_given", t.as_given}});
  }
  J unreachable = J::array();
  for (const auto& u : r.unreachable) {
    unreachable.push_back(J{{"coefficient", u.name},
                            {"unit", u.unit},
                            {"target", u.target},
                            {"lowest_expanded_uncertainty", u.lowest},
                            {"limiting_component", u.limiting.name},
                            {"limiting_std_uncertainty", u.limiting.std_uncertainty},
                            {"settings", settings_json(u.settings)},
                            {"position_set", u.position_set},
                            {"message", u.message}});
  }
  J pareto = J::array();
  for (const auto& d : r.pareto) pareto.push_back(design_json(d, spec));
  J out{{"spec", spec.file},
        {"plan", spec.plan_file},
        {"targets", std::move(targets)},
        {"usable", r.usable()},
        {"reason", r.reason},
        {"candidates_evaluated", r.candidates},
        {"design", r.chosen ? design_json(*r.chosen, spec) : J(nullptr)},
        {"pareto", std::move(pareto)},
        {"unreachable", std::move(unreachable)},
        {"notes", r.notes}};
  out["verification"] = verified ? verify_json(*verified) : J(nullptr);
  return out;
}

}  // namespace accelcal::design
