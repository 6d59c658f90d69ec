// The other static tests' arithmetic (analysis/static_tests.hpp, fit/exponential.hpp) on data
// with known answers, the plan tables they read (calibration::parse_sequence) and the simulated
// unit's warm-up and dead band (simulator::StationSim).
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <random>
#include <thread>
#include <vector>

#include "accelcal/analysis/static_tests.hpp"
#include "accelcal/calibration/sequence.hpp"
#include "accelcal/core/error.hpp"
#include "accelcal/fit/exponential.hpp"
#include "accelcal/simulator/station_sim.hpp"
#include "accelcal/stats/summary.hpp"

namespace accelcal {
namespace {

std::vector<double> times(int n, double dt) {
  std::vector<double> t;
  for (int i = 0; i < n; ++i) t.push_back(i * dt);
  return t;
}

TEST(FitExponential, RecoversAnExactTransient) {
  const auto t = times(60, 1.0);
  std::vector<double> y;
  for (double x : t) y.push_back(5.0 + 3.0 * std::exp(-x / 7.0));
  const fit::ExponentialFit f = fit::fit_exponential(t, y);
  ASSERT_TRUE(f.usable) << f.reason;
  // Exact data: the parameters to the search's tolerance (Brent to 40 bits of log tau).
  EXPECT_NEAR(f.final_value, 5.0, 1e-9);
  EXPECT_NEAR(f.amplitude, 3.0, 1e-9);
  EXPECT_NEAR(f.time_constant, 7.0, 1e-8);
  EXPECT_LT(f.residual_std, 1e-9);
}

TEST(FitExponential, NoisyTransientWithinItsUncertainty) {
  // 200 records of y = 1 + 2 exp(-t / 20) with normal noise of 0.05 (std::mt19937_64 seed
  // 2021): the time constant lies within 2 u of 20 in about 95 % of them.
  std::mt19937_64 rng(2021);
  std::normal_distribution<double> noise(0.0, 0.05);
  const auto t = times(100, 1.0);
  int within = 0;
  for (int k = 0; k < 200; ++k) {
    std::vector<double> y;
    for (double x : t) y.push_back(1.0 + 2.0 * std::exp(-x / 20.0) + noise(rng));
    const fit::ExponentialFit f = fit::fit_exponential(t, y);
    ASSERT_TRUE(f.usable) << f.reason;
    within += std::abs(f.time_constant - 20.0) <= 2.0 * f.u_time_constant();
  }
  // Binomial(200, 0.95): 183 to 197 hold 99.7 % of it.
  EXPECT_GE(within, 183);
  EXPECT_LE(within, 197);
}

TEST(FitExponential, AFlatRecordIsNotUsable) {
  const auto t = times(30, 1.0);
  std::vector<double> y(t.size(), 4.0);
  for (std::size_t i = 0; i < y.size(); ++i) y[i] += (i % 2 ? 1e-3 : -1e-3);
  const fit::ExponentialFit f = fit::fit_exponential(t, y);
  EXPECT_FALSE(f.usable);
  EXPECT_NE(f.reason.find("no transient"), std::string::npos) << f.reason;
  EXPECT_THROW(fit::fit_exponential(std::vector<double>{0, 1, 2}, std::vector<double>{1, 2, 3}),
               Error);
}

TEST(WarmUp, TimeToBandFromTheFitAndTheReadings) {
  // 50 ug above a final 100 ug, tau 30 s, read every 2 s: within 5 ug after 30 ln(10) = 69.1 s.
  analysis::RecordSeries s;
  s.run = 1;
  s.samples = 1;
  for (double x : times(200, 2.0)) {
    s.t_s.push_back(x);
    s.a_g.push_back(100e-6 + 50e-6 * std::exp(-x / 30.0));
  }
  calibration::Sequence::WarmUp spec;
  spec.band_g = 5e-6;
  const analysis::WarmUpResult w = analysis::warm_up(s, spec);
  ASSERT_TRUE(w.usable) << w.reason;
  EXPECT_NEAR(w.time_to_band_s, 30.0 * std::log(10.0), 1e-6);
  // The first reading within the band with all after it: 70 s (69.1 s lies between 68 and 70).
  ASSERT_TRUE(w.observed_time_to_band_s);
  EXPECT_DOUBLE_EQ(*w.observed_time_to_band_s, 70.0);
}

TEST(BiasStability, AveragesTheirSpreadAndInterval) {
  // Readings 1 s apart in blocks of 10 of 0, 2, 0, 2, ... ug: averages alternate 0 and 2 ug.
  analysis::RecordSeries s;
  s.run = 1;
  s.samples = 1;
  for (int i = 0; i < 200; ++i) {
    s.t_s.push_back(i);
    s.a_g.push_back((i / 10) % 2 ? 2e-6 : 0.0);
  }
  calibration::Sequence::BiasStability spec;
  spec.duration_s = 200;
  spec.interval_s = 1;
  spec.average_s = 10;
  const analysis::BiasStabilityResult b = analysis::bias_stability(s, spec);
  ASSERT_TRUE(b.usable) << b.reason;
  ASSERT_EQ(b.averages_g.size(), 20u);
  EXPECT_NEAR(b.mean_g, 1e-6, 1e-15);
  // 20 values of ±1 ug about their mean: s = sqrt(20 / 19) ug.
  EXPECT_NEAR(b.stability_g, std::sqrt(20.0 / 19.0) * 1e-6, 1e-15);
  EXPECT_LT(b.stability_lower_g, b.stability_g);
  EXPECT_GT(b.stability_upper_g, b.stability_g);
  ASSERT_FALSE(b.allan.empty());
  EXPECT_DOUBLE_EQ(b.allan[0].tau_s, 1.0);
}

// A threshold run's readings: at each position the unit reads K (a - a_held) where a_held
// follows the input only in changes of at least `dead_band_g` (the simulator's model).
std::vector<analysis::RecordReading> threshold_readings(
    const calibration::Sequence::Threshold& spec, double dead_band_g, double volts_per_g) {
  std::vector<analysis::RecordReading> out;
  double held = -1.0;
  long step = 0;
  for (const auto& p : calibration::threshold_points(spec)) {
    const double a = std::sin(p.angle_deg * M_PI / 180.0);
    if (std::abs(a - held) >= dead_band_g) held = a;
    for (long k = 0; k < 4; ++k) {
      analysis::RecordReading r;
      r.step = step;
      r.repeat = 1;
      r.angle_deg = p.angle_deg;
      r.head_deg = p.angle_deg;
      r.output_V = volts_per_g * held + (k % 2 ? 1e-8 : -1e-8);
      out.push_back(r);
    }
    ++step;
  }
  return out;
}

TEST(Threshold, SmallestPassingStepAboveTheDeadBand) {
  calibration::Sequence::Threshold spec;
  spec.inputs_g = {0.0, 0.5};
  spec.steps_g = {1e-6, 3e-6, 10e-6, 30e-6};
  spec.cycles = 2;
  const auto readings = threshold_readings(spec, 5e-6, 0.1);
  const analysis::ThresholdResult r = analysis::threshold(readings, 1, spec, 0.1, 1.0, 1e-7);
  ASSERT_TRUE(r.usable) << r.reason;
  ASSERT_EQ(r.inputs.size(), 2u);
  for (const auto& in : r.inputs) {
    ASSERT_TRUE(in.result_g);
    EXPECT_NEAR(*in.result_g, 10e-6, 1e-9);  // the first step >= the 5 ug dead band
    ASSERT_TRUE(in.below_g);
    EXPECT_NEAR(*in.below_g, 3e-6, 1e-9);
    EXPECT_FALSE(in.steps[0].passed);
    EXPECT_NEAR(in.steps[3].ratio, 1.0, 1e-3);
  }
  EXPECT_EQ(r.inputs[0].kind, "threshold");
  EXPECT_EQ(r.inputs[1].kind, "resolution");
  // About 0.5 g a step's input is g cos(30 deg) dtheta: its u from the encoder is cos 30 deg of
  // that about 0 g.
  EXPECT_NEAR(r.inputs[1].steps[0].u_applied_g / r.inputs[0].steps[0].u_applied_g,
              std::cos(M_PI / 6.0), 1e-4);
}

TEST(Threshold, PositionsNotAsPlannedAreNotUsable) {
  // A run whose steps are not the plan's (one renumbered, as an imported file might): said so,
  // not a crash.
  calibration::Sequence::Threshold spec;
  spec.inputs_g = {0.0};
  spec.steps_g = {1e-6, 10e-6};
  auto readings = threshold_readings(spec, 5e-6, 0.1);
  for (auto& r : readings) {
    if (r.step == 3) r.step = 40;
  }
  const analysis::ThresholdResult r = analysis::threshold(readings, 1, spec, 0.1, 1.0, 1e-7);
  EXPECT_FALSE(r.usable);
  EXPECT_NE(r.reason.find("not in its order"), std::string::npos) << r.reason;
}

TEST(Threshold, AllStepsWithinTheDeadBandIsNotUsable) {
  calibration::Sequence::Threshold spec;
  spec.inputs_g = {0.0};
  spec.steps_g = {1e-6, 2e-6};
  const auto readings = threshold_readings(spec, 5e-6, 0.1);
  const analysis::ThresholdResult r = analysis::threshold(readings, 1, spec, 0.1, 1.0, 1e-7);
  EXPECT_FALSE(r.usable);
  EXPECT_NE(r.reason.find("above the steps planned"), std::string::npos) << r.reason;
}

const char* kPlanHead = R"(
[sequence]
unit = "001"
samples = 2
runs = 1
)";

TEST(StaticTestPlans, TablesAreReadAndCheckedAtTheirLine) {
  const std::string warm = std::string(kPlanHead) + R"(positions_deg = [0]
[warm_up]
duration_s = 100
interval_s = 5
band = "10 ug"
)";
  const calibration::Sequence s = calibration::parse_sequence(warm, "warm.toml");
  ASSERT_TRUE(s.warm_up);
  EXPECT_DOUBLE_EQ(s.warm_up->band_g, 10e-6);
  const auto steps = calibration::expand(s);
  ASSERT_EQ(steps.size(), 21u);  // 0 to 100 s every 5 s
  EXPECT_DOUBLE_EQ(*steps.back().due_s, 100.0);

  auto refused = [](const std::string& text, const std::string& says) {
    try {
      calibration::parse_sequence(text, "plan.toml");
      ADD_FAILURE() << "accepted: " << text;
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find(says), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("plan.toml:"), std::string::npos) << e.what();
    }
  };
  refused(std::string(kPlanHead) +
              "positions_deg = [0, 90]\n[warm_up]\nduration_s = 100\n"
              "interval_s = 5\nband = \"10 ug\"\n",
          "taken at one position");
  refused(std::string(kPlanHead) +
              "positions_deg = [0]\n[bias_stability]\nduration_s = 100\n"
              "interval_s = 3\naverage_s = 10\n",
          "whole number of intervals");
  refused(std::string(kPlanHead) + "positions_deg = [0]\n[threshold]\nsteps = [\"1 ug\"]\n",
          "leave positions_deg out");
  refused(std::string(kPlanHead) + "[threshold]\nsteps = [\"5 ug\", \"2 ug\"]\n", "ascending");
  refused(std::string(kPlanHead) +
              "positions_deg = [0]\n[turn_on]\n[warm_up]\nduration_s = "
              "100\ninterval_s = 5\nband = \"10 ug\"\n",
          "a plan is one test");
  // A million readings a run, 100 000 runs: refused at its line, not expanded.
  refused(
      "[sequence]\nunit = \"001\"\nsamples = 1\nruns = 100000\npositions_deg = [0]\n"
      "[bias_stability]\nduration_s = 1000000\ninterval_s = 1\naverage_s = 10\n",
      "at most 10000000");
}

// A unit of K1 0.2 mA/g (0.1 V/g across 500 ohm) without noise, read by a DMM without noise
// and with 9 digits.
simulator::StationSimOptions quiet_station() {
  simulator::StationSimOptions o;
  o.unit.coefficients.k1_A_per_g = 0.2e-3;
  o.unit.white_noise_g = 0.0;
  o.dmm.noise_V_at_1plc = 0.0;
  o.dmm.resolution_digits = 9.5;
  return o;
}

TEST(SimUnit, WarmUpTransientAfterATurnOn) {
  simulator::StationSimOptions o = quiet_station();
  o.unit.warm_up_amplitude_g = 100e-6;
  o.unit.warm_up_time_constant_s = 50.0;
  o.time_scale = 1000.0;
  simulator::StationSim sim(o);
  const double v_per_g = 0.2e-3 * 500.0;
  // Warm at the start: no transient.
  EXPECT_NEAR(sim.dmm_read_V(1.0, 10.0, sim.now_s()) / v_per_g, 0.0, 1e-8);
  sim.supply_output(false);
  sim.supply_output(true);
  const double on = sim.now_s();
  EXPECT_NEAR(sim.dmm_read_V(1.0, 10.0, on + 50.0) / v_per_g, 100e-6 * std::exp(-1.0), 2e-7);
  EXPECT_NEAR(sim.dmm_read_V(1.0, 10.0, on + 500.0) / v_per_g, 100e-6 * std::exp(-10.0), 2e-7);
}

TEST(SimUnit, DeadBandHoldsChangesSmallerThanIt) {
  simulator::StationSimOptions o = quiet_station();
  o.unit.dead_band_g = 5e-6;
  o.head.settle_s = 0.0;
  o.time_scale = 1e5;
  simulator::StationSim sim(o);
  const double v_per_g = 0.2e-3 * 500.0;
  auto read_at = [&](double input_g) {
    sim.head_move(std::asin(input_g) * 180.0 / M_PI);
    std::this_thread::sleep_for(std::chrono::milliseconds(5));  // 500 s of the station's clock
    return sim.dmm_read_V(1.0, 10.0) / v_per_g;
  };
  EXPECT_NEAR(read_at(0.0), 0.0, 1e-9);
  EXPECT_NEAR(read_at(3e-6), 0.0, 1e-9);   // within the band: held
  EXPECT_NEAR(read_at(8e-6), 8e-6, 1e-9);  // beyond it: follows
  EXPECT_NEAR(read_at(4e-6), 8e-6, 1e-9);  // back by less than the band: held
  EXPECT_NEAR(read_at(-2e-6), -2e-6, 1e-9);
}

// Issue 45: the dead band held the output where the last reading had left it, so that a
// reading during the settling after a move (whose residual overshoot depends on the host's
// timing) moved it. Its state now moves when the head comes to rest.
TEST(SimUnit, DeadBandDoesNotDependOnWhenReadingsAreTaken) {
  simulator::StationSimOptions o = quiet_station();
  o.unit.dead_band_g = 5e-6;
  o.head.settle_s = 2.0;  // the default overshoot of 0.05 deg decays with it
  o.manual_clock = true;
  const double v_per_g = 0.2e-3 * 500.0;
  auto campaign = [&](bool read_while_settling) {
    simulator::StationSim sim(o);
    sim.head_move(30.0);
    sim.set_time_s(100.0);
    sim.head_move(0.0);  // 1 s of travel, then an overshoot of 873 ug decaying
    if (read_while_settling) {
      sim.set_time_s(114.0);  // 13 s after arriving: 1.3 ug of overshoot left
      sim.dmm_read_V(1.0, 10.0);
    }
    sim.set_time_s(200.0);
    return sim.dmm_read_V(1.0, 10.0) / v_per_g;
  };
  const double read_early = campaign(true);
  const double read_once = campaign(false);
  EXPECT_EQ(read_early, read_once);
  EXPECT_NEAR(read_once, 0.0, 1e-9);
}

// The drift is one function of the station's clock: read every second or once, the reading at
// the end is the same.
TEST(SimUnit, DriftIsAFunctionOfTheStationsClock) {
  simulator::StationSimOptions o = quiet_station();
  o.unit.bias_instability_g = 5e-6;
  o.unit.random_walk_g_per_sqrt_s = 1e-7;
  o.manual_clock = true;
  auto read_at_end = [&](double every_s) {
    simulator::StationSim sim(o);
    for (double t = every_s; t < 100.0; t += every_s) {
      sim.set_time_s(t);
      sim.dmm_read_V(1.0, 10.0);
    }
    sim.set_time_s(100.0);
    return sim.dmm_read_V(1.0, 10.0);
  };
  // Gaps within the grid's 100 steps (10 s) are stepped through: the same drift at the end.
  const double often = read_at_end(0.37);
  const double once = read_at_end(9.9);
  EXPECT_EQ(often, once);
  EXPECT_NE(once, 0.0);  // the drift is there to be compared
}

// The k-th reading's noise is the same however often the level was read before it (a
// sequencer that polls the level while it waits, as often as the host's timing lets it).
TEST(SimUnit, ReadingsDoNotDependOnOtherQueries) {
  simulator::StationSimOptions o = quiet_station();
  o.unit.white_noise_g = 3e-6;
  o.dmm.noise_V_at_1plc = 1.5e-6;
  o.level_noise_rad = 1e-6;
  o.manual_clock = true;
  auto readings = [&](int level_reads_between) {
    simulator::StationSim sim(o);
    std::vector<double> out;
    for (int i = 1; i <= 20; ++i) {
      for (int k = 0; k < level_reads_between * i; ++k) sim.level_rad();
      sim.set_time_s(i);
      out.push_back(sim.dmm_read_V(1.0, 10.0));
    }
    return out;
  };
  EXPECT_EQ(readings(0), readings(3));
}

// A gap of more than 100 grid steps between readings is crossed in one update: the
// random walk's variance is sigma² t all the same (1600 seeds: the mean square within 12 %, its
// sampling spread being 3.5 %).
TEST(SimUnit, DriftAcrossALongGapHasTheWalksVariance) {
  constexpr int kSeeds = 1600;
  const double sigma = 1e-6, t = 3e5;  // g/sqrt(s); 3e6 steps of 0.1 s
  double mean_square = 0.0;
  for (int seed = 1; seed <= kSeeds; ++seed) {
    simulator::StationSimOptions o = quiet_station();
    o.unit.random_walk_g_per_sqrt_s = sigma;
    o.seed = static_cast<std::uint64_t>(seed);
    o.manual_clock = true;
    simulator::StationSim sim(o);
    sim.set_time_s(t);
    const double g = sim.dmm_read_V(10.0, 10.0) / (0.2e-3 * 500.0);
    mean_square += g * g / kSeeds;
  }
  EXPECT_NEAR(mean_square / (sigma * sigma * t), 1.0, 0.12);
}

// The simulator is deterministic in its seed, so one campaign is one draw: over seeds, the
// scatter of 10 s averages of its readings is what its noise model says (the CLI test of the
// bias stability takes one seed's campaign against its 95 % interval).
TEST(SimUnit, ScatterOfAveragesOverSeedsIsTheNoiseModels) {
  constexpr int kSeeds = 40;
  double sum_sd = 0.0;
  for (int seed = 1; seed <= kSeeds; ++seed) {
    simulator::StationSimOptions o = quiet_station();
    o.unit.white_noise_g = 3e-6;
    o.dmm.noise_V_at_1plc = 1.5e-6;
    o.dmm.resolution_digits = 6.5;
    o.seed = static_cast<std::uint64_t>(seed);
    o.manual_clock = true;
    simulator::StationSim sim(o);
    std::vector<double> averages;
    double sum = 0.0;
    for (int i = 1; i <= 1800; ++i) {
      sim.set_time_s(2.0 * i);
      sum += sim.dmm_read_V(1.0, 10.0) / 5.0;
      if (i % 5 == 0) {
        averages.push_back(sum);
        sum = 0.0;
      }
    }
    sum_sd += *stats::summarize(averages).s / kSeeds;
  }
  // One reading: the unit's 3 ug over 1 s at 0.2 s of integration, 0.1 V/g; the DMM's 1.5 uV at
  // 1 NPLC over sqrt(10); its 1 uV digit, uniform. An average of five: over sqrt(5).
  const double unit_V = 3e-6 / std::sqrt(0.2) * 0.2e-3 * 500.0;
  const double reading_V = std::sqrt(unit_V * unit_V + 1.5e-6 * 1.5e-6 / 10.0 + 1e-12 / 12.0);
  // Each seed's s has a relative standard deviation of 1 / sqrt(2 * 359): 0.6 % over 40 seeds.
  EXPECT_NEAR(sum_sd, reading_V / std::sqrt(5.0), 0.02 * reading_V / std::sqrt(5.0));
}

}  // namespace
}  // namespace accelcal
