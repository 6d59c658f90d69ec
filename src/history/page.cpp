// The history's page (history_html): one chart and one table per coefficient, drawn from the
// same UnitHistory that history_json writes, so the page and the JSON cannot disagree.
#include <fmt/format.h>

#include <algorithm>
#include <string>
#include <vector>

#include "accelcal/core/utc.hpp"
#include "accelcal/history/history_json.hpp"
#include "accelcal/history/unit_history.hpp"
#include "accelcal/report/page.hpp"
#include "accelcal/report/page_json.hpp"
#include "accelcal/report/svg_chart.hpp"

namespace accelcal::history {

namespace {

using report::xml_escape;

// 2024-07-02 as 2024.5: the year and the part of it gone by.
double decimal_year(const std::string& date_utc) {
  const auto t = utc::parse(date_utc);
  if (!t) return 0.0;
  const int year = std::stoi(date_utc.substr(0, 4));
  const auto start = utc::parse(fmt::format("{:04d}-01-01", year));
  const auto next = utc::parse(fmt::format("{:04d}-01-01", year + 1));
  return year + utc::years_between(*start, *t) / utc::years_between(*start, *next);
}

double to_decimal_year(const UnitHistory& h, double years_since_first) {
  const auto first = utc::parse(h.calibrations.front().date_utc);
  return decimal_year(utc::format(utc::add_years(*first, years_since_first)));
}

std::string chart_of(const UnitHistory& h, const CoefficientHistory& c,
                     const HistoryOptions& options) {
  const model::CoefficientInfo& info = model::info(c.coefficient);
  const std::string id =
      report::element_id("chart-" + std::string(info.name) +
                         (c.temperature_C ? fmt::format("-{:g}C", *c.temperature_C) : ""));
  report::Axis x, y;
  x.label = "date";
  x.unit = "year";
  y.label = std::string(info.symbol);
  y.unit = std::string(info.unit);
  report::Chart chart(id, std::string(info.symbol) + " across the unit's calibrations", x, y);
  report::Series points;
  points.name = "calibration (value ± U)";
  points.mark = report::Mark::points;
  for (const auto& p : c.points) {
    points.x.push_back(decimal_year(p.date_utc));
    points.y.push_back(p.value);
    points.y_low.push_back(p.value - p.expanded_uncertainty);
    points.y_high.push_back(p.value + p.expanded_uncertainty);
  }
  chart.add(points);
  if (c.drift) {
    const double end = c.interval.available ? c.points.back().years + c.interval.years_after_last
                                            : c.points.back().years;
    const double k = prediction_factor(*c.drift, options);
    report::Series line;
    line.name = "drift line";
    line.color = "#c55a11";
    report::Band band, confidence;
    band.name =
        fmt::format("prediction band of the next calibration (k = {:.2f}, {:g} % one-sided)", k,
                    100.0 * options.confidence);
    band.color = "#f4cccc";
    confidence.name = fmt::format("confidence band of the line (k = {:.2f})", k);
    confidence.color = "#e6b8af";
    const int n = 50;
    for (int i = 0; i <= n; ++i) {
      const double t = end * i / n;
      const double value = c.drift->intercept + c.drift->rate_per_year * t;
      const double w = k * c.drift->next_calibration_u(t);
      const double wl = k * c.drift->prediction_u(t);
      line.x.push_back(to_decimal_year(h, t));
      line.y.push_back(value);
      band.x.push_back(line.x.back());
      band.low.push_back(value - w);
      band.high.push_back(value + w);
      confidence.x.push_back(line.x.back());
      confidence.low.push_back(value - wl);
      confidence.high.push_back(value + wl);
    }
    chart.add(band);
    chart.add(confidence);
    chart.add(line);
  }
  auto rule = [&](bool vertical, double at, const std::string& label, const char* color) {
    report::Rule r;
    r.vertical = vertical;
    r.label_left = vertical;  // the date's label inside the plot, left of its line
    r.at = at;
    r.label = label;
    r.color = color;
    chart.add(r);
  };
  if (c.tolerance && c.tolerance->lower)
    rule(false, *c.tolerance->lower, "lower tolerance limit", "#a50021");
  if (c.tolerance && c.tolerance->upper)
    rule(false, *c.tolerance->upper, "upper tolerance limit", "#a50021");
  if (c.interval.available) {
    rule(true, decimal_year(c.interval.next_date_utc),
         "next calibration " + c.interval.next_date_utc, "#1f4e79");
  }
  return "<figure>" + chart.svg() + "<figcaption>" +
         xml_escape(std::string(info.symbol) +
                    ": each calibration with its expanded uncertainty; the drift line with the "
                    "confidence band of the line and the prediction band of a next calibration "
                    "(one-sided); the tolerance from the plan's [limits]; the recommended next "
                    "calibration, from the prediction band.") +
         "</figcaption></figure>\n";
}

std::string row(const std::string& label, const std::string& value) {
  return "<tr><th>" + xml_escape(label) + "</th><td>" + xml_escape(value) + "</td></tr>";
}

std::string summary_of(const CoefficientHistory& c) {
  const std::string unit(model::info(c.coefficient).unit);
  std::string t = "<table class=\"kv\">";
  if (c.drift) {
    t += row("drift", fmt::format("{:+.3g} ± {:.2g} {}/year (standard uncertainty), |t| = {:.2f}: "
                                  "{}",
                                  c.drift->rate_per_year, c.drift->u_rate, unit,
                                  std::abs(c.drift->t_statistic),
                                  c.drift->significant ? "significant" : "not significant"));
  } else {
    t += row("drift", c.drift_reason);
  }
  if (c.stability) {
    t += row("standard deviation of the calibrations",
             fmt::format("{:.3g} {}{}", c.stability->s_about_mean, unit,
                         c.stability->relative_ppm
                             ? fmt::format(" ({:.3g} ppm)", *c.stability->relative_ppm)
                             : ""));
  }
  if (c.chart) {
    t +=
        row("control chart", fmt::format("centre {:.7g} {}, limits {:.7g} to {:.7g}{}",
                                         c.chart->centre, unit, c.chart->lower, c.chart->upper,
                                         c.chart->outside.empty() ? "" : ", calibrations outside"));
  }
  t += row("next calibration",
           c.interval.available ? c.interval.next_date_utc + (c.interval.capped ? " (capped)" : "")
                                : c.interval.reason);
  return t + "</table>\n";
}

std::string calibrations_table(const UnitHistory& h) {
  std::string t =
      "<table><thead><tr><th>date (UTC)</th><th>run</th><th>plan</th></tr></thead><tbody>";
  for (const auto& c : h.calibrations) {
    t += "<tr><td>" + xml_escape(c.date_utc.substr(0, 10)) + "</td><td>" +
         std::to_string(c.run_id) + "</td><td>" + xml_escape(c.plan) + "</td></tr>";
  }
  return t + "</tbody></table>\n";
}

}  // namespace

std::string history_html(const UnitHistory& h, const HistoryOptions& options) {
  std::string o =
      "<!DOCTYPE html>\n<html xmlns=\"http://www.w3.org/1999/xhtml\" lang=\"en\">\n<head>\n"
      "<meta charset=\"utf-8\"/>\n<title>History of unit " +
      xml_escape(h.serial) +
      "</title>\n<style>\n"
      "body { font: 10pt \"DejaVu Sans\", sans-serif; max-width: 190mm; margin: 0 auto; }\n"
      "table { border-collapse: collapse; width: 100%; margin: 2mm 0; }\n"
      "th, td { border: 1px solid #c9d6e3; padding: 1mm 2mm; text-align: left; }\n"
      "thead { display: table-header-group; } tr { break-inside: avoid; }\n"
      "figure { margin: 3mm 0; break-inside: avoid; }\n" +
      report::chart_css() + "</style>\n</head>\n<body>\n<h1>History of unit " +
      xml_escape(h.serial) + "</h1>\n";
  o += "<p>" +
       xml_escape(h.next_calibration_utc.empty()
                      ? "No recommended date: " + h.next_calibration_basis + "."
                      : fmt::format("Recommended next calibration: {} ({}; ILAC-G24:2007 method "
                                    "2 on the drift line, {:g} % one-sided).",
                                    h.next_calibration_utc, h.next_calibration_basis,
                                    100.0 * options.confidence)) +
       "</p>\n<h2>Calibrations</h2>\n" + calibrations_table(h);
  for (const auto& n : h.notes) o += "<p>" + xml_escape(n) + "</p>\n";
  for (const auto& c : h.coefficients) {
    const model::CoefficientInfo& info = model::info(c.coefficient);
    o += "<section><h2>" + xml_escape(std::string(info.symbol)) +
         (c.temperature_C ? xml_escape(fmt::format(" at {:g} °C", *c.temperature_C)) : "") +
         "</h2>\n" + chart_of(h, c, options) + summary_of(c) + "</section>\n";
  }
  o += "<script type=\"application/json\" id=\"accelcal-history-data\">" +
       report::data_island(history_json(h, options)) + "</script>\n</body>\n</html>\n";
  return o;
}

}  // namespace accelcal::history
