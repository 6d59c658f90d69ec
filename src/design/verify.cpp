#include "accelcal/design/verify.hpp"

#include <fmt/format.h>
#include <cmath>
#include <random>

#include "accelcal/analysis/calibration.hpp"
#include "accelcal/core/units.hpp"
#include "accelcal/simulator/station_sim.hpp"
#include "accelcal/stats/summary.hpp"

namespace accelcal::design {

namespace {

using calibration::ErrorClass;

// A value drawn from a rectangular distribution of half-width a.
double rectangular(std::mt19937_64& rng, double a) {
  return std::uniform_real_distribution<double>(-a, a)(rng);
}

// The station's instrument errors of one campaign: each systematic error drawn once, each
// random one again for every run (draw_run), from the distribution the budget gives it.
class StationErrors {
 public:
  StationErrors(const calibration::Plan& plan, std::size_t positions, std::mt19937_64& rng)
      : plan_(plan), rng_(rng), ruling_(positions) {
    gain_ = draw_gain();
    offset_ = draw_offset();
    resistor_ = draw_resistor();
    temperature_ = draw_temperature();
    level_ = draw_level();
    for (auto& r : ruling_) r = draw_ruling();
  }

  // The run's own: the random-class errors drawn anew.
  simulator::StationSimOptions run_station(const DesignSpec& spec, const Design& d,
                                           std::uint64_t seed) {
    const double gain = plan_.gain_class == ErrorClass::random ? draw_gain() : gain_;
    const double offset = plan_.offset_class == ErrorClass::random ? draw_offset() : offset_;
    const double resistor =
        plan_.resistor_class == ErrorClass::random ? draw_resistor() : resistor_;
    const double dt =
        plan_.temperature_class == ErrorClass::random ? draw_temperature() : temperature_;
    const double level = plan_.level_class == ErrorClass::random ? draw_level() : level_;
    simulator::StationSimOptions o;
    o.manual_clock = true;
    o.seed = seed;
    o.unit.coefficients = spec.unit.coefficients;
    o.unit.mounting = plan_.mounting;
    o.unit.white_noise_g = spec.unit.white_noise_g;
    o.unit.bias_instability_g = spec.unit.bias_instability_g;
    o.unit.turn_on_k0_sigma_g = spec.unit.repeatability_k0_g;
    o.unit.turn_on_k1_sigma_ppm = spec.unit.repeatability_k1_ppm;
    // The head reports settled three of its time constants after arriving.
    o.head.rate_deg_per_s = spec.costs.head_rate_deg_per_s;
    o.head.settle_s = spec.costs.head_settle_s / 3.0;
    for (std::size_t i = 0; i < d.positions_deg.size(); ++i) {
      const double counting =
          rectangular(rng_, units::arcsec_to_rad(plan_.encoder.counting_error_arcsec));
      const double ruling = plan_.ruling_class == ErrorClass::random ? draw_ruling() : ruling_[i];
      o.head.position_errors.push_back({d.positions_deg[i], ruling + counting});
    }
    o.dmm.noise_V_at_1plc = spec.candidates.dmm_noise_V_at_1plc;
    o.dmm.range_errors.push_back({plan_.dmm_range.full_scale, gain, offset});
    o.dmm.gain_error = gain;
    o.dmm.offset_V = offset;
    o.resistance_ohm = resistor * (1.0 + plan_.tcr_ppm_per_C * 1e-6 * dt);
    o.gravity_g = plan_.gravity.value_g();
    o.level_angle_rad = plan_.level_angle_rad + level;
    return o;
  }

 private:
  double draw_gain() { return rectangular(rng_, plan_.dmm_bounds.gain_relative); }
  double draw_offset() { return rectangular(rng_, plan_.dmm_bounds.offset); }
  double draw_resistor() {
    if (plan_.resistor_certificate_u_ohm > 0.0) {
      return plan_.resistor_ohm +
             std::normal_distribution<double>(0.0, plan_.resistor_certificate_u_ohm)(rng_);
    }
    return plan_.resistor_ohm + rectangular(rng_, plan_.resistor_half_width_ohm);
  }
  double draw_temperature() { return rectangular(rng_, plan_.lab_half_range_C); }
  double draw_level() {
    return rectangular(rng_, plan_.level.max_error_rad(plan_.level_reading_digits));
  }
  double draw_ruling() {
    return rectangular(rng_, units::arcsec_to_rad(plan_.encoder.ruling_error_arcsec));
  }

  const calibration::Plan& plan_;
  std::mt19937_64& rng_;
  double gain_, offset_, resistor_, temperature_, level_;
  std::vector<double> ruling_;
};

// One run on the simulated station, as the sequencer takes it: to each position, settled, the
// plan's wait, then the readings one integration after another.
io::TumbleRun simulate_run(const DesignSpec& spec, const Design& d, const calibration::Plan& plan,
                           simulator::StationSim& sim, long run) {
  io::TumbleRun r;
  r.unit = spec.unit_serial;
  r.run = run;
  const Costs& c = spec.costs;
  const double integration_s = d.settings.nplc / c.line_hz;
  double t = c.run_setup_s;
  double at = 0.0;
  for (double angle : d.positions_deg) {
    sim.set_time_s(t);
    const double travel = std::abs(angle - at) / c.head_rate_deg_per_s;
    sim.head_move(angle);
    at = angle;
    t += travel + c.head_settle_s;
    sim.set_time_s(t);
    // As the sequencer: poll until the head reports settled (within its 30 s timeout).
    const double deadline = t + 30.0;
    while (!sim.head_settled()) {
      if (t > deadline) {
        throw Error(fmt::format("simulated head not settled at {} deg within 30 s", angle));
      }
      t += 0.01;
      sim.set_time_s(t);
    }
    t += c.settle_s;
    std::vector<double> v;
    for (int k = 0; k < d.samples; ++k) {
      v.push_back(
          sim.dmm_read_V(plan.dmm_range.full_scale, d.settings.nplc, t + 0.5 * integration_s));
      t += integration_s + c.reading_overhead_s;
      sim.set_time_s(t);
    }
    const stats::Summary s = stats::summarize(v);
    io::PositionReading p;
    p.angle_deg = angle;
    p.mean_output = s.mean;
    p.s_output = s.s;
    p.samples = v.size();
    p.mounting = plan.mounting;
    r.positions.push_back(p);
  }
  return r;
}

struct CampaignResult {
  std::vector<double> value, stated_U;  ///< per target
};

CampaignResult simulate_campaign(const DesignSpec& spec, const Design& d,
                                 const calibration::Plan& plan, std::uint64_t seed,
                                 std::size_t index) {
  std::mt19937_64 rng(seed * 0x9E3779B97F4A7C15ULL + index);
  StationErrors errors(plan, d.positions_deg.size(), rng);
  io::TumbleData data;
  data.file = fmt::format("simulated campaign {}", index + 1);
  data.output_kind = units::OutputKind::voltage;
  data.output_unit = "V";
  for (int run = 1; run <= d.runs; ++run) {
    simulator::StationSim sim(errors.run_station(spec, d, rng()));
    sim.supply_output(false);  // each run after a turn-on: the unit's own repeatability
    sim.supply_output(true);
    data.runs.push_back(simulate_run(spec, d, plan, sim, run));
  }
  analysis::AnalysisOptions options;
  const analysis::CalibrationResult a = analysis::analyse(data, &plan, options);
  CampaignResult out;
  for (const Target& t : spec.targets) {
    const std::string key(model::info(t.coefficient).key);
    const analysis::QuantitySummary* found = nullptr;
    for (const auto& q : a.fit.summaries) {
      if (q.quantity == key) found = &q;
    }
    if (found == nullptr || !found->mean) {
      std::string why;
      for (const auto& f : a.fit.fits) {
        if (!f.usable) why = fmt::format(": run {} {}", f.run, f.reason);
      }
      throw Error(fmt::format("{}: no mean of {} with its uncertainty{}", data.file,
                              model::info(t.coefficient).name, why));
    }
    out.value.push_back(found->summary.mean);
    out.stated_U.push_back(found->mean->expanded_uncertainty);
  }
  return out;
}

}  // namespace

void VerifyOptions::validate() const {
  if (campaigns < 2 || campaigns > 100000) {
    throw Error(fmt::format("--verify takes 2 to 100000 campaigns, got {}", campaigns));
  }
}

VerifyResult verify_design(const DesignSpec& spec, const Design& design,
                           const calibration::Catalogue& catalogue, const VerifyOptions& options) {
  options.validate();
  const calibration::Plan plan = design_plan(spec, design, catalogue);
  VerifyResult r;
  r.campaigns = options.campaigns;
  r.coverage_probability = plan.coverage_probability;
  r.station_time_s = design.total_time_s;
  std::vector<std::vector<double>> errors(spec.targets.size());
  for (std::size_t i = 0; i < spec.targets.size(); ++i) {
    const Prediction& p = design.predictions.at(i);
    Coverage c;
    c.coefficient = p.coefficient;
    c.name = p.name;
    c.unit = p.unit;
    model::Coefficients truth = spec.unit.coefficients;
    c.truth = model::value_of(truth, p.coefficient) * model::info(p.coefficient).from_si;
    c.predicted_u = p.std_uncertainty;
    c.predicted_U = p.expanded;
    r.coefficients.push_back(c);
  }
  for (std::size_t k = 0; k < options.campaigns; ++k) {
    const CampaignResult one = simulate_campaign(spec, design, plan, options.seed, k);
    for (std::size_t i = 0; i < r.coefficients.size(); ++i) {
      Coverage& c = r.coefficients[i];
      const double e = one.value[i] - c.truth;
      errors[i].push_back(e);
      if (std::abs(e) <= c.predicted_U) ++c.within;
      if (std::abs(e) <= one.stated_U[i]) ++c.within_stated;
      c.mean_stated_U += one.stated_U[i] / static_cast<double>(options.campaigns);
    }
    if (options.progress) options.progress(k + 1, options.campaigns);
  }
  const double n = static_cast<double>(options.campaigns);
  for (std::size_t i = 0; i < r.coefficients.size(); ++i) {
    Coverage& c = r.coefficients[i];
    const stats::Summary s = stats::summarize(errors[i]);
    c.mean_error = s.mean;
    c.spread = s.s.value_or(0.0);
    c.coverage = static_cast<double>(c.within) / n;
    c.coverage_u = std::sqrt(c.coverage * (1.0 - c.coverage) / n);
    c.coverage_stated = static_cast<double>(c.within_stated) / n;
  }
  return r;
}

}  // namespace accelcal::design
