// The static tests' JSON documents.
#include "accelcal/analysis/static_tests_json.hpp"
#include "accelcal/analysis/static_tests.hpp"

namespace accelcal::analysis {

namespace {

constexpr double kUg = 1e6;  // g to µg

Json micro(const std::vector<double>& g) {
  Json out = Json::array();
  for (double v : g) out.push_back(v * kUg);
  return out;
}

Json optional_micro(const std::optional<double>& g) {
  return g ? Json(*g * kUg) : Json(nullptr);
}

Json reason_of(bool usable, const std::string& reason) {
  return usable ? Json(nullptr) : Json(reason);
}

// A test's verdict over its runs: usable when every run is.
template <class R>
std::pair<bool, std::string> overall(const std::vector<R>& runs) {
  if (runs.empty()) return {false, "the run has no readings"};
  for (const auto& r : runs) {
    if (!r.usable) return {false, r.reason};
  }
  return {true, ""};
}

}  // namespace

Json warm_up_json(const std::string& unit, const std::vector<WarmUpResult>& runs, long late,
                  const calibration::Sequence::WarmUp& spec) {
  Json rs = Json::array();
  for (const WarmUpResult& w : runs) {
    Json j{{"run", w.run}, {"usable", w.usable}, {"reason", reason_of(w.usable, w.reason)}};
    if (w.fit.usable) {
      j["final_ug"] = w.fit.final_value * kUg;
      j["u_final_ug"] = w.fit.u_final() * kUg;
      j["amplitude_ug"] = w.fit.amplitude * kUg;
      j["u_amplitude_ug"] = w.fit.u_amplitude() * kUg;
      j["time_constant_s"] = w.fit.time_constant;
      j["u_time_constant_s"] = w.fit.u_time_constant();
      j["residual_sd_ug"] = w.fit.residual_std * kUg;
      j["serial_correlation"] = w.serial_correlation;
      j["time_to_band_s"] = w.time_to_band_s;
      j["u_time_to_band_s"] = w.u_time_to_band_s;
    }
    j["observed_time_to_band_s"] =
        w.observed_time_to_band_s ? Json(*w.observed_time_to_band_s) : Json(nullptr);
    j["samples_per_reading"] = w.series.samples;
    j["t_s"] = w.series.t_s;
    j["a_ug"] = micro(w.series.a_g);
    rs.push_back(j);
  }
  const auto [usable, reason] = overall(runs);
  return {{"unit", unit},
          {"band_ug", spec.band_g * kUg},
          {"cool_down_s", spec.cool_down_s},
          {"duration_s", spec.duration_s},
          {"interval_s", spec.interval_s},
          {"late_readings", late},
          {"usable", usable},
          {"reason", reason_of(usable, reason)},
          {"runs", rs},
          {"method",
           "the output at one position from the turn-on, as indicated acceleration (output / "
           "nominal output at +1 g); least squares a(t) = final + amplitude exp(-t / "
           "time_constant); time to band = time_constant ln(|amplitude| / band) (IEEE 1293 "
           "12.3)"}};
}

Json bias_stability_json(const std::string& unit, const std::vector<BiasStabilityResult>& runs,
                         long late, const calibration::Sequence::BiasStability& spec) {
  Json rs = Json::array();
  for (const BiasStabilityResult& b : runs) {
    Json j{{"run", b.run},
           {"usable", b.usable},
           {"reason", reason_of(b.usable, b.reason)},
           {"readings", b.series.a_g.size()},
           {"averages", b.averages_g.size()}};
    if (b.usable) {
      j["mean_ug"] = b.mean_g * kUg;
      j["stability_ug"] = b.stability_g * kUg;
      j["stability_interval_95_ug"] = {b.stability_lower_g * kUg, b.stability_upper_g * kUg};
    }
    Json allan = Json::array();
    for (const stats::AllanPoint& p : b.allan) {
      allan.push_back({{"tau_s", p.tau_s},
                       {"adev_ug", p.deviation * kUg},
                       {"ci_68_ug", {optional_micro(p.ci_low), optional_micro(p.ci_high)}},
                       {"edf", p.edf}});
    }
    j["allan"] = allan;
    j["averages_ug"] = micro(b.averages_g);
    rs.push_back(j);
  }
  const auto [usable, reason] = overall(runs);
  return {{"unit", unit},
          {"duration_s", spec.duration_s},
          {"interval_s", spec.interval_s},
          {"average_s", spec.average_s},
          {"late_readings", late},
          {"usable", usable},
          {"reason", reason_of(usable, reason)},
          {"runs", rs},
          {"method",
           "a record at one position (IA horizontal: the bias); the standard deviation of its "
           "consecutive averages over average_s (GJB 1037A bias stability), with a 95 % "
           "chi-square interval; the overlapping Allan deviation of the same record (IEEE 952)"}};
}

Json threshold_json(const std::string& unit, const std::vector<ThresholdResult>& runs,
                    const calibration::Sequence::Threshold& spec) {
  Json rs = Json::array();
  for (const ThresholdResult& r : runs) {
    Json inputs = Json::array();
    for (const ThresholdInput& in : r.inputs) {
      Json steps = Json::array();
      for (const ThresholdStep& s : in.steps) {
        steps.push_back({{"step_ug", s.step_g * kUg},
                         {"applied_ug", s.applied_g * kUg},
                         {"u_applied_ug", s.u_applied_g * kUg},
                         {"change_ug", s.change_g * kUg},
                         {"u_change_ug", s.u_change_g * kUg},
                         {"ratio", s.ratio},
                         {"u_ratio", s.u_ratio},
                         {"passed", s.passed}});
      }
      inputs.push_back({{"input_g", in.input_g},
                        {"kind", in.kind},
                        {"result_ug", optional_micro(in.result_g)},
                        {"u_result_ug", optional_micro(in.u_result_g)},
                        {"below_ug", optional_micro(in.below_g)},
                        {"steps", steps}});
    }
    rs.push_back({{"run", r.run},
                  {"usable", r.usable},
                  {"reason", reason_of(r.usable, r.reason)},
                  {"inputs", inputs}});
  }
  const auto [usable, reason] = overall(runs);
  return {{"unit", unit},
          {"fraction", spec.fraction},
          {"cycles", spec.cycles},
          {"usable", usable},
          {"reason", reason_of(usable, reason)},
          {"runs", rs},
          {"method",
           "about each input the head tilted by each step and back, cycles times; a step "
           "passes when the output change is at least fraction of the change its input gives "
           "(nominal output at +1 g); the result is the smallest step from which every larger "
           "one passes (IEEE 1293 12.3)"}};
}

}  // namespace accelcal::analysis
