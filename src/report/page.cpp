#include "accelcal/report/page.hpp"

#include "accelcal/model/coefficient.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <map>
#include <optional>
#include <set>

#include "accelcal/core/rounding.hpp"
#include "accelcal/report/page_json.hpp"
#include "accelcal/report/svg_chart.hpp"
#include "page_parts.hpp"

namespace accelcal::report {

using Json = nlohmann::ordered_json;

std::string significant(double v, int digits) {
  return rounding::significant(v, digits);
}

Rounded round_to_uncertainty(double value, double U) {
  const rounding::RoundedResult r = rounding::round_result(value, U);
  return {r.value, r.uncertainty};
}

std::string pretty_unit(const std::string& unit) {
  static const std::map<std::string, std::string> kUnits{
      {"ug", "µg"},     {"ug/g2", "µg/g²"},     {"ug/g3", "µg/g³"},
      {"urad", "µrad"}, {"uA", "µA"},           {"ug/degC", "µg/°C"},
      {"degC", "°C"},   {"ppm/degC", "ppm/°C"}, {"ug/g^2", "µg/g²"},
  };
  const auto it = kUnits.find(unit);
  return it != kUnits.end() ? it->second : unit;
}

namespace {

using namespace detail;

// The fit's keys, as a certificate names them, with the budget's output name.
struct Quantity {
  const char* key;
  const char* symbol;
  const char* unit;
  const char* budget_name;
};
// Every coefficient of the model's registry, in the report's order (the scale factor and bias,
// the nonlinearity, then the cross-axis terms).
const std::vector<Quantity>& quantities() {
  using model::Coefficient;
  static const std::vector<Quantity> all = [] {
    std::vector<Quantity> q;
    for (Coefficient id : {Coefficient::k1, Coefficient::k0, Coefficient::k2, Coefficient::k3,
                           Coefficient::delta_o, Coefficient::delta_p, Coefficient::kip,
                           Coefficient::kio, Coefficient::kpp, Coefficient::koo}) {
      const auto& c = model::info(id);
      q.push_back({c.key.data(), c.symbol.data(), c.unit.data(), c.name.data()});
    }
    return q;
  }();
  return all;
}

// The quantities the fits report, in the table's order.
std::vector<Quantity> quantities_of(const Json& fits) {
  std::vector<Quantity> out;
  for (const auto& q : quantities()) {
    for (const auto& f : fits) {
      if (f.contains(q.key) && f[q.key].is_number()) {
        out.push_back(q);
        break;
      }
    }
  }
  return out;
}

constexpr const char* kStyle = R"css(
@page { size: A4; margin: 14mm 12mm; }
body { font-family: "DejaVu Sans", "Liberation Sans", Arial, sans-serif; font-size: 10pt;
       color: #1a1a1a; max-width: 190mm; margin: 0 auto; padding: 8mm 0; }
header { border-bottom: 2px solid #1f4e79; margin-bottom: 4mm; }
h1 { font-size: 17pt; margin: 0 0 1mm 0; color: #1f4e79; }
h2 { font-size: 12pt; color: #1f4e79; border-bottom: 1px solid #c9d6e3; margin: 6mm 0 2mm 0; }
table { border-collapse: collapse; margin: 2mm 0; width: 100%; }
th, td { border: 1px solid #c9d6e3; padding: 1.2mm 2mm; text-align: left; vertical-align: top; }
th { background: #eef3f8; font-weight: 600; }
td.num { text-align: right; font-variant-numeric: tabular-nums; white-space: nowrap; }
table.kv th { width: 32%; }
figure { margin: 3mm 0; page-break-inside: avoid; break-inside: avoid; }
figcaption { font-size: 9pt; color: #444; margin-top: 1mm; }
.verdict-ok { color: #1e6b2f; font-weight: 600; }
.verdict-attention { color: #9c4a00; font-weight: 600; }
.statement { font-size: 9pt; color: #333; border-top: 1px solid #c9d6e3; margin-top: 6mm;
             padding-top: 2mm; }
section { page-break-inside: auto; }
/* Printed on A4: a table breaks between rows and repeats its header; no line alone at the top
   or the foot of a page. */
thead { display: table-header-group; }
tr { break-inside: avoid; page-break-inside: avoid; }
p { orphans: 3; widows: 3; }
@media print { body { padding: 0; } h2 { page-break-after: avoid; break-after: avoid; } }
)css";

// The page's own rules and the charts' (svg_chart.hpp).
std::string style() {
  return std::string(kStyle) + chart_css();
}

std::string identification(const Json& doc, const Json* budget) {
  const Json& id = doc.contains("identification") ? doc["identification"] : Json::object();
  const Json& fit = doc["fit"];
  std::string units;
  for (const auto& u : units_of(fit["fits"])) units += (units.empty() ? "" : ", ") + u;
  std::string o =
      "<section id=\"identification\">\n<h2>1. Identification</h2>\n<table class=\"kv\">\n";
  o += row({"Unit(s) under test", esc(units)});
  o += row({"Station", esc(text(id, "station", budget ? text((*budget)["plan"], "title") : "—"))});
  o += row({"Test plan", esc(budget ? text((*budget)["plan"], "file") : text(id, "plan"))});
  o += row({"Readings", esc(text(fit["input"], "file"))});
  if (id.contains("run_id") && !id["run_id"].is_null())
    o += row(
        {"Run in the database", esc(text(id, "run_id") + ", started " + text(id, "started_utc") +
                                    ", ended " + text(id, "ended_utc"))});
  std::string instruments;
  auto add = [&](const std::string& role, const std::string& name, const std::string& use) {
    instruments += "<li>" + esc(role) + ": " + esc(name) +
                   (use.empty() ? "" : " (" + esc(use) + ")") + "</li>";
  };
  if (id.contains("instruments") && !id["instruments"].empty()) {
    for (const auto& i : id["instruments"]) add(text(i, "role"), text(i, "identity"), "");
  } else if (budget != nullptr && (*budget)["plan"].contains("instruments")) {
    for (const auto& i : (*budget)["plan"]["instruments"])
      add(text(i, "role"), text(i, "name"), text(i, "use", ""));
  }
  if (!instruments.empty()) o += row({"Instruments", "<ul>" + instruments + "</ul>"});
  if (id.contains("faults_ridden_through")) {
    const Json& f = id["faults_ridden_through"];
    o += row({"Faults ridden through",
              esc(fmt::format("{} link fault(s) retried, {} move(s) commanded again (the run's "
                              "events)",
                              f.value("retry", 0), f.value("position", 0)))});
  }
  if (id.contains("clock") && id["clock"].is_array() && !id["clock"].empty()) {
    std::string items;
    for (const auto& c : id["clock"]) items += "<li>" + esc(c.get<std::string>()) + "</li>";
    o += row({"Station clock",
              "<span class=\"verdict-attention\">the readings' dates are in doubt</span><ul>" +
                  items + "</ul>"});
  }
  o += "</table>\n</section>\n";
  return o;
}

// What the coefficients are per: the fit's stated gravity (documents made before it was stated
// carry only gravity_g, the local gravity in g_n).
std::string gravity_text(const Json& input) {
  if (input.contains("gravity") && input["gravity"].is_object()) {
    const Json& g = input["gravity"];  // as gravity::basis_text and describe wrote it
    return text(g, "basis") + "; " + text(g, "description");
  }
  const double g = number(input, "gravity_g").value_or(1.0);
  return g == 1.0 ? "the local g; K1 is per local g (1 g = the local gravity)"
                  : "the input is " + significant(g, 8) + " local g";
}

std::string conditions_and_method(const Json& doc, const Json* budget) {
  const Json& fit = doc["fit"];
  const Json& input = fit["input"];
  std::string o = "<section id=\"conditions\">\n<h2>2. Conditions</h2>\n<table class=\"kv\">\n";
  if (budget != nullptr) {
    const Json& plan = (*budget)["plan"];
    o += row({"Laboratory temperature",
              esc(significant(number(plan, "lab_temperature_C").value_or(NAN), 3) + " °C ± " +
                  significant(number(plan, "lab_half_range_C").value_or(NAN), 2) + " °C")});
  }
  double tmin = INFINITY, tmax = -INFINITY;
  std::set<double> angles;
  long samples_min = 0, samples_max = 0;
  for (const auto& f : fit["fits"]) {
    for (const auto& p : f.value("observations", Json::array())) {
      if (const auto t = number(p, "temperature_C")) {
        tmin = std::min(tmin, *t);
        tmax = std::max(tmax, *t);
      }
      angles.insert(p.value("angle_deg", 0.0));
      const long n = p.value("samples", 0L);
      samples_min = samples_min == 0 ? n : std::min(samples_min, n);
      samples_max = std::max(samples_max, n);
    }
  }
  if (tmin <= tmax)
    o += row({"Temperature at the unit",
              esc(fmt::format("{:.2f} °C to {:.2f} °C (recorded with the readings)", tmin, tmax))});
  o += row({"Gravity", esc(gravity_text(input))});
  o += row({"Base level angle θ0",
            esc(significant(number(input, "level_angle_rad").value_or(0.0), 3) + " rad")});
  o += "</table>\n</section>\n";

  o += "<section id=\"method\">\n<h2>3. Method</h2>\n<table class=\"kv\">\n";
  std::set<std::string> methods;
  for (const auto& f : fit["fits"]) methods.insert(text(f, "method"));
  std::string m;
  for (const auto& name : methods) {
    m += (m.empty() ? "" : "; ") +
         std::string(name == "four_point"
                         ? "four-point tumble, closed form (K1 by Yu & Xiong 2018 eq. 7)"
                         : "N-position tumble, least squares of the static model of IEEE "
                           "Std 1293-2018 (covariance from the residuals or the instruments)");
  }
  o += row({"Method", esc(m)});
  std::string angle_list;
  for (double a : angles) angle_list += (angle_list.empty() ? "" : ", ") + fmt::format("{:g}°", a);
  o += row({"Positions", esc(angle_list)});
  o += row({"Mounting", esc(text(input, "mounting") == "output_axis_along_head"
                                ? "output axis along the head axis (oa)"
                                : text(input, "mounting"))});
  if (samples_max > 0)
    o += row({"Readings per position",
              esc(samples_min == samples_max ? std::to_string(samples_max)
                                             : fmt::format("{} to {}", samples_min, samples_max))});
  std::map<std::string, int> runs;
  for (const auto& f : fit["fits"]) ++runs[text(f, "unit")];
  std::string r;
  for (const auto& [unit, n] : runs)
    r += (r.empty() ? "" : ", ") + fmt::format("{} runs of unit {}", n, unit);
  o += row({"Runs", esc(r)});
  if (budget != nullptr) {
    o += row({"Uncertainty",
              esc("JCGM 100:2008 (law of propagation, each quantity once, from the "
                  "instruments' specifications) and JCGM 101:2008 (Monte Carlo); "
                  "coverage probability " +
                  significant(
                      number((*budget)["plan"], "coverage_probability").value_or(0.95) * 100, 3) +
                  " %")});
  }
  o += "</table>\n</section>\n";
  return o;
}

std::string results(const Json& doc, const Json* budget) {
  const Json& fits = doc["fit"]["fits"];
  const auto qs = quantities_of(fits);
  std::string o = "<section id=\"results\">\n<h2>4. Results</h2>\n";
  // Per unit and set point: the mean of its runs with its own U, their spread, one run's U.
  bool warm = false;
  for (const auto& s : doc["fit"]["summaries"]) warm = warm || number(s, "temperature_C");
  o += "<table class=\"results\">\n<thead><tr><th>Unit</th>" +
       std::string(warm ? "<th>Set point (°C)</th>" : "") +
       "<th>Quantity</th><th>Mean of the runs</th><th>U of the mean (k)</th><th>s (n − 1)</th>"
       "<th>n</th><th>U of one run (k)</th></tr></thead>\n";
  for (const auto& s : doc["fit"]["summaries"]) {
    const std::string key = text(s, "quantity");
    const Quantity* q = nullptr;
    for (const auto& c : quantities())
      if (key == c.key) q = &c;
    if (q == nullptr) continue;
    const Json* mean_u = s.contains("mean_uncertainty") && s["mean_uncertainty"].is_object()
                             ? &s["mean_uncertainty"]
                             : nullptr;
    const Json* one = s.contains("one_run") && s["one_run"].is_object() ? &s["one_run"] : nullptr;
    const double U = mean_u ? number(*mean_u, "expanded_uncertainty").value_or(NAN) : NAN;
    const double mean = number(s, "mean").value_or(NAN);
    const auto shown =
        std::isfinite(U) ? round_to_uncertainty(mean, U) : Rounded{significant(mean, 7), "—"};
    // The number alone in the span (the checker compares it with the document), then its unit
    // and k.
    auto with_k = [&](const Json* u, const std::string& span_key) {
      if (u == nullptr) return std::string("—");
      const double e = number(*u, "expanded_uncertainty").value_or(NAN);
      return "<span class=\"value\" data-key=\"" + span_key + "\">" +
             round_to_uncertainty(mean, e).uncertainty + "</span> " +
             esc(std::string(q->unit) +
                 " (k = " + significant(number(*u, "coverage_factor").value_or(NAN), 3) + ")");
    };
    o += "<tr><td>" + esc(text(s, "unit")) + "</td>";
    if (warm) {
      const auto t = number(s, "temperature_C");
      o += "<td class=\"num\">" + (t ? esc(fmt::format("{:.1f}", *t)) : std::string("—")) + "</td>";
    }
    o += "<td>" + esc(q->symbol) + "</td><td><span class=\"value\" data-key=\"" +
         std::string(q->key) + "\">" + shown.value + "</span> " + q->unit + "</td>";
    o += "<td>" + with_k(mean_u, "U_mean_" + std::string(q->key)) + "</td>";
    o += "<td>" + esc(number(s, "s") ? significant(*number(s, "s"), 2) + " " + q->unit : "—") +
         "</td><td class=\"num\">" + std::to_string(s.value("n", 0)) + "</td>";
    o += "<td>" + with_k(one, "U_run_" + std::string(q->key)) + "</td></tr>\n";
  }
  o += "</table>\n";
  o += "<p>U of the mean: the instruments' systematic components once (they do not average out "
       "over runs on one station) combined with the runs' experimental standard deviation of "
       "the mean s/√n (JCGM 100 4.2.3) or, where that is larger, the budget's random part over "
       "√n (the JSON says which: random_basis). U of one "
       "run: the largest of the unit's runs, each from the instruments' specifications at its "
       "own readings (section 5). s is the run-to-run experimental standard deviation (JCGM 100 "
       "4.2.2).</p>\n";
  // Every run.
  std::string head = "<tr><th>Unit</th><th>Run</th>";
  for (const auto& q : qs) head += std::string("<th>") + q.symbol + " (" + q.unit + ")</th>";
  head += "<th>Usable</th></tr>\n";
  o += "<table class=\"runs\">\n<thead>" + head + "</thead>\n";
  for (const auto& f : fits) {
    const std::string unit = text(f, "unit");
    const long run = f.value("run", 0L);
    o += "<tr><td>" + esc(unit) + "</td><td class=\"num\">" + std::to_string(run) + "</td>";
    for (const auto& q : qs) {
      const auto v = number(f, q.key);
      if (!v) {
        o += "<td>—</td>";
        continue;
      }
      const Json* out = run_output(budget, unit, run, q.budget_name);
      std::optional<double> U = out ? number(*out, "expanded_uncertainty") : std::nullopt;
      if (!U && f.contains("std_uncertainty")) {
        if (const auto u = number(f["std_uncertainty"], q.key)) U = *u;
      }
      const auto shown = U ? round_to_uncertainty(*v, *U) : Rounded{significant(*v, 7), ""};
      o += "<td class=\"num\">" + shown.value + (U ? " ± " + shown.uncertainty : "") + "</td>";
    }
    o += std::string("<td>") +
         (f.value("usable", false) ? "yes" : "no: " + esc(text(f, "reason"))) + "</td></tr>\n";
  }
  o += "</table>\n<p>Each run's value ± its expanded uncertainty U at the k above; where there "
       "is no budget (N-position fits), ± the standard uncertainty u (k = 1) of the fit's "
       "covariance, whose basis the JSON states (uncertainty_basis).</p>\n</section>\n";
  return o;
}

std::string budget_section(const Json* budget) {
  std::string o = "<section id=\"budget\">\n<h2>5. Uncertainty budget of K1</h2>\n";
  if (budget == nullptr) {
    return o +
           "<p>No budget: the plan gives no station model for these runs (the budget models "
           "four-point tumbles).</p>\n</section>\n";
  }
  const Json* k1 = unit_output(budget, "K1");
  const Json& evaluation = unit_budget(*budget);
  // Inputs below kShown of u² are counted, not listed: at a position where a reading has no
  // first-order effect its share is rounding noise (1e-30 %).
  constexpr double kShown = 0.05;  // %
  std::vector<const Json*> lines;
  int below = 0;
  for (const auto& b : evaluation["budget"]) {
    if (b.value("output", "") != "K1") continue;
    if (number(b, "percent").value_or(0.0) >= kShown) {
      lines.push_back(&b);
    } else {
      ++below;
    }
  }
  std::sort(lines.begin(), lines.end(), [](const Json* a, const Json* b) {
    return number(*a, "percent").value_or(0) > number(*b, "percent").value_or(0);
  });
  const std::string out_unit = k1 ? text(*k1, "unit") : "mA/g";
  o += "<table class=\"budget\">\n<thead>" +
       row({"Input quantity", "Component", "Distribution", "u(x)", "|c|",
            "|c| u(x) (" + esc(out_unit) + ")", "Share of u²"},
           true) +
       "</thead>\n";
  std::vector<Bar> bars;
  for (const Json* b : lines) {
    const std::string unit = pretty_unit(text(*b, "unit", ""));
    o += row({esc(text(*b, "input")), esc(text(*b, "component", "")),
              esc(text(*b, "distribution", "")),
              "<span class=\"num\">" +
                  esc(significant(number(*b, "std_uncertainty").value_or(NAN), 3) + " " + unit) +
                  "</span>",
              esc(significant(std::abs(number(*b, "sensitivity").value_or(NAN)), 3)),
              esc(significant(std::abs(number(*b, "contribution").value_or(NAN)), 3)),
              esc(number(*b, "percent") ? fmt::format("{:.1f} %", *number(*b, "percent"))
                                        : std::string("—"))});
    const std::string component = text(*b, "component", "");
    bars.push_back({text(*b, "input") + (component.empty() ? "" : ": " + component),
                    number(*b, "percent").value_or(0.0)});
  }
  o += "</table>\n";
  if (k1 != nullptr) {
    const auto r = round_to_uncertainty(number(*k1, "value").value_or(NAN),
                                        number(*k1, "expanded_uncertainty").value_or(NAN));
    o += "<p>At " + esc(readings_text(*budget)) + ": u<sub>c</sub>(K1) = " +
         esc(significant(number(*k1, "std_uncertainty").value_or(NAN), 3)) + " " + esc(out_unit) +
         ", U = <span class=\"value\" data-key=\"U_K1\">" + r.uncertainty + "</span> " +
         esc(out_unit) +
         " (k = " + esc(significant(number(*k1, "coverage_factor").value_or(NAN), 3)) +
         ", p = " + esc(significant(100 * number(*k1, "coverage_probability").value_or(NAN), 3)) +
         " %).";
    if (below > 0)
      o += fmt::format(
          " {} further input components have less than {} % of u² each (at these "
          "positions their first-order effect is nil) and are not listed.",
          below, kShown);
    o += "</p>\n";
  }
  o += figure(bar_chart_svg("chart-pareto", "Share of each input in u²(K1)", bars,
                            Axis{"share of u²(K1)", "%", false, {}, {}, {}}, "{:.1f} %"),
              "Pareto chart of the K1 budget: each input's contribution (c u)² as a share of "
              "u_c², largest first.");
  return o + "</section>\n";
}

std::string verdicts(const Json& doc, const Json* budget) {
  std::string o = "<section id=\"verdicts\">\n<h2>12. Validation</h2>\n<ul>\n";
  auto item = [&](bool ok, const std::string& what) {
    o += std::string("<li><span class=\"") +
         (ok ? "verdict-ok\">passed" : "verdict-attention\">attention") + "</span>: " + esc(what) +
         "</li>\n";
  };
  const Json& fits = doc["fit"]["fits"];
  int usable = 0;
  for (const auto& f : fits) {
    usable += f.value("usable", false) ? 1 : 0;
    for (const auto& w : f.value("warnings", Json::array()))
      item(false, fmt::format("unit {} run {}: {}", text(f, "unit"), f.value("run", 0),
                              w.get<std::string>()));
  }
  item(usable == static_cast<int>(fits.size()),
       fmt::format("{} of {} runs give a usable fit", usable, fits.size()));
  if (budget != nullptr) {
    for (const auto& r : (*budget)["repeatability"]) {
      const std::string verdict = text(r, "verdict");
      item(verdict == "consistent",
           fmt::format(
               "spread of {} for unit {}: {} (observed s = {} {}, predicted σ = {} {}, p = {})",
               text(r, "coefficient"), text(r, "unit"), text(r, "verdict_text"),
               significant(number(r, "observed_s").value_or(NAN), 2),
               pretty_unit(text(r, "coefficient_unit")),
               significant(number(r, "predicted_sd").value_or(NAN), 2),
               pretty_unit(text(r, "coefficient_unit")),
               rounding::p_value(number(r, "p_value").value_or(NAN), 2)));
    }
    if (const Json* mc = section(*budget, "monte_carlo")) {
      for (const auto& out : (*mc)["outputs"]) {
        if (!out.contains("validation")) continue;
        item(out["validation"].value("passed", false), text(out["validation"], "verdict"));
      }
      for (const auto& w : mc->value("warnings", Json::array())) item(false, w.get<std::string>());
    }
    for (const auto& w : (*budget)["proper_budget"].value("warnings", Json::array()))
      item(false, w.get<std::string>());
  }
  return o + "</ul>\n</section>\n";
}

}  // namespace

// The data island: JSON inside <script>, its <, > and & written as \u escapes (they occur only
// in strings), so no text in it can end the element or break the XML.
std::string data_island(const nlohmann::ordered_json& doc) {
  const std::string dumped = doc.dump();
  std::string out;
  out.reserve(dumped.size());
  for (char c : dumped) {
    if (c == '<') {
      out += "\\u003c";
    } else if (c == '>') {
      out += "\\u003e";
    } else if (c == '&') {
      out += "\\u0026";
    } else {
      out += c;
    }
  }
  return out;
}

// The report of a run that is one of the other static tests (no tumble to fit): what was
// tested and on which station, and the test's results.
std::string static_test_html(const Json& doc, const std::string& head) {
  const Json& id = doc.contains("identification") ? doc["identification"] : Json::object();
  std::string o = head;
  o += "<section id=\"identification\">\n<h2>1. Identification</h2>\n<table class=\"kv\">\n";
  o += row({"Station", esc(text(id, "station"))});
  o += row({"Test plan", esc(text(id, "plan"))});
  if (id.contains("run_id") && !id["run_id"].is_null())
    o += row(
        {"Run in the database", esc(text(id, "run_id") + ", started " + text(id, "started_utc") +
                                    ", ended " + text(id, "ended_utc"))});
  std::string instruments;
  for (const auto& i : id.value("instruments", Json::array()))
    instruments += "<li>" + esc(text(i, "role")) + ": " + esc(text(i, "identity")) + "</li>";
  if (!instruments.empty()) o += row({"Instruments", "<ul>" + instruments + "</ul>"});
  o += "</table>\n</section>\n";
  o += "<section id=\"static-tests\">\n<h2>2. Results</h2>\n" + static_tests_parts(doc) +
       "</section>\n";
  o += "<p class=\"statement\">The results refer to the unit as tested, under the conditions "
       "above. Every number here is in the JSON document embedded in this file.</p>\n";
  return o;
}

// A run that is not complete (interrupted, failed, still running): said at the top of the report
// and, printed, at the top of every page.
std::string not_complete_style(const Json& meta) {
  if (!meta.contains("run_status")) return "";
  return "\n@page { @top-center { content: \"PRELIMINARY: run " + text(meta, "run_status") +
         ", not a complete calibration\"; font: bold 9pt sans-serif; } }\n"
         ".not-complete { border: 2px solid #b00; padding: 4px 8px; font-weight: bold; }\n";
}

std::string not_complete_banner(const Json& meta) {
  if (!meta.contains("run_status")) return "";
  return "<p class=\"not-complete\">PRELIMINARY: this run is " + esc(text(meta, "run_status")) +
         ", not complete; its results are not a calibration.</p>\n";
}

std::string report_html(const Json& doc) {
  const Json& meta = doc.at("report");
  const Json* budget = section(doc, "budget");
  std::string o =
      "<!DOCTYPE html>\n<html xmlns=\"http://www.w3.org/1999/xhtml\" lang=\"en\">\n<head>\n<meta "
      "charset=\"utf-8\"/>\n<meta name=\"viewport\" content=\"width=device-width, "
      "initial-scale=1\"/>\n<title>" +
      esc(text(meta, "title")) + "</title>\n<style>" + style() + not_complete_style(meta) +
      "</style>\n</head>\n<body>\n";
  o += "<header>\n<h1>" + esc(text(meta, "title")) + "</h1>\n" + not_complete_banner(meta) +
       "<p>Report of " + esc(text(meta, "source")) + " · generated " +
       esc(text(meta, "generated_utc")) + " by accelcal " + esc(text(meta, "accelcal_version")) +
       "</p>\n</header>\n";
  if (section(doc, "fit") == nullptr) {
    return static_test_html(doc, o) +
           "<script type=\"application/json\" id=\"accelcal-report-data\">" + data_island(doc) +
           "</script>\n</body>\n</html>\n";
  }
  o += identification(doc, budget);
  o += conditions_and_method(doc, budget);
  o += results(doc, budget);
  o += budget_section(budget);
  o += residual_chart(doc);
  o += run_charts(doc, budget);
  o += monte_carlo_chart(budget);
  o += allan_chart(doc);
  o += temperature_chart_section(doc);
  o += static_tests_section(doc);
  o += verdicts(doc, budget);
  o += "<p class=\"statement\">The expanded uncertainty U is the combined standard uncertainty "
       "multiplied by the coverage factor k, for the stated coverage probability (JCGM "
       "100:2008 section 6). The results refer to the unit as tested, under the conditions "
       "above. Every number here is in the JSON document embedded in this file.</p>\n";
  o += "<script type=\"application/json\" id=\"accelcal-report-data\">" + data_island(doc) +
       "</script>\n</body>\n</html>\n";
  return o;
}

}  // namespace accelcal::report
