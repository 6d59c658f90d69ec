#include "accelcal/analysis/static_tests_json.hpp"

#include <fmt/format.h>

namespace accelcal::analysis {

namespace {

std::string text_or(const Json& j, const char* key, const char* fallback) {
  return j.contains(key) && j[key].is_string() ? j[key].get<std::string>() : fallback;
}

void print_warm_up(std::ostream& out, const Json& doc) {
  out << fmt::format("  band ±{:g} µg about the final value, a reading every {:g} s\n",
                     doc["band_ug"].get<double>(), doc["interval_s"].get<double>());
  for (const auto& r : doc["runs"]) {
    if (!r.contains("time_constant_s")) {
      out << fmt::format("  run {}: {}\n", r["run"].get<long>(), text_or(r, "reason", ""));
      continue;
    }
    const Json& seen = r["observed_time_to_band_s"];
    out << fmt::format(
        "  run {}: final {:.2f} µg, transient {:+.2f} ± {:.2f} µg, time constant {:.1f} ± {:.1f} "
        "s; within the band after {:.0f} ± {:.0f} s (fit), {} (readings)\n",
        r["run"].get<long>(), r["final_ug"].get<double>(), r["amplitude_ug"].get<double>(),
        r["u_amplitude_ug"].get<double>(), r["time_constant_s"].get<double>(),
        r["u_time_constant_s"].get<double>(), r["time_to_band_s"].get<double>(),
        r["u_time_to_band_s"].get<double>(),
        seen.is_null() ? std::string("not within it") : fmt::format("{:g} s", seen.get<double>()));
  }
}

void print_bias_stability(std::ostream& out, const Json& doc) {
  for (const auto& r : doc["runs"]) {
    if (!r.contains("stability_ug")) {
      out << fmt::format("  run {}: {}\n", r["run"].get<long>(), text_or(r, "reason", ""));
      continue;
    }
    const Json& ci = r["stability_interval_95_ug"];
    out << fmt::format(
        "  run {}: {} averages of {:g} s, mean {:.2f} µg, bias stability {:.3g} µg (95 %: "
        "{:.3g} to {:.3g})\n",
        r["run"].get<long>(), r["averages"].get<long>(), doc["average_s"].get<double>(),
        r["mean_ug"].get<double>(), r["stability_ug"].get<double>(), ci[0].get<double>(),
        ci[1].get<double>());
    out << "    Allan deviation:";
    for (const auto& p : r["allan"])
      out << fmt::format("  {:g} s {:.3g} µg", p["tau_s"].get<double>(),
                         p["adev_ug"].get<double>());
    out << '\n';
  }
}

void print_threshold(std::ostream& out, const Json& doc) {
  for (const auto& r : doc["runs"]) {
    for (const auto& in : r["inputs"]) {
      out << fmt::format("  run {}, about {:g} g ({}):\n", r["run"].get<long>(),
                         in["input_g"].get<double>(), in["kind"].get<std::string>());
      for (const auto& s : in["steps"]) {
        out << fmt::format(
            "    step {:>8.3g} µg  applied {:8.3f} ± {:.3f} µg  output change "
            "{:8.3f} ± {:.3f} µg  ratio {:5.2f} ± {:.2f}  {}\n",
            s["step_ug"].get<double>(), s["applied_ug"].get<double>(),
            s["u_applied_ug"].get<double>(), s["change_ug"].get<double>(),
            s["u_change_ug"].get<double>(), s["ratio"].get<double>(), s["u_ratio"].get<double>(),
            s["passed"].get<bool>() ? "passes" : "fails");
      }
      const Json& res = in["result_ug"];
      out << "    " << in["kind"].get<std::string>() << ": "
          << (res.is_null()
                  ? std::string("above the largest step")
                  : fmt::format("{:.3g} µg (u {:.2g} µg of its input){}", res.get<double>(),
                                in["u_result_ug"].get<double>(),
                                in["below_ug"].is_null()
                                    ? std::string()
                                    : fmt::format(", the next step below, {:.3g} µg, fails",
                                                  in["below_ug"].get<double>())))
          << '\n';
    }
  }
}

}  // namespace

void print_turn_on(std::ostream& out, const Json& t) {
  out << "\nTurn-on to turn-on repeatability, unit " << t["unit"].get<std::string>() << " ("
      << t["turn_ons"].get<int>() << " turn-ons):\n";
  if (!t["usable"].get<bool>()) {
    out << "  not evaluated: " << t["reason"].get<std::string>() << '\n';
    return;
  }
  for (const auto& q : t["quantities"]) {
    const auto& ci = q["sigma_turn_on_interval_95"];
    out << fmt::format(
        "  {:<12} mean {:.8g}  s across turn-ons {:.3g}  in-run {:.3g}  turn-on "
        "sigma {:.3g} (95 %: {:.2g} to {:.2g})\n",
        q["quantity"].get<std::string>(), q["mean"].get<double>(), q["s_between"].get<double>(),
        q["s_in_run"].get<double>(), q["sigma_turn_on"].get<double>(), ci[0].get<double>(),
        ci[1].get<double>());
  }
}

void print_static_test(std::ostream& out, const std::string& key, const Json& doc) {
  const char* title = key == "warm_up"          ? "Warm-up"
                      : key == "bias_stability" ? "Short-term bias stability"
                                                : "Threshold and resolution";
  out << '\n' << title << ", unit " << doc["unit"].get<std::string>() << ":\n";
  if (key == "warm_up") print_warm_up(out, doc);
  if (key == "bias_stability") print_bias_stability(out, doc);
  if (key == "threshold") print_threshold(out, doc);
  if (!doc["usable"].get<bool>())
    out << "  not usable: " << doc["reason"].get<std::string>() << '\n';
}

}  // namespace accelcal::analysis
