// A physical twin of a tumble station ([YuXiong2018] §2): the accelerometer with its static
// model, noise (white, flicker as bias instability, random walk) and temperature sensitivity;
// the dividing head with its encoder's periodic angle error and settling; the DMM with gain and
// offset errors, noise falling with NPLC and a finite resolution; the base level; and a chamber
// with first-order thermal dynamics. Time runs `time_scale` times faster than the wall clock,
// so that a simulated hour passes in seconds. Thread-safe: the SCPI servers of the DMM and the
// head share one station.
#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <mutex>
#include <random>
#include <string>
#include <vector>

#include "accelcal/model/static_model.hpp"

namespace accelcal::simulator {

struct UnitSim {
  model::Coefficients coefficients;  ///< the true values (SI: A/g, g, g/g^2, rad)
  model::Mounting mounting = model::Mounting::output_axis_along_head;
  double white_noise_g = 1e-6;  ///< of the indicated acceleration, over a 1 s average
  double bias_instability_g = 0.0;
  double random_walk_g_per_sqrt_s = 0.0;
  double k0_tc_g_per_C = 0.0;    ///< bias change per degree from reference_C
  double k1_tc_ppm_per_C = 0.0;  ///< scale-factor change per degree
  double reference_C = 23.0;
  double supply_current_A = 0.025;  ///< drawn from its power supply while on (output current apart)
  /// At each turn-on the bias and the scale factor take new values about their own, normal with
  /// these standard deviations (turn-on to turn-on repeatability).
  double turn_on_k0_sigma_g = 0.0;
  double turn_on_k1_sigma_ppm = 0.0;
  /// After each turn-on the bias settles exponentially: warm_up_amplitude_g above its final
  /// value at the turn-on, decaying with warm_up_time_constant_s. The unit is warm at the start.
  double warm_up_amplitude_g = 0.0;
  double warm_up_time_constant_s = 0.0;
  /// The input is seen only in changes of at least this much: the indicated acceleration
  /// stays where it was until its input has moved by dead_band_g (threshold, resolution). The
  /// state moves when the head comes to rest after a move, so that it depends on the moves
  /// and not on when the readings are taken.
  double dead_band_g = 0.0;
};

/// How the unit changes between calibrations (issue 19): a steady drift of its scale factor and
/// bias, and a random walk in calendar time, from the date its coefficients hold.
struct AgingSim {
  double k1_ppm_per_year = 0.0;
  double k0_g_per_year = 0.0;
  double k1_walk_ppm_per_sqrt_year = 0.0;
  double k0_walk_g_per_sqrt_year = 0.0;
  std::uint64_t seed = 1;  ///< the walk's path: one seed, one unit's life
};

/// The unit `years` (>= 0) after the date its coefficients hold. The walk is drawn day by day
/// from `aging.seed`, so that one unit aged to two dates follows one path (to within the
/// last day).
UnitSim aged(const UnitSim& unit, const AgingSim& aging, double years);

struct Harmonic {
  int order = 1;
  double amplitude_arcsec = 0.0;
  double phase_rad = 0.0;
};

struct HeadSim {
  double rate_deg_per_s = 30.0;
  double settle_s = 2.0;  ///< after arriving, the angle error decays with this time constant
  double overshoot_deg = 0.05;
  std::vector<Harmonic> angle_error;  ///< actual = commanded + sum a_k sin(k theta + phi_k)
  /// The error of particular indexing angles, added at rest there: a grating's ruling error at
  /// the lines a plan uses (a test design's simulated campaigns draw them from the encoder's
  /// specification).
  struct PositionError {
    double angle_deg;
    double error_rad;
  };
  std::vector<PositionError> position_errors;
};

struct DmmSim {
  std::string identity = "HEWLETT-PACKARD,34401A,0,11-5-2";
  double gain_error = 0.0;  ///< relative, on every range without its own
  double offset_V = 0.0;
  /// Errors of particular ranges: (range_V, gain_error, offset_V), overriding the above there.
  struct RangeError {
    double range_V;
    double gain_error;
    double offset_V;
  };
  std::vector<RangeError> range_errors;
  double noise_V_at_1plc = 1e-6;  ///< reading noise at 1 NPLC; falls as 1/sqrt(NPLC)
  double resolution_digits = 6.5;
  std::vector<double> ranges_V{0.1, 1.0, 10.0, 100.0, 1000.0};
};

struct StationSimOptions {
  UnitSim unit;
  HeadSim head;
  DmmSim dmm;
  double resistance_ohm = 500.0;
  double gravity_g = 1.0;
  double level_angle_rad = 0.0;
  double level_noise_rad = 0.0;
  double chamber_start_C = 23.0;
  double chamber_time_constant_s = 600.0;
  double time_scale = 1.0;  ///< simulated seconds per wall second
  /// The clock moves only when told (StationSim::set_time_s), not with the wall clock: a
  /// program driving the station in its own time (a test design's simulated campaigns), or
  /// the SCPI servers' clients with SIM:TIME and READ? ([simulator] clock = "commands"), so
  /// that the station's state is a function of its commands and not of the host's scheduling.
  bool manual_clock = false;
  /// The simulated date and time the campaign starts at (the station's clock, UTC,
  /// utc::format), when the station file sets one; empty: the host's clock.
  std::string start_utc;
  std::uint64_t seed = 1;
  void validate() const;
};

class StationSim {
 public:
  explicit StationSim(StationSimOptions options);

  /// Simulated seconds since the start.
  double now_s() const;
  /// With options.manual_clock: moves the clock to `t_s` (never back). Throws accelcal::Error
  /// on a station whose clock is the wall clock's.
  void set_time_s(double t_s);

  // Dividing head.
  void head_move(double angle_deg);
  double head_position_deg();  ///< the encoder's reading (commanded path, no angle error)
  bool head_settled();

  // DMM: one reading on a range at an integration time; throws nothing: an input beyond the
  // range reads as the SCPI overload value 9.9E37.
  double dmm_read_V(double range_V, double nplc);
  /// The same at simulated time `at_s` (not before the last reading's): a sample of a READ?
  /// integrating after others.
  double dmm_read_V(double range_V, double nplc, double at_s);
  double dmm_range_for(double range_V) const;  ///< the smallest range >= range_V
  const DmmSim& dmm() const { return options_.dmm; }

  // The unit's power supply: the unit is powered from the start; with the supply's output off it
  // gives no output and draws nothing.
  void supply_output(bool on);
  bool supply_output_on() const;
  /// The current the unit draws now, A: its own and its output current.
  double supply_current_A();

  // Level and chamber.
  double level_rad();
  void chamber_set_C(double setpoint_C);
  double chamber_C();

  const StationSimOptions& options() const { return options_; }
  /// The true output voltage at an indexing angle at rest (no noise, no DMM error): for tests.
  double true_output_V(double angle_deg, double temperature_C) const;

 private:
  double head_true_angle_deg_locked(double t);
  double chamber_C_locked(double t);
  double drift_g_locked(double t);
  double with_angle_error(double angle_deg) const;
  double k1_at(double temperature_C) const;
  double at_position_deg_locked() const;
  void settle_dead_band_locked(double t);
  double dead_band_output_V_locked(double t, double v_true, double k1_A_per_g);
  double warm_up_g_locked(double t) const;

  StationSimOptions options_;
  std::chrono::steady_clock::time_point start_;
  mutable std::mutex mutex_;
  // One generator per kind of draw, so that each sequence depends on its own queries alone: the
  // k-th DMM reading's noise is the same however often the level was read before it.
  std::mt19937_64 rng_;          ///< the DMM readings' noise (the unit's and the DMM's)
  std::mt19937_64 turn_on_rng_;  ///< the turn-ons' departures (UnitSim::turn_on_*)
  std::mt19937_64 drift_rng_;    ///< the drift's steps on its grid (drift_g_locked)
  std::mt19937_64 level_rng_;    ///< the level's noise
  // Head motion: from from_deg at move_start_s towards target_deg.
  double from_deg_ = 0.0, target_deg_ = 0.0, move_start_s_ = 0.0;
  // Chamber: first order from start_C at set_s towards setpoint.
  double chamber_from_C_, chamber_set_C_, chamber_set_s_ = 0.0;
  // Drift: flicker as a bank of first-order Markov processes, plus a random walk.
  std::vector<double> markov_state_, markov_tau_s_;
  double walk_g_ = 0.0;
  double drift_steps_ = 0.0;  ///< grid points of the drift taken (drift_g_locked)
  bool powered_ = true;
  double turn_on_k0_g_ = 0.0, turn_on_k1_rel_ = 0.0;  ///< this turn-on's departures
  double on_since_s_ = -1e300;                        ///< the last turn-on (warm at the start)
  double held_V_ = 0.0;                               ///< the dead band's output
  bool held_ = false;
  bool arrival_pending_ = true;  ///< the head has not yet come to rest at its last target
  std::atomic<double> manual_time_s_{0.0};
};

}  // namespace accelcal::simulator
