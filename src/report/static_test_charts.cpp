// Section 11 of the report: the other static tests (turn-on repeatability, warm-up, short-term
// bias stability, threshold and resolution), each a table and a chart of its own data.
#include <fmt/format.h>

#include <cmath>

#include "accelcal/report/page.hpp"
#include "accelcal/report/svg_chart.hpp"
#include "page_parts.hpp"

namespace accelcal::report::detail {

namespace {

std::string sig(const Json& j, const char* key, int digits) {
  const auto v = number(j, key);
  return v ? esc(significant(*v, digits)) : "—";
}

std::string plus_minus(const Json& j, const char* key, const char* u_key, int digits) {
  return sig(j, key, digits) + " ± " + sig(j, u_key, 2);
}

// A number as a span naming its place in the report's document (`path`.`key`), so that a
// reader of the page (and its test) finds the full-precision value it is rounded from.
std::string value(const Json& j, const std::string& path, const char* key, int digits) {
  const auto v = number(j, key);
  if (!v) return "—";
  return "<span class=\"value\" data-path=\"" + esc(path + "." + key) + "\">" +
         esc(significant(*v, digits)) + "</span>";
}

std::string not_usable(const Json& t) {
  return t.value("usable", false) ? std::string()
                                  : "<p>Not usable: " + esc(text(t, "reason")) + ".</p>\n";
}

std::string warm_up_part(const Json& t) {
  std::string o = "<h3 id=\"warm-up\">Warm-up</h3>\n" + not_usable(t);
  std::string rows;
  for (std::size_t i = 0; i < t["runs"].size(); ++i) {
    const Json& r = t["runs"][i];
    if (!r.contains("time_constant_s")) continue;
    const std::string path = "warm_up.runs." + std::to_string(i);
    rows += row({esc(text(r, "run")), plus_minus(r, "final_ug", "u_final_ug", 5),
                 plus_minus(r, "amplitude_ug", "u_amplitude_ug", 4),
                 value(r, path, "time_constant_s", 4) + " ± " + sig(r, "u_time_constant_s", 2),
                 value(r, path, "time_to_band_s", 4) + " ± " + sig(r, "u_time_to_band_s", 2),
                 sig(r, "observed_time_to_band_s", 4), sig(r, "residual_sd_ug", 3)});
    const double final_ug = number(r, "final_ug").value_or(0.0);
    const double a = number(r, "amplitude_ug").value_or(0.0);
    const double tau = number(r, "time_constant_s").value_or(1.0);
    const double band = number(t, "band_ug").value_or(0.0);
    Series data{"readings", {}, {}, Mark::points, kColors[0], false, {}, {}};
    Series model{"fitted transient", {}, {}, Mark::line, kColors[1], false, {}, {}};
    Band within{"band about the final value", {}, {}, {}, "#e2efda"};
    for (std::size_t p = 0; p < r["t_s"].size(); ++p) {
      const double ts = r["t_s"][p].get<double>();
      data.x.push_back(ts);
      data.y.push_back(r["a_ug"][p].get<double>());
      model.x.push_back(ts);
      model.y.push_back(final_ug + a * std::exp(-ts / tau));
      within.x.push_back(ts);
      within.low.push_back(final_ug - band);
      within.high.push_back(final_ug + band);
    }
    Chart chart("chart-warm-up-" + text(r, "run"),
                "Output from the turn-on, unit " + text(t, "unit") + ", run " + text(r, "run"),
                Axis{"time from the turn-on", "s", false, {}, {}, {}},
                Axis{"indicated acceleration", "µg", false, {}, {}, {}});
    chart.add(std::move(within));
    chart.add(std::move(data));
    chart.add(std::move(model));
    if (const auto tb = number(r, "time_to_band_s"))
      chart.add(Rule{true, *tb, "within the band (fit)", "#7f7f7f", true, 0, false});
    o += figure(chart.svg(),
                "The output at one position from the turn-on, the fitted "
                "exponential transient and the band about its final value.");
  }
  o += "<table>\n" +
       row({"Run", "Final value (µg), ± u", "Transient at turn-on (µg), ± u",
            "Time constant (s), ± u", "Time to band, fit (s), ± u", "Time to band, readings (s)",
            "Residual s (µg)"},
           true) +
       rows + "</table>\n";
  o += "<p>Band ±" + sig(t, "band_ug", 3) + " µg about the final value; a reading every " +
       sig(t, "interval_s", 3) + " s from the turn-on after " + sig(t, "cool_down_s", 3) +
       " s off. Least squares of a(t) = final + A exp(−t/τ); the time to band is τ ln(|A|/band), "
       "its u from the fit's covariance, scaled by the residuals' serial correlation.</p>\n";
  return o;
}

// The record's averages in time order, with the mean and the mean ± the bias stability.
std::string averages_chart(const Json& t, const Json& r) {
  const double average_s = number(t, "average_s").value_or(1.0);
  const double mean = number(r, "mean_ug").value_or(0.0);
  const double s = number(r, "stability_ug").value_or(0.0);
  Series averages{"averages", {}, {}, Mark::points, kColors[0], false, {}, {}};
  for (std::size_t k = 0; k < r["averages_ug"].size(); ++k) {
    averages.x.push_back((static_cast<double>(k) + 0.5) * average_s);
    averages.y.push_back(r["averages_ug"][k].get<double>());
  }
  if (averages.x.empty()) return "";
  Chart chart("chart-bias-averages-" + text(r, "run"),
              "Bias averaged over " + sig(t, "average_s", 3) + " s, unit " + text(t, "unit") +
                  ", run " + text(r, "run"),
              Axis{"time", "s", false, {}, {}, {}}, Axis{"bias", "µg", false, {}, {}, {}});
  chart.add(std::move(averages));
  chart.add(Rule{false, mean, "mean", "#7f7f7f", true, 0, false});
  chart.add(Rule{false, mean + s, "mean + s", "#c00000", true, 0, false});
  chart.add(Rule{false, mean - s, "mean − s", "#c00000", true, 0, false});
  return figure(chart.svg(),
                "Each average of the record in time order; the bias stability is "
                "their standard deviation s.");
}

std::string bias_stability_part(const Json& t) {
  std::string o = "<h3 id=\"bias-stability\">Short-term bias stability</h3>\n" + not_usable(t);
  std::string rows;
  for (std::size_t i = 0; i < t["runs"].size(); ++i) {
    const Json& r = t["runs"][i];
    if (!r.contains("stability_ug")) continue;
    const Json& ci = r["stability_interval_95_ug"];
    const std::string path = "bias_stability.runs." + std::to_string(i);
    o += averages_chart(t, r);
    rows += row(
        {esc(text(r, "run")), esc(text(r, "readings")), esc(text(r, "averages")),
         sig(r, "mean_ug", 5), value(r, path, "stability_ug", 3),
         esc(significant(ci[0].get<double>(), 3) + " to " + significant(ci[1].get<double>(), 3))});
    Series adev{"Allan deviation", {}, {}, Mark::line_and_points, kColors[0], false, {}, {}};
    for (const auto& p : r["allan"]) {
      adev.x.push_back(p["tau_s"].get<double>());
      adev.y.push_back(p["adev_ug"].get<double>());
      const Json& c = p["ci_68_ug"];
      adev.y_low.push_back(c[0].is_null() ? adev.y.back() : c[0].get<double>());
      adev.y_high.push_back(c[1].is_null() ? adev.y.back() : c[1].get<double>());
    }
    Chart chart(
        "chart-bias-stability-" + text(r, "run"),
        "Allan deviation of the bias record, unit " + text(t, "unit") + ", run " + text(r, "run"),
        Axis{"τ", "s", true, {}, {}, {}}, Axis{"Allan deviation", "µg", true, {}, {}, {}});
    if (!adev.x.empty()) {
      chart.add(std::move(adev));
      chart.add(Rule{true, number(t, "average_s").value_or(1.0), "averaging time", "#7f7f7f", true,
                     0, false});
      o += figure(chart.svg(),
                  "The overlapping Allan deviation of the record (68 % intervals), "
                  "beside the standard deviation of its averages.");
    }
  }
  o += "<table>\n" +
       row({"Run", "Readings", "Averages", "Mean bias (µg)", "Bias stability (µg)",
            "95 % interval (µg)"},
           true) +
       rows + "</table>\n";
  o += "<p>A record of " + sig(t, "duration_s", 4) + " s at one position, a reading every " +
       sig(t, "interval_s", 3) + " s; the bias stability is the standard deviation of its " +
       sig(t, "average_s", 3) +
       " s averages (GJB 1037A), its interval from the chi-square distribution.</p>\n";
  return o;
}

std::string threshold_part(const Json& t) {
  std::string o = "<h3 id=\"threshold\">Threshold and resolution</h3>\n" + not_usable(t);
  for (std::size_t i = 0; i < t["runs"].size(); ++i) {
    const Json& r = t["runs"][i];
    for (std::size_t k = 0; k < r["inputs"].size(); ++k) {
      const Json& in = r["inputs"][k];
      const std::string path = fmt::format("threshold.runs.{}.inputs.{}", i, k);
      const std::string kind = text(in, "kind");
      std::string rows;
      Series ratio{"output change / expected", {}, {}, Mark::points, kColors[0], false, {}, {}};
      for (const auto& s : in["steps"]) {
        rows +=
            row({sig(s, "step_ug", 3), plus_minus(s, "applied_ug", "u_applied_ug", 4),
                 plus_minus(s, "change_ug", "u_change_ug", 3), plus_minus(s, "ratio", "u_ratio", 3),
                 s.value("passed", false) ? "passes" : "fails"});
        const double y = s["ratio"].get<double>(), u = s["u_ratio"].get<double>();
        ratio.x.push_back(s["step_ug"].get<double>());
        ratio.y.push_back(y);
        ratio.y_low.push_back(y - u);
        ratio.y_high.push_back(y + u);
      }
      const std::string id = fmt::format("chart-{}-{}", kind, text(r, "run"));
      Chart chart(id,
                  "Output change per input step about " + sig(in, "input_g", 3) + " g, unit " +
                      text(t, "unit"),
                  Axis{"input step", "µg", true, {}, {}, {}}, Axis{"ratio", "", false, {}, {}, {}});
      chart.add(std::move(ratio));
      chart.add(Rule{false, number(t, "fraction").value_or(0.5), "fraction to pass", "#c00000",
                     true, 0, false});
      o += figure(chart.svg(),
                  "Each step's output change over the change its input should give "
                  "(± u); a step passes on or above the line.");
      const Json& res = in["result_ug"];
      o += "<table>\n" +
           row({"Step (µg)", "Applied input (µg), ± u", "Output change (µg), ± u", "Ratio, ± u",
                "Verdict"},
               true) +
           rows + "</table>\n<p>About " + sig(in, "input_g", 3) + " g the " + esc(kind) + " is " +
           (res.is_null()
                ? std::string("above the largest step")
                : value(in, path, "result_ug", 3) + " µg (u of its input " +
                      sig(in, "u_result_ug", 2) + " µg" +
                      (in["below_ug"].is_null()
                           ? std::string(")")
                           : "; the step below, " + sig(in, "below_ug", 3) + " µg, fails)")) +
           ".</p>\n";
    }
  }
  o += "<p>A step passes when the output changes by at least " + sig(t, "fraction", 2) +
       " of the change its input gives; the result is the smallest step from which every "
       "larger one passes (IEEE Std 1293-2018 §12.3).</p>\n";
  return o;
}

}  // namespace

std::string static_tests_parts(const Json& doc) {
  std::string o;
  if (const Json* t = section(doc, "turn_on_repeatability")) o += turn_on_part(*t);
  if (const Json* t = section(doc, "warm_up")) o += warm_up_part(*t);
  if (const Json* t = section(doc, "bias_stability")) o += bias_stability_part(*t);
  if (const Json* t = section(doc, "threshold")) o += threshold_part(*t);
  return o;
}

std::string static_tests_section(const Json& doc) {
  std::string o = "<section id=\"static-tests\">\n<h2>11. Other static tests</h2>\n";
  const std::string parts = static_tests_parts(doc);
  o += parts.empty() ? "<p>None in this run: turn-on repeatability, warm-up, bias stability and "
                       "threshold are plans of their own (docs/test-programme.md).</p>\n"
                     : parts;
  o += "<p>Input range and linearity at up to 1 g by several angles: the N-position fit of the "
       "results (section 4), whose K2 and K3 are the non-linearity.</p>\n";
  return o + "</section>\n";
}

}  // namespace accelcal::report::detail
