#include "accelcal/calibration/station_model.hpp"

#include <cmath>
#include <numbers>
#include <span>

#include "accelcal/core/dual.hpp"
#include "accelcal/core/units.hpp"
#include "accelcal/uncertainty/input.hpp"
#include "accelcal/uncertainty/type_b.hpp"
#include "station_inputs.hpp"

namespace accelcal::calibration {

namespace {

using uncertainty::Component;
using uncertainty::Input;

// Solves a x = b (4 x 4) by Gaussian elimination with partial pivoting on the primal values.
template <class T>
std::array<T, 4> solve4(std::array<std::array<T, 4>, 4> a, std::array<T, 4> b) {
  for (std::size_t k = 0; k < 4; ++k) {
    std::size_t p = k;
    for (std::size_t i = k + 1; i < 4; ++i) {
      if (std::abs(ad::primal(a[i][k])) > std::abs(ad::primal(a[p][k]))) p = i;
    }
    std::swap(a[k], a[p]);
    std::swap(b[k], b[p]);
    for (std::size_t i = k + 1; i < 4; ++i) {
      const T f = a[i][k] / a[k][k];
      for (std::size_t j = k; j < 4; ++j) a[i][j] = a[i][j] - f * a[k][j];
      b[i] = b[i] - f * b[k];
    }
  }
  std::array<T, 4> x{};
  for (std::size_t k = 4; k-- > 0;) {
    T s = b[k];
    for (std::size_t j = k + 1; j < 4; ++j) s = s - a[k][j] * x[j];
    x[k] = s / a[k][k];
  }
  return x;
}

// Inputs, in this order: E0 E90 E180 E270 dmm_gain dmm_offset R t0 d0 d90 d180 d270 g.
struct FourPointStation {
  model::Mounting mounting;

  template <class T>
  std::vector<T> operator()(std::span<const T> x) const {
    using ad::cos, ad::sin, std::cos, std::sin;
    constexpr double kPi = std::numbers::pi;
    const T& gain = x[4];
    const T& offset = x[5];
    const T& r = x[6];
    const T& t0 = x[7];
    const T& g = x[12];
    const double sign = mounting == model::Mounting::output_axis_along_head ? -1.0 : 1.0;
    std::array<std::array<T, 4>, 4> a;
    std::array<T, 4> b;
    for (std::size_t k = 0; k < 4; ++k) {
      b[k] = (x[k] - offset) / (1.0 + gain) / r;
      const T phi = x[8 + k] + t0 + 0.5 * kPi * static_cast<double>(k);
      const T s = sin(phi);
      const T c = cos(phi);
      a[k] = {T(1.0), g * s, g * g * s * s, sign * (g * c)};
    }
    const auto v = solve4(a, b);
    const T& k1 = v[1];
    return {k1 * 1e3, v[0] / k1 * 1e6, v[2] / k1 * 1e6, v[3] / k1 * 1e6};
  }
};

Input exact(std::string name, std::string unit, double value) {
  Input in;
  in.name = std::move(name);
  in.unit = std::move(unit);
  in.value = value;
  return in;
}

Component named(Component c, std::string name) {
  c.name = std::move(name);
  return c;
}

// An instrument as a source of errors: its description, with the certificate it is under when
// the plan names one.
std::string under(const std::string& description, const std::string& certificate) {
  return certificate.empty() ? description : description + ", certificate " + certificate;
}

}  // namespace

RunReadings nominal_readings(const Plan& plan) {
  RunReadings r;
  r.output_V = {0.0, plan.nominal_output_V, 0.0, -plan.nominal_output_V};
  return r;
}

void detail::add_station_inputs(StationModel& m, const Plan& plan,
                                std::span<const ReadingInput> readings,
                                std::span<const std::string> angle_errors) {
  // `of`: the instrument or survey the input's components come from (its description if none).
  auto add = [&m](Input in, std::vector<ErrorClass> classes, const std::string& of = "") {
    std::vector<std::string> sources;
    for (const auto& c : in.components) {
      sources.push_back(in.name + "/" + c.name + " · " + (of.empty() ? in.description : of));
    }
    m.inputs.push_back(std::move(in));
    m.classes.push_back(std::move(classes));
    m.sources.push_back(std::move(sources));
  };
  for (const auto& reading : readings) {
    Input e = exact(reading.name, "V", reading.output_V);
    e.description = reading.description;
    std::vector<ErrorClass> cls;
    if (reading.samples > 1 && reading.s_V) {
      Component noise = uncertainty::normal_component(
          *reading.s_V / std::sqrt(static_cast<double>(reading.samples)),
          static_cast<double>(reading.samples - 1));
      noise.distribution = uncertainty::Distribution::type_a;
      e.components.push_back(named(noise, "noise of the samples (Type A)"));
      cls.push_back(ErrorClass::random);
    }
    add(e, cls);
  }
  const std::string dmm = plan.dmm.name + ", " + plan.dmm_range.function + " " +
                          plan.dmm_range.name + ", " + plan.dmm_interval;
  Input gain = exact("dmm_gain", "1", 0.0);
  gain.description = dmm + ": % of reading, common to all readings on the range";
  gain.components.push_back(
      named(uncertainty::rectangular_component(plan.dmm_bounds.gain_relative), "gain"));
  add(gain, {plan.gain_class}, under(gain.description, plan.dmm_certificate));
  Input offset = exact("dmm_offset", "V", 0.0);
  offset.description = dmm + ": % of range, common to all readings on the range";
  offset.components.push_back(
      named(uncertainty::rectangular_component(plan.dmm_bounds.offset), "offset"));
  add(offset, {plan.offset_class}, under(offset.description, plan.dmm_certificate));

  Input r = exact("R", "ohm", plan.resistor_ohm);
  r.description = "sampling resistor";
  if (plan.resistor_certificate_u_ohm > 0.0) {
    r.components.push_back(named(uncertainty::normal_component(plan.resistor_certificate_u_ohm),
                                 plan.resistor_instrument));
  } else {
    r.components.push_back(named(uncertainty::rectangular_component(plan.resistor_half_width_ohm),
                                 "measured with " + plan.resistor_instrument));
  }
  r.components.push_back(
      named(uncertainty::rectangular_component(plan.resistor_ohm * plan.tcr_ppm_per_C * 1e-6 *
                                               plan.lab_half_range_C),
            "temperature coefficient over the lab band"));
  add(r, {plan.resistor_class, plan.temperature_class},
      under(r.description + ", " + plan.resistor_instrument, plan.resistor_certificate));

  Input t0 = exact("t0", "rad", plan.level_angle_rad);
  t0.description = "base level angle, " + plan.level.name;
  t0.components.push_back(
      named(uncertainty::rectangular_component(plan.level.max_error_rad(plan.level_reading_digits)),
            "level"));
  add(t0, {plan.level_class}, under(t0.description, plan.level_certificate));

  for (const auto& d : angle_errors) {
    Input e = exact(d, "rad", 0.0);
    e.description = "indexing angle error, " + plan.encoder.name;
    e.components.push_back(named(
        uncertainty::rectangular_component(units::arcsec_to_rad(plan.encoder.ruling_error_arcsec)),
        "ruling"));
    e.components.push_back(named(uncertainty::rectangular_component(
                                     units::arcsec_to_rad(plan.encoder.counting_error_arcsec)),
                                 "counting"));
    add(e, {plan.ruling_class, plan.counting_class},
        under(e.description, plan.encoder_certificate));
  }
  Input g = exact("g", "g", plan.gravity.value_g());
  g.description =
      "local gravity in g_n (" + std::string(gravity::to_string(plan.gravity.origin)) + ")";
  if (plan.gravity.std_uncertainty_g() > 0.0) {
    g.components.push_back(
        named(uncertainty::normal_component(plan.gravity.std_uncertainty_g()),
              "local gravity (" + std::string(gravity::to_string(plan.gravity.origin)) + ")"));
    add(g, {ErrorClass::systematic}, gravity::describe(plan.gravity));
  } else {
    add(g, {});
  }
}

StationModel station_model(const Plan& plan, const RunReadings& readings) {
  StationModel m{{}, {}, uncertainty::ModelFunction(4, FourPointStation{plan.mounting}),
                 {}, {}, {}};
  const char* names[4] = {"E0", "E90", "E180", "E270"};
  const char* dnames[4] = {"d0", "d90", "d180", "d270"};
  std::vector<detail::ReadingInput> r;
  std::vector<std::string> d;
  for (std::size_t k = 0; k < 4; ++k) {
    r.push_back({names[k], "", readings.output_V[k], readings.s_V[k], readings.samples[k]});
    d.push_back(dnames[k]);
  }
  detail::add_station_inputs(m, plan, r, d);
  const bool oa = plan.mounting == model::Mounting::output_axis_along_head;
  m.output_names = {"K1", "K0", "K2", oa ? "delta_o" : "delta_p"};
  m.output_units = {"mA/g", "µg", "µg/g²", "µrad"};
  return m;
}

std::vector<Input> inputs_of_class(const StationModel& m, ErrorClass c) {
  std::vector<Input> out = m.inputs;
  for (std::size_t i = 0; i < out.size(); ++i) {
    std::vector<Component> kept;
    for (std::size_t k = 0; k < out[i].components.size(); ++k) {
      if (m.classes[i][k] == c) kept.push_back(out[i].components[k]);
    }
    out[i].components = std::move(kept);
  }
  return out;
}

uncertainty::PropagationOptions propagation_options(const Plan& plan) {
  uncertainty::PropagationOptions o;
  o.coverage_probability = plan.coverage_probability;
  o.coverage_factor = plan.coverage_factor;
  return o;
}

}  // namespace accelcal::calibration
