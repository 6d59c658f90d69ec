#include "accelcal/seed/seed.hpp"

#include <cmath>
#include <sstream>

#include "accelcal/core/units.hpp"
#include "accelcal/seed/paper.hpp"
#include "accelcal/seed/seed_json.hpp"
#include "accelcal/uncertainty/type_b.hpp"
#include "seed_data.hpp"

namespace accelcal::seed {

io::TumbleData table1() {
  std::istringstream in(detail::kSeedTable1Csv);
  return io::read_tumble_csv(in, detail::kSeedTable1Name);
}

calibration::Plan station_plan(const calibration::Catalogue& catalogue) {
  return calibration::parse_plan(detail::kSeedPlanToml, detail::kSeedPlanName, catalogue);
}

uncertainty::ModelFile k1_proper_model() {
  return uncertainty::parse_model_file(detail::kSeedK1ProperToml, detail::kSeedK1ProperName);
}

PublishedK1Inputs published_inputs(bool as_printed) {
  PublishedK1Inputs in;
  in.resistance_ohm = paper::resistance_ohm;
  if (as_printed) {
    in.u_level_angle_rad = paper::u_level_rad;
    in.u_output_V = paper::u_output_V;
    in.u_indexing_angle_rad = paper::u_angle_rad;
    in.u_resistance_ohm = paper::u_resistance_ohm;
  } else {
    // The same sources from their bounds, with no intermediate rounding.
    using uncertainty::rectangular_std_uncertainty;
    using uncertainty::root_sum_of_squares;
    in.u_level_angle_rad = rectangular_std_uncertainty(paper::level_bound_rad);
    in.u_output_V = rectangular_std_uncertainty(paper::dmm_bound_V);
    in.u_indexing_angle_rad = units::arcsec_to_rad(
        root_sum_of_squares(rectangular_std_uncertainty(paper::encoder_ruling_arcsec),
                            rectangular_std_uncertainty(paper::encoder_count_arcsec)));
    in.u_resistance_ohm =
        root_sum_of_squares(rectangular_std_uncertainty(paper::resistor_dmm_bound_ohm),
                            rectangular_std_uncertainty(paper::resistor_tempco_bound_ohm));
  }
  return in;
}

PublishedK1Budget published_arithmetic(const calibration::Plan& plan) {
  using uncertainty::rectangular_std_uncertainty;
  using uncertainty::root_sum_of_squares;
  PublishedK1Inputs in;
  in.e90_V = plan.nominal_output_V;
  in.e270_V = -plan.nominal_output_V;
  in.resistance_ohm = plan.resistor_ohm;
  in.level_angle_rad = plan.level_angle_rad;
  in.gravity_g = plan.gravity.value_g();
  in.coverage_factor = plan.coverage_factor.value_or(2.0);
  if (plan.published) {
    in.u_level_angle_rad = plan.published->u_level_rad;
    in.u_output_V = plan.published->u_output_V;
    in.u_indexing_angle_rad = plan.published->u_angle_rad;
    in.u_resistance_ohm = plan.published->u_resistance_ohm;
  } else {
    in.u_level_angle_rad =
        rectangular_std_uncertainty(plan.level.max_error_rad(plan.level_reading_digits));
    in.u_output_V = rectangular_std_uncertainty(plan.dmm_bounds.half_width(plan.nominal_output_V));
    in.u_indexing_angle_rad = units::arcsec_to_rad(
        root_sum_of_squares(rectangular_std_uncertainty(plan.encoder.ruling_error_arcsec),
                            rectangular_std_uncertainty(plan.encoder.counting_error_arcsec)));
    in.u_resistance_ohm =
        root_sum_of_squares(plan.resistor_certificate_u_ohm > 0.0
                                ? plan.resistor_certificate_u_ohm
                                : rectangular_std_uncertainty(plan.resistor_half_width_ohm),
                            rectangular_std_uncertainty(plan.resistor_ohm * plan.tcr_ppm_per_C *
                                                        1e-6 * plan.lab_half_range_C));
  }
  return published_k1_budget(in);
}

Json published_terms_json(const PublishedK1Budget& b, const std::string& basis) {
  Json terms = Json::array();
  for (const auto& t : b.terms) {
    terms.push_back(Json{{"source", t.source},
                         {"equation", t.equation},
                         {"std_uncertainty", t.u_input},
                         {"input_unit", t.input_unit},
                         {"sensitivity", t.sensitivity},
                         {"multiplicity", t.multiplicity},
                         {"contribution_A_per_g", t.contribution_A_per_g}});
  }
  return Json{{"basis", basis},
              {"terms", std::move(terms)},
              {"u_c_A_per_g", b.u_c_A_per_g},
              {"coverage_factor", b.coverage_factor},
              {"expanded_mA_per_g", units::A_per_g_to_mA_per_g(b.expanded_A_per_g)}};
}

Json published_budget_json(const PublishedK1Budget& b) {
  // K1 reported in mA/g like the other budgets; the eq. (18) terms keep their input units.
  const double to_mA = 1.0 / units::milli;
  const double u = b.u_c_A_per_g * to_mA;
  // The seed paper states u_c cut to two significant digits (2.66e-8 as 2.6e-8 A/g) and U as k
  // times that; the stated figures are reproduced beside the computed ones.
  const double scale = std::pow(10.0, std::floor(std::log10(u)) - 1.0);
  const double stated = std::floor(u / scale) * scale;
  Json rows = Json::array();
  for (const auto& t : b.terms) {
    rows.push_back(Json{{"output", "K1"},
                        {"kind", "component"},
                        {"input", t.source},
                        {"component", t.equation},
                        {"unit", t.input_unit},
                        {"distribution", "rectangular"},
                        {"std_uncertainty", t.u_input},
                        {"dof", nullptr},
                        {"sensitivity", t.sensitivity * to_mA},
                        {"multiplicity", t.multiplicity},
                        {"contribution", t.contribution_A_per_g * to_mA},
                        {"percent", 100.0 * t.multiplicity * t.contribution_A_per_g *
                                        t.contribution_A_per_g / (b.u_c_A_per_g * b.u_c_A_per_g)}});
  }
  return Json{
      {"method", "Yu & Xiong 2018 eq. (18): fixed multiplicities, nominal outputs"},
      {"outputs", Json::array({Json{{"name", "K1"},
                                    {"unit", "mA/g"},
                                    {"std_uncertainty", u},
                                    {"dof_eff", nullptr},
                                    {"coverage_factor", b.coverage_factor},
                                    {"expanded_uncertainty", b.expanded_A_per_g * to_mA},
                                    {"stated_std_uncertainty", stated},
                                    {"stated_expanded_uncertainty", b.coverage_factor * stated}}})},
      {"budget", std::move(rows)}};
}

Json with_published_budget(Json budget, const calibration::Plan& plan) {
  if (!budget.is_object()) return budget;
  Json out = Json::object();
  for (auto& [key, value] : budget.items()) {
    out[key] = std::move(value);
    if (key == "data") out["published_budget"] = published_budget_json(published_arithmetic(plan));
  }
  return out;
}

std::optional<PaperColumn> paper_k1_statistics(const io::TumbleData& data,
                                               const std::string& unit) {
  std::vector<double> v;
  for (const auto& run : data.runs) {
    if (run.unit != unit) continue;
    for (const auto& r : run.references) {
      if (r.quantity == "K1") v.push_back(units::A_per_g_to_mA_per_g(r.value_si));
    }
  }
  if (v.size() < 2) return std::nullopt;
  return PaperColumn{stats::summarize(v), stats::population_std_deviation(v)};
}

}  // namespace accelcal::seed
