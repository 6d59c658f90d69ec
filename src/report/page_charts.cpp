// The certificate's chart sections: residuals against angle, the run charts, the Monte Carlo
// distribution and the Allan curve.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>

#include "accelcal/report/page.hpp"
#include "accelcal/report/svg_chart.hpp"
#include "page_parts.hpp"

namespace accelcal::report::detail {

namespace {

double amperes_per_output_unit(const Json& input) {
  // Position means are in SI (V or A), whatever unit the file used.
  const auto r = number(input, "resistance_ohm");
  if (text(input, "output_unit", "V").ends_with("V")) return r ? 1.0 / *r : std::nan("");
  return 1.0;
}

// 0 to 360° in quarter turns, the way a dividing head is read, when the angles are in it.
Axis angle_axis(const Json& fits) {
  bool within = true;
  for (const auto& f : fits)
    for (const auto& p : f["observations"]) {
      const double a = p.value("angle_deg", 0.0);
      within = within && a >= 0.0 && a <= 360.0;
    }
  if (!within) return Axis{"indexing angle", "°", false, {}, {}, {}};
  return Axis{"indexing angle", "°", false, 0.0, 360.0, {0, 90, 180, 270, 360}};
}

}  // namespace

std::string residual_chart(const Json& doc) {
  const Json& fit = doc["fit"];
  const Json& fits = fit["fits"];
  std::string o = "<section id=\"residuals\">\n<h2>6. Residuals against angle</h2>\n";
  Chart chart("chart-residuals", "", angle_axis(fits), Axis{"", "µg", false, {}, {}, {}});
  bool least_squares = false;
  for (const auto& f : fits) least_squares = least_squares || f.contains("residuals_uA");
  std::size_t color = 0;
  if (least_squares) {
    chart = Chart("chart-residuals", "Residuals of each run's fit", angle_axis(fits),
                  Axis{"residual", "µg", false, {}, {}, {}});
    for (const auto& f : fits) {
      if (!f.contains("residuals_uA")) continue;
      const double k1 = number(f, "k1_mA_per_g").value_or(NAN);
      Series s{fmt::format("{} run {}", text(f, "unit"), f.value("run", 0)),
               {},
               {},
               Mark::points,
               kColors[color++ % std::size(kColors)],
               false,
               {},
               {}};
      const auto& obs = f["observations"];
      const auto& res = f["residuals_uA"];
      for (std::size_t i = 0; i < res.size() && i < obs.size(); ++i) {
        s.x.push_back(obs[i].value("angle_deg", 0.0));
        s.y.push_back(res[i].get<double>() / k1 * 1e3);  // µA / (mA/g) = 1e-3 g
      }
      chart.add(std::move(s));
    }
    o += figure(chart.svg(),
                "Each position's residual from its run's least-squares fit, as "
                "acceleration (residual current / K1). Structure against angle "
                "points to a term the model lacks or a dividing-head angle error.");
  } else {
    // Four positions and four coefficients: each run's fit is exact. What varies is the run:
    // each position's output against the mean over the unit's runs at that angle.
    chart = Chart("chart-residuals", "Output at each angle, against the unit's mean over its runs",
                  angle_axis(fits), Axis{"deviation", "µg", false, {}, {}, {}});
    const double amps = amperes_per_output_unit(fit["input"]);
    for (const auto& unit : units_of(fits)) {
      std::map<double, std::pair<double, int>> mean;  // angle -> (sum, n)
      double k1_sum = 0.0;
      int k1_n = 0;
      for (const auto& f : fits) {
        if (text(f, "unit") != unit) continue;
        if (const auto k1 = number(f, "k1_mA_per_g")) {
          k1_sum += *k1;
          ++k1_n;
        }
        for (const auto& p : f["observations"]) {
          auto& m = mean[p.value("angle_deg", 0.0)];
          m.first += p.value("mean_output", 0.0);
          ++m.second;
        }
      }
      const double k1_A_per_g = k1_sum / k1_n * 1e-3;
      Series s{"unit " + unit, {}, {}, Mark::points, kColors[color++ % std::size(kColors)],
               false,          {}, {}};
      for (const auto& f : fits) {
        if (text(f, "unit") != unit) continue;
        for (const auto& p : f["observations"]) {
          const auto& m = mean[p.value("angle_deg", 0.0)];
          const double dev = p.value("mean_output", 0.0) - m.first / m.second;
          s.x.push_back(p.value("angle_deg", 0.0));
          s.y.push_back(dev * amps / k1_A_per_g * 1e6);
        }
      }
      chart.add(std::move(s));
    }
    o += figure(chart.svg(),
                "A four-point fit has no residuals (four readings, four "
                "coefficients). Shown instead: each run's output at each angle minus "
                "the mean of the unit's runs there, as acceleration (deviation / "
                "mean K1): the run-to-run scatter the repeatability test weighs.");
  }
  return o + "</section>\n";
}

namespace {

// A set point (or none) of the document: the same when both are absent or equal.
bool same_set_point(const std::optional<double>& a, const std::optional<double>& b) {
  return a.has_value() == b.has_value() && (!a || std::abs(*a - *b) < 1e-9);
}

}  // namespace

std::string run_charts(const Json& doc, const Json* budget) {
  const Json& fits = doc["fit"]["fits"];
  std::string o = "<section id=\"repeatability\">\n<h2>7. Repeatability</h2>\n";
  // One chart per unit and set point (a K1 summary each); the set point is named where a unit
  // has several.
  std::map<std::string, int> set_points;
  for (const auto& sm : doc["fit"]["summaries"])
    if (text(sm, "quantity") == "k1_mA_per_g") ++set_points[text(sm, "unit")];
  for (const auto& sm : doc["fit"]["summaries"]) {
    if (text(sm, "quantity") != "k1_mA_per_g") continue;
    const std::string unit = text(sm, "unit");
    const std::optional<double> t = number(sm, "temperature_C");
    std::vector<long> runs;
    for (const auto& r : sm.value("runs", Json::array())) runs.push_back(r.get<long>());
    Series s{"K1 ± U", {}, {}, Mark::points, kColors[0], false, {}, {}};
    std::vector<double> lows, highs;
    for (const auto& f : fits) {
      const long run = f.value("run", 0L);
      if (text(f, "unit") != unit || !number(f, "k1_mA_per_g")) continue;
      if (!runs.empty() && std::find(runs.begin(), runs.end(), run) == runs.end()) continue;
      const double k1 = *number(f, "k1_mA_per_g");
      s.x.push_back(static_cast<double>(run));
      s.y.push_back(k1);
      const Json* out = run_output(budget, unit, run, "K1");
      const double U = out ? number(*out, "expanded_uncertainty").value_or(0.0) : 0.0;
      lows.push_back(k1 - U);
      highs.push_back(k1 + U);
    }
    if (s.x.empty()) continue;
    if (budget != nullptr) {
      s.y_low = lows;
      s.y_high = highs;
    }
    const std::optional<double> mean = number(sm, "mean"), sd = number(sm, "s");
    const bool named = set_points[unit] > 1 && t;
    const std::string at = named ? fmt::format(" at {:.1f} °C", *t) : "";
    const double x0 = *std::min_element(s.x.begin(), s.x.end()) - 0.5;
    const double x1 = *std::max_element(s.x.begin(), s.x.end()) + 0.5;
    Chart chart(
        "chart-run-" + element_id(unit) + (named ? element_id(fmt::format("-{:.1f}C", *t)) : ""),
        "K1 of unit " + unit + at + ", run by run", Axis{"run", "", false, x0, x1, {}},
        Axis{"K1", "mA/g", false, {}, {}, {}});
    std::string verdict;
    if (budget != nullptr && mean) {
      for (const auto& r : (*budget)["repeatability"]) {
        if (text(r, "unit") != unit || text(r, "coefficient") != "K1" ||
            !same_set_point(number(r, "temperature_C"), t))
          continue;
        const double p = number(r, "predicted_sd").value_or(NAN);
        chart.add(Band{"mean ± 2σ predicted by the random effects",
                       {x0, x1},
                       {*mean - 2 * p, *mean - 2 * p},
                       {*mean + 2 * p, *mean + 2 * p},
                       "#c5e0b4"});
        verdict = text(r, "verdict_text");
      }
    }
    if (mean) chart.add(Rule{false, *mean, "mean", "#1f4e79", false});
    if (mean && sd) {
      chart.add(Rule{false, *mean + 2 * *sd, "+2s", "#c55a11", true});
      chart.add(Rule{false, *mean - 2 * *sd, "−2s", "#c55a11", true});
    }
    chart.add(std::move(s));
    o += figure(chart.svg(),
                "Run chart of K1 for unit " + unit + at +
                    ": each run with its expanded uncertainty, the mean, ±2s of the runs, and "
                    "(shaded) ±2σ that the station's random effects alone predict." +
                    (verdict.empty() ? std::string() : " Spread test: " + verdict + "."));
  }
  return o + "</section>\n";
}

std::string monte_carlo_chart(const Json* budget) {
  std::string o = "<section id=\"monte-carlo\">\n<h2>8. Monte Carlo (JCGM 101)</h2>\n";
  const Json* at_unit = budget ? section(*budget, "unit_monte_carlo") : nullptr;
  const Json* mc = at_unit ? section(*at_unit, "monte_carlo")
                           : (budget ? section(*budget, "monte_carlo") : nullptr);
  if (mc == nullptr) return o + "<p>No Monte Carlo evaluation in this report.</p>\n</section>\n";
  for (const auto& out : (*mc)["outputs"]) {
    if (out.value("name", "") != "K1" || !out.contains("histogram")) continue;
    const auto& h = out["histogram"];
    const double lo = h.value("low", 0.0), hi = h.value("high", 1.0);
    Histogram hist{"trials per bin", {}, {}, "#9dc3e6"};
    const auto& counts = h["counts"];
    for (std::size_t i = 0; i <= counts.size(); ++i)
      hist.edges.push_back(lo +
                           (hi - lo) * static_cast<double>(i) / static_cast<double>(counts.size()));
    for (const auto& c : counts) hist.counts.push_back(c.get<double>());
    const std::string unit = text(out, "unit");
    Chart chart("chart-mc",
                fmt::format("Distribution of K1 from {} trials", mc->value("trials", 0)),
                Axis{"K1", unit, false, {}, {}, {}}, Axis{"trials per bin", "", false, {}, {}, {}});
    chart.add(std::move(hist));
    const auto& v = out["validation"];
    if (v.contains("guf_interval")) {
      chart.add(Rule{true, v["guf_interval"][0].get<double>(), "GUM", "#c55a11", true, 0, true});
      chart.add(Rule{true, v["guf_interval"][1].get<double>(), "GUM", "#c55a11", true, 0, false});
    }
    chart.add(
        Rule{true, out["interval_symmetric"][0].get<double>(), "MC", "#1f4e79", false, 1, true});
    chart.add(
        Rule{true, out["interval_symmetric"][1].get<double>(), "MC", "#1f4e79", false, 1, false});
    o += figure(chart.svg(),
                "Monte Carlo distribution of K1 at " + readings_text(*budget) +
                    ", with the probabilistically symmetric 95 % coverage interval (MC, solid) "
                    "and the GUM uncertainty framework's interval (GUM, dashed).");
    o += "<table class=\"kv\">\n";
    o += row(
        {"Monte Carlo interval (symmetric)",
         esc(fmt::format("[{}, {}] {}", significant(out["interval_symmetric"][0].get<double>(), 8),
                         significant(out["interval_symmetric"][1].get<double>(), 8), unit))});
    o += row(
        {"Monte Carlo interval (shortest)",
         esc(fmt::format("[{}, {}] {}", significant(out["interval_shortest"][0].get<double>(), 8),
                         significant(out["interval_shortest"][1].get<double>(), 8), unit))});
    if (v.contains("guf_interval"))
      o += row({"GUM interval",
                esc(fmt::format("[{}, {}] {}", significant(v["guf_interval"][0].get<double>(), 8),
                                significant(v["guf_interval"][1].get<double>(), 8), unit))});
    o += row({"u(K1) from the trials",
              esc(significant(number(out, "std_uncertainty").value_or(NAN), 3) + " " + unit)});
    o += "</table>\n";
  }
  return o + "</section>\n";
}

std::string allan_chart(const Json& doc) {
  std::string o = "<section id=\"allan\">\n<h2>9. Allan deviation</h2>\n";
  const Json* allan = section(doc, "allan");
  if (allan == nullptr)
    return o +
           "<p>No static record with this report (accelcal report --allan RECORD adds "
           "one).</p>\n</section>\n";
  Series s{text(*allan, "kind") + " with 68 % interval",
           {},
           {},
           Mark::line_and_points,
           kColors[0],
           false,
           {},
           {}};
  bool bars = true;
  for (const auto& p : (*allan)["points"]) {
    s.x.push_back(p.value("tau_s", 0.0));
    s.y.push_back(p.value("deviation", 0.0));
    const auto lo = number(p, "ci_low"), hi = number(p, "ci_high");
    bars = bars && lo && hi;
    s.y_low.push_back(lo.value_or(NAN));
    s.y_high.push_back(hi.value_or(NAN));
  }
  if (!bars) s.y_low.clear(), s.y_high.clear();
  const std::string unit = text(*allan, "record_unit", "");
  Chart chart("chart-allan", "Allan deviation of " + text(*allan, "file"),
              Axis{"averaging time τ", "s", true, {}, {}, {}},
              Axis{"σ(τ)", unit, true, {}, {}, {}});
  const double t0 = s.x.empty() ? 1.0 : s.x.front(), t1 = s.x.empty() ? 10.0 : s.x.back();
  std::string terms;
  std::size_t color = 1;
  for (const auto& t : (*allan)["noise_terms"]) {
    const std::string name = text(t, "name");
    const double v = number(t, "value").value_or(NAN);
    Series line{"", {}, {}, Mark::line, kColors[color++ % std::size(kColors)], true, {}, {}};
    for (int i = 0; i <= 24; ++i) {
      const double tau = t0 * std::pow(t1 / t0, i / 24.0);
      // IEEE Std 952-1997 annex C: each term's own slope.
      const double y = name == "velocity_random_walk" ? v / std::sqrt(tau)
                       : name == "bias_instability"   ? 0.664 * v
                                                      : v * std::sqrt(tau / 3.0);
      line.x.push_back(tau);
      line.y.push_back(y);
    }
    line.name = name == "velocity_random_walk" ? "white noise, slope −1/2"
                : name == "bias_instability"   ? "bias instability, flat"
                                               : "rate random walk, slope +1/2";
    chart.add(std::move(line));
    std::string label = name;
    std::replace(label.begin(), label.end(), '_', ' ');
    terms +=
        row({esc(label),
             esc(significant(v, 3) + " ± " +
                 significant(number(t, "std_uncertainty").value_or(NAN), 2)),
             esc(text(t, "unit")), esc(significant(number(t, "tau_s").value_or(NAN), 3) + " s")});
  }
  chart.add(std::move(s));
  o += figure(chart.svg(),
              "Allan deviation of the static record against averaging time, with "
              "the 68 % interval of each point and the noise terms' lines (IEEE Std "
              "952-1997), each drawn where the curve showed its slope.");
  if (!terms.empty())
    o += "<table>\n" + row({"Noise term", "Value ± u", "Unit", "Read at τ"}, true) + terms +
         "</table>\n";
  return o + "</section>\n";
}

}  // namespace accelcal::report::detail

namespace accelcal::report::detail {

namespace {

// One coefficient against temperature: the runs in their order (a campaign that rises and
// falls shows its hysteresis as two branches) and the fitted curve.
std::string temperature_chart(const Json& unit, const char* key, const std::string& symbol,
                              const std::string& unit_text, const std::string& id) {
  const Json& runs = unit["runs_in_order"];
  Series measured{"runs in their order (value at the run's temperature)",
                  {},
                  {},
                  Mark::line_and_points,
                  kColors[0],
                  false,
                  {},
                  {}};
  for (std::size_t i = 0; i < runs["temperature_C"].size(); ++i) {
    measured.x.push_back(runs["temperature_C"][i].get<double>());
    measured.y.push_back(runs[key][i].get<double>());
  }
  Chart chart(id, symbol + " against temperature, unit " + text(unit, "unit"),
              Axis{"temperature", "°C", false, {}, {}, {}},
              Axis{symbol, unit_text, false, {}, {}, {}});
  const Json& curve = unit[key];
  if (curve.value("usable", false) && !measured.x.empty()) {
    const auto [lo, hi] = std::minmax_element(measured.x.begin(), measured.x.end());
    Series fitted{"fitted curve", {}, {}, Mark::line, kColors[1], true, {}, {}};
    for (int i = 0; i <= 40; ++i) {
      const double t = *lo + (*hi - *lo) * i / 40.0;
      double y = 0.0, power = 1.0;  // B0 + B1 T + ... (fit::TemperatureCurve)
      for (const auto& c : curve["coefficients"]) {
        y += c.value("value", 0.0) * power;
        power *= t;
      }
      fitted.x.push_back(t);
      fitted.y.push_back(y);
    }
    chart.add(std::move(fitted));
  }
  chart.add(std::move(measured));
  return figure(chart.svg(), symbol +
                                 " of each usable run against its mean temperature, "
                                 "joined in run order, and the fitted curve.");
}

}  // namespace

std::string temperature_chart_section(const Json& doc) {
  std::string o = "<section id=\"temperature\">\n<h2>10. Temperature dependence</h2>\n";
  const Json* t = section(doc, "temperature");
  if (t == nullptr) {
    return o + "<p>No temperature campaign: the runs are at one set point.</p>\n</section>\n";
  }
  std::string rows;
  for (const auto& unit : (*t)["units"]) {
    const std::string u = text(unit, "unit");
    auto pm = [&](const char* v, const char* s, int digits) {
      const auto value = number(unit, v), sd = number(unit, s);
      return value && sd ? esc(significant(*value, digits) + " ± " + significant(*sd, 2))
                         : std::string("—");
    };
    rows += row({esc(u), pm("scale_factor_tc_ppm_per_C", "scale_factor_tc_std_uncertainty", 3),
                 pm("bias_tc_ug_per_C", "bias_tc_std_uncertainty", 3)});
    const std::string id = element_id(u);
    o += temperature_chart(unit, "k1_mA_per_g", "K1", "mA/g", "chart-tempco-k1-" + id);
    o += temperature_chart(unit, "k0_ug", "K0", "µg", "chart-tempco-k0-" + id);
  }
  o += "<table>\n" + row({"Unit", "Scale-factor TC (ppm/°C), ± u", "Bias TC (µg/°C), ± u"}, true) +
       rows + "</table>\n<p>Temperature coefficients at " +
       esc(significant(t->value("reference_C", 25.0), 3)) +
       " °C from a straight line in T through each unit's runs (accelcal tempco); "
       "the scale-factor coefficient relative to K1 there.</p>\n";
  return o + "</section>\n";
}

std::string turn_on_part(const Json& turn_on) {
  const Json* t = &turn_on;
  std::string o = "<h3 id=\"turn-on\">Turn-on to turn-on repeatability</h3>\n";
  if (!t->value("usable", false)) {
    return o + "<p>Not evaluated: " + esc(text(*t, "reason")) + ".</p>\n";
  }
  std::string rows;
  for (const auto& q : (*t)["quantities"]) {
    const bool k1 = text(q, "quantity") == "k1_mA_per_g";
    const std::string unit = k1 ? "mA/g" : "µg";
    const int digits = k1 ? 3 : 3;
    auto v = [&](const char* key) {
      return esc(significant(number(q, key).value_or(NAN), digits));
    };
    const Json& ci = q["sigma_turn_on_interval_95"];
    rows += row(
        {k1 ? "K1 (" + unit + ")" : "K0 (" + unit + ")",
         esc(significant(number(q, "mean").value_or(NAN), k1 ? 8 : 5)), v("s_between"),
         v("s_in_run"),
         v("sigma_turn_on") +
             (k1 && number(q, "sigma_turn_on_ppm")
                  ? " (" + esc(significant(*number(q, "sigma_turn_on_ppm"), 3)) + " ppm)"
                  : std::string()),
         esc(significant(ci[0].get<double>(), 2) + " to " + significant(ci[1].get<double>(), 2))});
    Series values{"each turn-on", {}, {}, Mark::line_and_points, kColors[0], false, {}, {}};
    for (std::size_t i = 0; i < q["values"].size(); ++i) {
      values.x.push_back(static_cast<double>(i + 1));
      values.y.push_back(q["values"][i].get<double>());
    }
    Chart chart("chart-turn-on-" + std::string(k1 ? "k1" : "k0"),
                std::string(k1 ? "K1" : "K0") + " at each turn-on, unit " + text(*t, "unit"),
                Axis{"turn-on", "", false, {}, {}, {}},
                Axis{k1 ? "K1" : "K0", unit, false, {}, {}, {}});
    chart.add(std::move(values));
    o += figure(chart.svg(),
                std::string(k1 ? "K1" : "K0") +
                    " of each turn-on's four-point tumble, in the order of the turn-ons.");
  }
  o += "<table>\n" +
       row({"Quantity", "Mean", "s across turn-ons", "s from the run's own readings", "Turn-on σ",
            "Turn-on σ, 95 % interval"},
           true) +
       rows + "</table>\n<p>" + esc(std::to_string(t->value("turn_ons", 0))) +
       " turn-ons, each after a power cycle of the unit; the turn-on σ is the spread across "
       "turn-ons less the part the run's own readings explain (ISO 5725-2 §7.4), its interval "
       "from the chi-square distribution of the spread.</p>\n";
  return o;
}

}  // namespace accelcal::report::detail
