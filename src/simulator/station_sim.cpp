#include "accelcal/simulator/station_sim.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "accelcal/core/check.hpp"
#include "accelcal/core/units.hpp"

namespace accelcal::simulator {

namespace {

constexpr double kLineHz = 50.0;
// Flicker from first-order Markov processes, three per decade of time constant from 1 s to
// 10^6 s: their summed PSD is sigma^2 / (f dlnTau) with dlnTau = ln(10) / 3, so a variance of
// B^2 dlnTau / pi each gives h_-1 = B^2 / pi, the Allan floor 0.664 B of a bias instability B
// (IEEE 952 annex C, as accelcal::stats reads it).
constexpr int kMarkovPerDecade = 3;
constexpr int kMarkovDecades = 6;
// The drift's grid on the station's clock (drift_g_locked), and the most steps taken one by one:
// a longer gap between readings (10 s) is crossed in one update, so that no reading waits for
// thousands of steps (a sanitizer build took seconds of the station's clock for them, enough to
// bend a warm-up's fit).
constexpr double kDriftStep_s = 0.1;
constexpr double kMaxDriftSteps = 100;

}  // namespace

void StationSimOptions::validate() const {
  check::positive(unit.coefficients.k1_A_per_g, "simulator unit K1");
  check::non_negative(unit.white_noise_g, "white_noise");
  check::non_negative(unit.bias_instability_g, "bias_instability");
  check::non_negative(unit.random_walk_g_per_sqrt_s, "random_walk");
  check::non_negative(unit.warm_up_time_constant_s, "warm_up_time_constant_s");
  check::non_negative(unit.dead_band_g, "dead_band");
  check::positive(head.rate_deg_per_s, "head rate_deg_per_s");
  check::non_negative(head.settle_s, "head settle_s");
  check::non_negative(dmm.noise_V_at_1plc, "dmm noise");
  if (dmm.ranges_V.empty()) throw Error("simulator dmm: no ranges");
  check::positive(resistance_ohm, "resistance_ohm");
  check::positive(gravity_g, "gravity_g");
  check::positive(chamber_time_constant_s, "chamber time constant");
  if (!(time_scale >= 1e-3 && time_scale <= 1e6)) {
    throw Error("time_scale must lie in [0.001, 1e6], got " + format_number(time_scale));
  }
}

StationSim::StationSim(StationSimOptions options)
    : options_(std::move(options)),
      start_(std::chrono::steady_clock::now()),
      rng_(options_.seed),
      turn_on_rng_(options_.seed ^ 0x7475726e5f6f6eULL),
      drift_rng_(options_.seed ^ 0x64726966745f67ULL),
      level_rng_(options_.seed ^ 0x6c6576656c5f6eULL),
      chamber_from_C_(options_.chamber_start_C),
      chamber_set_C_(options_.chamber_start_C) {
  options_.validate();
  for (int i = 0; i < kMarkovPerDecade * kMarkovDecades; ++i) {
    markov_tau_s_.push_back(std::pow(10.0, static_cast<double>(i) / kMarkovPerDecade));
  }
  markov_state_.assign(markov_tau_s_.size(), 0.0);
  // Start each process in its stationary distribution.
  const double sigma = options_.unit.bias_instability_g *
                       std::sqrt(std::log(10.0) / kMarkovPerDecade / std::numbers::pi);
  std::normal_distribution<double> n(0.0, sigma);
  for (auto& s : markov_state_) s = n(drift_rng_);
}

double StationSim::now_s() const {
  if (options_.manual_clock) return manual_time_s_;
  const std::chrono::duration<double> wall = std::chrono::steady_clock::now() - start_;
  return wall.count() * options_.time_scale;
}

void StationSim::set_time_s(double t_s) {
  if (!options_.manual_clock)
    throw Error("set_time_s: this simulated station runs on the wall clock");
  // Never back: the head's path, the chamber and the drift are stepped forward from it. Only
  // one thread moves it at a time (the lock), readers load it at any moment.
  std::lock_guard lock(mutex_);
  if (t_s > manual_time_s_.load()) manual_time_s_.store(t_s);
}

void StationSim::head_move(double angle_deg) {
  std::lock_guard lock(mutex_);
  const double t = now_s();
  settle_dead_band_locked(t);  // the move before, if the head came to rest at its end
  arrival_pending_ = true;
  from_deg_ = head_true_angle_deg_locked(t);  // a move may start from anywhere on the path
  target_deg_ = angle_deg;
  move_start_s_ = t;
}

double StationSim::head_position_deg() {
  std::lock_guard lock(mutex_);
  const double t = now_s();
  const double travel = std::abs(target_deg_ - from_deg_) / options_.head.rate_deg_per_s;
  if (t >= move_start_s_ + travel) return target_deg_;
  const double dir = target_deg_ > from_deg_ ? 1.0 : -1.0;
  return from_deg_ + dir * options_.head.rate_deg_per_s * (t - move_start_s_);
}

bool StationSim::head_settled() {
  std::lock_guard lock(mutex_);
  const double travel = std::abs(target_deg_ - from_deg_) / options_.head.rate_deg_per_s;
  return now_s() >= move_start_s_ + travel + 3.0 * options_.head.settle_s;
}

double StationSim::head_true_angle_deg_locked(double t) {
  const HeadSim& h = options_.head;
  const double travel = std::abs(target_deg_ - from_deg_) / h.rate_deg_per_s;
  const double dir = target_deg_ > from_deg_ ? 1.0 : -1.0;
  double angle;
  if (t < move_start_s_ + travel) {
    angle = from_deg_ + dir * h.rate_deg_per_s * (t - move_start_s_);
  } else {
    const double since = t - move_start_s_ - travel;
    // A move overshoots and settles back, by at most a tenth of a short move; a head that has
    // not moved does neither.
    const double overshoot = std::min(h.overshoot_deg, 0.1 * std::abs(target_deg_ - from_deg_));
    angle = at_position_deg_locked() +
            (h.settle_s > 0.0 ? dir * overshoot * std::exp(-since / h.settle_s) : 0.0);
  }
  return with_angle_error(angle);
}

// The grating's error at an angle ([simulator.head] angle_error).
double StationSim::with_angle_error(double angle_deg) const {
  double error_arcsec = 0.0;
  const double th = units::deg_to_rad(angle_deg);
  for (const auto& k : options_.head.angle_error) {
    error_arcsec += k.amplitude_arcsec * std::sin(k.order * th + k.phase_rad);
  }
  return angle_deg + error_arcsec / 3600.0;
}

// The head's target with the position's own error ([simulator.head] position_errors).
double StationSim::at_position_deg_locked() const {
  double angle = target_deg_;
  for (const auto& e : options_.head.position_errors) {
    if (std::abs(e.angle_deg - target_deg_) <= 1e-9) angle += units::rad_to_deg(e.error_rad);
  }
  return angle;
}

double StationSim::chamber_C_locked(double t) {
  return chamber_set_C_ + (chamber_from_C_ - chamber_set_C_) *
                              std::exp(-(t - chamber_set_s_) / options_.chamber_time_constant_s);
}

// The drift on a grid of the station's own clock: its value at t is that of the last grid point
// at or before t, so that it is a function of the clock and the seed alone, whatever the times
// the readings come at (the host's scheduling). Each grid step is the exact update of the
// Markov processes and the walk over kDriftStep_s.
double StationSim::drift_g_locked(double t) {
  const double sigma = options_.unit.bias_instability_g *
                       std::sqrt(std::log(10.0) / kMarkovPerDecade / std::numbers::pi);
  const auto advance = [&](double dt) {
    std::normal_distribution<double> n(0.0, 1.0);
    for (std::size_t i = 0; i < markov_state_.size(); ++i) {
      const double a = std::exp(-dt / markov_tau_s_[i]);
      markov_state_[i] = a * markov_state_[i] + sigma * std::sqrt(1.0 - a * a) * n(drift_rng_);
    }
    walk_g_ += options_.unit.random_walk_g_per_sqrt_s * std::sqrt(dt) * n(drift_rng_);
  };
  // Grid points counted, not summed, so that every reading sees the same grid (1e-9 of a step
  // against t / step landing just under a whole number).
  const double target = std::floor(std::max(t, 0.0) / kDriftStep_s + 1e-9);
  const double steps = target - drift_steps_;
  if (steps >= 1.0) {
    // A gap of more than kMaxDriftSteps between readings: crossed in one update but for its
    // last step (the processes' state is then as likely, if not the same grid's).
    if (steps > kMaxDriftSteps) {
      advance((steps - 1.0) * kDriftStep_s);
      advance(kDriftStep_s);
    } else {
      for (double k = 0.0; k < steps; ++k) advance(kDriftStep_s);
    }
    drift_steps_ = target;
  }
  double sum = walk_g_;
  for (double m : markov_state_) sum += m;
  return sum;
}

UnitSim aged(const UnitSim& unit, const AgingSim& aging, double years) {
  UnitSim u = unit;
  if (!(years > 0.0)) return u;
  // A Wiener process sampled daily: each day adds N(0, 1/365.25) year of variance.
  std::mt19937_64 rng(aging.seed);
  std::normal_distribution<double> n(0.0, 1.0);
  const double day = 1.0 / 365.25;
  double w1 = 0.0, w0 = 0.0;
  for (double t = 0.0; t < years; t += day) {
    const double step = std::sqrt(std::min(day, years - t));
    w1 += step * n(rng);
    w0 += step * n(rng);
  }
  const double k1_ppm = aging.k1_ppm_per_year * years + aging.k1_walk_ppm_per_sqrt_year * w1;
  u.coefficients.k1_A_per_g *= 1.0 + k1_ppm * 1e-6;
  u.coefficients.k0_g += aging.k0_g_per_year * years + aging.k0_walk_g_per_sqrt_year * w0;
  return u;
}

// The unit's scale factor at a temperature (k1_tc_ppm_per_C about reference_C).
double StationSim::k1_at(double temperature_C) const {
  const UnitSim& u = options_.unit;
  return u.coefficients.k1_A_per_g *
         (1.0 + u.k1_tc_ppm_per_C * 1e-6 * (temperature_C - u.reference_C));
}

double StationSim::true_output_V(double angle_deg, double temperature_C) const {
  const UnitSim& u = options_.unit;
  model::Coefficients c = u.coefficients;
  c.k0_g += u.k0_tc_g_per_C * (temperature_C - u.reference_C);
  c.k1_A_per_g = k1_at(temperature_C);
  const auto a = model::gravity_components(u.mounting, units::deg_to_rad(angle_deg),
                                           options_.level_angle_rad, options_.gravity_g);
  return model::output_voltage_V(c, a, options_.resistance_ohm);
}

double StationSim::dmm_range_for(double range_V) const {
  for (double r : options_.dmm.ranges_V) {
    if (r >= range_V * (1.0 - 1e-12)) return r;
  }
  return options_.dmm.ranges_V.back();
}

// The dead band's state moves only when the head comes to rest at the end of a move: to the
// input at rest there, if that is at least dead_band_g from where the output was left. So it is
// a function of the commanded moves and the station's clock, not of when readings were taken
// (a reading during the move or the settling used to move it, by as much as the residual
// overshoot at that moment).
void StationSim::settle_dead_band_locked(double t) {
  const double travel = std::abs(target_deg_ - from_deg_) / options_.head.rate_deg_per_s;
  const double arrival = move_start_s_ + travel;
  if (!arrival_pending_ || t < arrival) return;
  arrival_pending_ = false;
  const double temperature = chamber_C_locked(arrival);
  const double band_V = options_.unit.dead_band_g * k1_at(temperature) * options_.resistance_ohm;
  const double v_rest = true_output_V(with_angle_error(at_position_deg_locked()), temperature);
  if (!held_ || std::abs(v_rest - held_V_) >= band_V) {
    held_V_ = v_rest;
    held_ = true;
  }
}

// The unit's output now: where the dead band holds it while the input is within the band of
// it, else the input itself (on the way, or once a temperature has moved it).
double StationSim::dead_band_output_V_locked(double t, double v_true, double k1_A_per_g) {
  settle_dead_band_locked(t);
  const double band_V = options_.unit.dead_band_g * k1_A_per_g * options_.resistance_ohm;
  if (held_ && std::abs(v_true - held_V_) < band_V) return held_V_;
  return v_true;
}

// The warm-up transient's part of the bias now, g.
double StationSim::warm_up_g_locked(double t) const {
  const UnitSim& u = options_.unit;
  if (u.warm_up_amplitude_g == 0.0 || !(u.warm_up_time_constant_s > 0.0)) return 0.0;
  return u.warm_up_amplitude_g * std::exp(-(t - on_since_s_) / u.warm_up_time_constant_s);
}

double StationSim::dmm_read_V(double range_V, double nplc) {
  return dmm_read_V(range_V, nplc, now_s());
}

double StationSim::dmm_read_V(double range_V, double nplc, double at_s) {
  std::lock_guard lock(mutex_);
  const double t = at_s;
  const double temperature = chamber_C_locked(t);
  const UnitSim& u = options_.unit;
  const double integration_s = nplc / kLineHz;
  std::normal_distribution<double> n(0.0, 1.0);
  const double k1 = k1_at(temperature);
  const double noise_g = u.white_noise_g / std::sqrt(integration_s) * n(rng_);
  const double drift_g = drift_g_locked(t) + warm_up_g_locked(t);
  const double v_input =
      dead_band_output_V_locked(t, true_output_V(head_true_angle_deg_locked(t), temperature), k1);
  const double v_true =
      powered_ ? (v_input + (noise_g + drift_g + turn_on_k0_g_) * k1 * options_.resistance_ohm) *
                     (1.0 + turn_on_k1_rel_)
               : 0.0;
  const DmmSim& d = options_.dmm;
  const double range = dmm_range_for(range_V);
  double gain = d.gain_error, offset = d.offset_V;
  for (const auto& e : d.range_errors) {
    if (std::abs(e.range_V - range) <= 1e-12 * range) {
      gain = e.gain_error;
      offset = e.offset_V;
    }
  }
  double v = v_true * (1.0 + gain) + offset + d.noise_V_at_1plc / std::sqrt(nplc) * n(rng_);
  if (std::abs(v) > 1.2 * range) return v > 0 ? 9.9e37 : -9.9e37;
  const double step = range * std::pow(10.0, -std::floor(d.resolution_digits));
  v = std::round(v / step) * step;
  return v;
}

void StationSim::supply_output(bool on) {
  std::lock_guard lock(mutex_);
  if (on && !powered_) {
    // A turn-on: the unit settles to a bias and a scale factor of this turn-on's own.
    // From a generator of their own: the k-th turn-on's values depend on the seed alone, not on
    // how many readings came before it.
    std::normal_distribution<double> n(0.0, 1.0);
    turn_on_k0_g_ = options_.unit.turn_on_k0_sigma_g * n(turn_on_rng_);
    turn_on_k1_rel_ = options_.unit.turn_on_k1_sigma_ppm * 1e-6 * n(turn_on_rng_);
    on_since_s_ = now_s();
  }
  powered_ = on;
}

bool StationSim::supply_output_on() const {
  std::lock_guard lock(mutex_);
  return powered_;
}

double StationSim::supply_current_A() {
  std::lock_guard lock(mutex_);
  if (!powered_) return 0.0;
  const double t = now_s();
  const double output_A =
      true_output_V(head_true_angle_deg_locked(t), chamber_C_locked(t)) / options_.resistance_ohm;
  return options_.unit.supply_current_A + std::abs(output_A);
}

double StationSim::level_rad() {
  std::lock_guard lock(mutex_);
  std::normal_distribution<double> n(0.0, 1.0);
  return options_.level_angle_rad + options_.level_noise_rad * n(level_rng_);
}

void StationSim::chamber_set_C(double setpoint_C) {
  std::lock_guard lock(mutex_);
  const double t = now_s();
  chamber_from_C_ = chamber_C_locked(t);
  chamber_set_C_ = setpoint_C;
  chamber_set_s_ = t;
}

double StationSim::chamber_C() {
  std::lock_guard lock(mutex_);
  return chamber_C_locked(now_s());
}

}  // namespace accelcal::simulator
