#include "accelcal/report/svg_chart.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cassert>
#include <cctype>
#include <cmath>
#include <limits>

#include "accelcal/core/error.hpp"

namespace accelcal::report {

std::string xml_escape(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

std::vector<double> linear_ticks(double lo, double hi, int max_ticks) {
  if (!(std::isfinite(lo) && std::isfinite(hi)) || max_ticks < 1)
    throw Error("an axis needs a finite range, got [" + format_number(lo) + ", " +
                format_number(hi) + "]");
  if (lo > hi) std::swap(lo, hi);
  if (hi - lo <= 1e-12 * std::max(std::abs(lo), std::abs(hi))) {
    // One value (or none spread): a range of ±1 % of it, or ±1 about zero.
    const double half = lo == 0.0 ? 1.0 : 0.01 * std::abs(lo);
    lo -= half;
    hi += half;
  }
  const double raw = (hi - lo) / max_ticks;
  const int e = static_cast<int>(std::floor(std::log10(raw)));
  const double decade = std::pow(10.0, e);
  double m = 1.0;
  for (double candidate : {1.0, 2.0, 5.0, 10.0}) {
    m = candidate;
    const double step = m * decade;
    if (std::ceil(hi / step - 1e-9) - std::floor(lo / step + 1e-9) <= max_ticks) break;
  }
  const double step = m * decade;
  const double first = std::floor(lo / step + 1e-9);
  const double last = std::ceil(hi / step - 1e-9);
  // k m / 10^-e rather than k m 10^e: dividing by an exact power of ten gives the double
  // nearest the decimal tick (0.6, not 0.6000000000000001).
  const double inverse = e < 0 ? std::pow(10.0, -e) : 0.0;
  std::vector<double> ticks;
  for (double k = first; k <= last + 0.5; k += 1.0)
    ticks.push_back(e < 0 ? (k * m) / inverse : k * m * decade);
  return ticks;
}

std::vector<double> log_ticks(double lo, double hi) {
  if (!(lo > 0.0 && hi > 0.0 && std::isfinite(lo) && std::isfinite(hi)))
    throw Error("a logarithmic axis needs values > 0, got [" + format_number(lo) + ", " +
                format_number(hi) + "]");
  if (lo > hi) std::swap(lo, hi);
  const int k0 = static_cast<int>(std::floor(std::log10(lo) + 1e-9));
  int k1 = static_cast<int>(std::ceil(std::log10(hi) - 1e-9));
  if (k1 == k0) ++k1;
  std::vector<double> ticks;
  for (int k = k0; k <= k1; ++k) ticks.push_back(std::pow(10.0, k));
  if (ticks.size() < 3) {
    std::vector<double> finer;
    for (int k = k0; k < k1; ++k) {
      for (double m : {1.0, 2.0, 5.0}) finer.push_back(m * std::pow(10.0, k));
    }
    finer.push_back(std::pow(10.0, k1));
    ticks = std::move(finer);
  }
  return ticks;
}

std::string tick_label(double value, double step) {
  if (value == 0.0) return "0";
  const double a = std::abs(value);
  if (a >= 1e-3 && a < 1e5) {
    const int decimals = std::max(0, static_cast<int>(std::ceil(-std::log10(step) - 1e-9)));
    return fmt::format("{:.{}f}", value, decimals);
  }
  // Enough mantissa digits to separate neighbours, at least one.
  const int digits = std::max(
      1,
      static_cast<int>(std::floor(std::log10(a) + 1e-9) - std::floor(std::log10(step) + 1e-9)) + 1);
  return fmt::format("{:.{}e}", value, digits - 1);
}

namespace {

constexpr double kLeft = 84.0, kRight = 34.0, kBottom = 50.0;

struct Scale {
  double lo = 0.0, hi = 1.0;
  bool log = false;
  std::vector<double> ticks;
  double fraction(double v) const {
    if (log) return (std::log10(v) - std::log10(lo)) / (std::log10(hi) - std::log10(lo));
    return (v - lo) / (hi - lo);
  }
};

Scale make_scale(const Axis& axis, std::vector<double> values) {
  values.erase(std::remove_if(values.begin(), values.end(),
                              [&](double v) { return !std::isfinite(v) || (axis.log && v <= 0); }),
               values.end());
  double lo = axis.min.value_or(values.empty() ? (axis.log ? 1.0 : 0.0)
                                               : *std::min_element(values.begin(), values.end()));
  double hi = axis.max.value_or(values.empty() ? (axis.log ? 10.0 : 1.0)
                                               : *std::max_element(values.begin(), values.end()));
  Scale s;
  s.log = axis.log;
  s.ticks = !axis.ticks.empty() ? axis.ticks : axis.log ? log_ticks(lo, hi) : linear_ticks(lo, hi);
  s.lo = axis.min ? *axis.min : s.ticks.front();
  s.hi = axis.max ? *axis.max : s.ticks.back();
  if (s.hi <= s.lo) s.hi = s.lo + 1.0;
  s.ticks.erase(std::remove_if(s.ticks.begin(), s.ticks.end(),
                               [&](double t) {
                                 return t < s.lo * (1 - 1e-12) - 1e-300 ||
                                        t > s.hi * (1 + 1e-12) + 1e-300;
                               }),
                s.ticks.end());
  return s;
}

std::string axis_title(const Axis& a) {
  return a.unit.empty() ? a.label : a.label + " (" + a.unit + ")";
}

std::string dash(bool dashed) {
  return dashed ? " stroke-dasharray=\"6 4\"" : "";
}

// At most `chars` characters (UTF-8 code points), the last an ellipsis when cut.
std::string shortened(const std::string& text, std::size_t chars) {
  std::size_t count = 0, cut = text.size();
  for (std::size_t i = 0; i < text.size(); ++i) {
    if ((static_cast<unsigned char>(text[i]) & 0xC0) == 0x80) continue;  // a continuation byte
    if (count == chars - 1) cut = i;
    if (++count > chars) return text.substr(0, cut) + "…";
  }
  return text;
}

}  // namespace

Chart::Chart(std::string id, std::string title, Axis x, Axis y)
    : id_(std::move(id)), title_(std::move(title)), x_(std::move(x)), y_(std::move(y)) {}

Chart& Chart::add(Series s) {
  if (s.x.size() != s.y.size()) throw Error("a chart series needs as many x as y values");
  if (!s.y_low.empty() && (s.y_low.size() != s.y.size() || s.y_high.size() != s.y.size()))
    throw Error("a chart series needs error bars for every point or none");
  series_.push_back(std::move(s));
  return *this;
}
Chart& Chart::add(Band b) {
  if (b.x.size() != b.low.size() || b.x.size() != b.high.size())
    throw Error("a chart band needs as many x as low and high values");
  bands_.push_back(std::move(b));
  return *this;
}
Chart& Chart::add(Rule r) {
  rules_.push_back(std::move(r));
  return *this;
}
Chart& Chart::add(Histogram h) {
  if (h.edges.size() != h.counts.size() + 1)
    throw Error("a histogram needs one edge more than bins");
  histograms_.push_back(std::move(h));
  return *this;
}

std::size_t Chart::data_count() const {
  std::size_t n = bands_.size();
  for (const auto& s : series_) n += s.x.size();
  for (const auto& h : histograms_) n += h.counts.size();
  return n;
}

std::string Chart::svg(int width, int height) const {
  std::vector<double> xs, ys;
  for (const auto& s : series_) {
    xs.insert(xs.end(), s.x.begin(), s.x.end());
    ys.insert(ys.end(), s.y.begin(), s.y.end());
    ys.insert(ys.end(), s.y_low.begin(), s.y_low.end());
    ys.insert(ys.end(), s.y_high.begin(), s.y_high.end());
  }
  for (const auto& b : bands_) {
    xs.insert(xs.end(), b.x.begin(), b.x.end());
    ys.insert(ys.end(), b.low.begin(), b.low.end());
    ys.insert(ys.end(), b.high.begin(), b.high.end());
  }
  for (const auto& h : histograms_) {
    xs.insert(xs.end(), h.edges.begin(), h.edges.end());
    ys.insert(ys.end(), h.counts.begin(), h.counts.end());
    if (!y_.log) ys.push_back(0.0);
  }
  for (const auto& r : rules_) (r.vertical ? xs : ys).push_back(r.at);
  const Scale sx = make_scale(x_, xs);
  const Scale sy = make_scale(y_, ys);

  std::vector<std::pair<std::string, std::string>> legend;  // (name, swatch element)
  for (const auto& s : series_)
    if (!s.name.empty()) legend.emplace_back(s.name, s.color);
  for (const auto& b : bands_)
    if (!b.name.empty()) legend.emplace_back(b.name, b.color);
  for (const auto& h : histograms_)
    if (!h.name.empty()) legend.emplace_back(h.name, h.color);
  const double top = legend.empty() ? 30.0 : 50.0;
  const double pw = width - kLeft - kRight;
  const double ph = height - top - kBottom;
  auto X = [&](double v) { return kLeft + pw * sx.fraction(v); };
  auto Y = [&](double v) { return top + ph * (1.0 - sy.fraction(v)); };
  auto inside_x = [&](double v) { return std::isfinite(v) && (!sx.log || v > 0); };
  auto inside_y = [&](double v) { return std::isfinite(v) && (!sy.log || v > 0); };

  std::string o = fmt::format(
      "<svg xmlns=\"http://www.w3.org/2000/svg\" class=\"chart\" id=\"{}\" viewBox=\"0 0 {} {}\" "
      "width=\"{}\" height=\"{}\" role=\"img\" aria-label=\"{}\" data-points=\"{}\">\n",
      id_, width, height, width, height, xml_escape(title_), data_count());
  o += fmt::format("<title>{}</title>\n", xml_escape(title_));
  o += fmt::format("<text x=\"{:.1f}\" y=\"18\" class=\"chart-title\">{}</text>\n", kLeft,
                   xml_escape(title_));
  // Legend in a row under the title.
  double lx = kLeft;
  for (const auto& [name, color] : legend) {
    o += fmt::format(
        "<rect x=\"{:.1f}\" y=\"30\" width=\"14\" height=\"8\" fill=\"{}\"/><text x=\"{:.1f}\" "
        "y=\"38\" class=\"legend\">{}</text>\n",
        lx, color, lx + 18, xml_escape(name));
    lx += 30.0 + 6.2 * static_cast<double>(name.size());
  }
  // Grid and ticks.
  o += "<g class=\"grid\">\n";
  const double xstep = sx.ticks.size() > 1 ? sx.ticks[1] - sx.ticks[0] : 1.0;
  const double ystep = sy.ticks.size() > 1 ? sy.ticks[1] - sy.ticks[0] : 1.0;
  for (double t : sx.ticks) {
    o += fmt::format(
        "<line x1=\"{0:.2f}\" y1=\"{1:.2f}\" x2=\"{0:.2f}\" y2=\"{2:.2f}\"/><text x=\"{0:.2f}\" "
        "y=\"{3:.2f}\" class=\"tick-x\">{4}</text>\n",
        X(t), top, top + ph, top + ph + 16, xml_escape(tick_label(t, sx.log ? t : xstep)));
  }
  for (double t : sy.ticks) {
    o += fmt::format(
        "<line x1=\"{1:.2f}\" y1=\"{0:.2f}\" x2=\"{2:.2f}\" y2=\"{0:.2f}\"/><text x=\"{3:.2f}\" "
        "y=\"{4:.2f}\" class=\"tick-y\">{5}</text>\n",
        Y(t), kLeft, kLeft + pw, kLeft - 6, Y(t) + 4,
        xml_escape(tick_label(t, sy.log ? t : ystep)));
  }
  o += "</g>\n";
  o += fmt::format(
      "<rect x=\"{:.2f}\" y=\"{:.2f}\" width=\"{:.2f}\" height=\"{:.2f}\" class=\"frame\"/>\n",
      kLeft, top, pw, ph);
  o += fmt::format("<text x=\"{:.2f}\" y=\"{:.2f}\" class=\"axis-x\">{}</text>\n", kLeft + pw / 2,
                   static_cast<double>(height) - 10, xml_escape(axis_title(x_)));
  o += fmt::format(
      "<text transform=\"translate(16 {:.2f}) rotate(-90)\" class=\"axis-y\">{}</text>\n",
      top + ph / 2, xml_escape(axis_title(y_)));

  // Data, clipped to the plot area.
  o += fmt::format(
      "<clipPath id=\"{0}-clip\"><rect x=\"{1:.2f}\" y=\"{2:.2f}\" width=\"{3:.2f}\" "
      "height=\"{4:.2f}\"/></clipPath>\n<g clip-path=\"url(#{0}-clip)\">\n",
      id_, kLeft, top, pw, ph);
  for (const auto& h : histograms_) {
    for (std::size_t i = 0; i < h.counts.size(); ++i) {
      const double base = sy.log ? sy.lo : 0.0;
      if (!inside_y(h.counts[i]) || h.counts[i] <= base) continue;
      o += fmt::format(
          "<rect class=\"data\" x=\"{:.2f}\" y=\"{:.2f}\" width=\"{:.2f}\" height=\"{:.2f}\" "
          "fill=\"{}\"/>\n",
          X(h.edges[i]), Y(h.counts[i]), std::max(0.5, X(h.edges[i + 1]) - X(h.edges[i])),
          Y(base) - Y(h.counts[i]), h.color);
    }
  }
  for (const auto& b : bands_) {
    std::string pts;
    for (std::size_t i = 0; i < b.x.size(); ++i)
      pts += fmt::format("{:.2f},{:.2f} ", X(b.x[i]), Y(b.high[i]));
    for (std::size_t i = b.x.size(); i-- > 0;)
      pts += fmt::format("{:.2f},{:.2f} ", X(b.x[i]), Y(b.low[i]));
    o += fmt::format("<polygon class=\"data\" points=\"{}\" fill=\"{}\" fill-opacity=\"0.45\"/>\n",
                     pts, b.color);
  }
  for (const auto& r : rules_) {
    if (r.vertical) {
      if (!inside_x(r.at)) continue;
      o += fmt::format(
          "<line class=\"rule\" x1=\"{0:.2f}\" y1=\"{1:.2f}\" x2=\"{0:.2f}\" y2=\"{2:.2f}\" "
          "stroke=\"{3}\"{4}/><text x=\"{5:.2f}\" y=\"{6:.2f}\" class=\"rule-label\" "
          "fill=\"{3}\" text-anchor=\"{7}\">{8}</text>\n",
          X(r.at), top, top + ph, r.color, dash(r.dashed), X(r.at) + (r.label_left ? -3 : 3),
          top + 12 + 12 * r.label_row, r.label_left ? "end" : "start", xml_escape(r.label));
    } else {
      if (!inside_y(r.at)) continue;
      o += fmt::format(
          "<line class=\"rule\" x1=\"{1:.2f}\" y1=\"{0:.2f}\" x2=\"{2:.2f}\" y2=\"{0:.2f}\" "
          "stroke=\"{3}\"{4}/><text x=\"{5:.2f}\" y=\"{6:.2f}\" class=\"rule-label\" "
          "fill=\"{3}\" text-anchor=\"end\">{7}</text>\n",
          Y(r.at), kLeft, kLeft + pw, r.color, dash(r.dashed), kLeft + pw - 4, Y(r.at) - 3,
          xml_escape(r.label));
    }
  }
  for (const auto& s : series_) {
    if (s.mark != Mark::points) {
      std::string pts;
      for (std::size_t i = 0; i < s.x.size(); ++i) {
        if (inside_x(s.x[i]) && inside_y(s.y[i]))
          pts += fmt::format("{:.2f},{:.2f} ", X(s.x[i]), Y(s.y[i]));
      }
      o += fmt::format(
          "<polyline class=\"data\" points=\"{}\" fill=\"none\" stroke=\"{}\" "
          "stroke-width=\"1.6\"{}/>\n",
          pts, s.color, dash(s.dashed));
    }
    for (std::size_t i = 0; i < s.x.size(); ++i) {
      if (!inside_x(s.x[i]) || !inside_y(s.y[i])) continue;
      if (!s.y_low.empty() && inside_y(s.y_low[i]) && inside_y(s.y_high[i])) {
        o += fmt::format(
            "<line class=\"errorbar\" x1=\"{0:.2f}\" y1=\"{1:.2f}\" x2=\"{0:.2f}\" y2=\"{2:.2f}\" "
            "stroke=\"{3}\"/>\n",
            X(s.x[i]), Y(s.y_low[i]), Y(s.y_high[i]), s.color);
      }
      if (s.mark != Mark::line) {
        o += fmt::format(
            "<circle class=\"data\" cx=\"{:.2f}\" cy=\"{:.2f}\" r=\"3\" fill=\"{}\"/>\n", X(s.x[i]),
            Y(s.y[i]), s.color);
      }
    }
  }
  o += "</g>\n</svg>\n";
  return o;
}

std::string bar_chart_svg(const std::string& id, const std::string& title,
                          const std::vector<Bar>& bars, const Axis& value_axis,
                          const std::string& value_format, int width) {
  constexpr double label_width = 260.0, row = 22.0, top = 30.0, bottom = 44.0;
  // About 6.5 px a character at 11 px: longer labels are cut, whole in their tooltip.
  constexpr std::size_t label_chars = 38;
  const double height = top + row * static_cast<double>(bars.size()) + bottom;
  double hi = value_axis.max.value_or(0.0);
  for (const auto& b : bars) hi = std::max(hi, b.value);
  const auto ticks = linear_ticks(0.0, hi > 0.0 ? hi : 1.0, 5);
  const double top_value = ticks.back();
  const double pw = width - label_width - 70.0;
  auto X = [&](double v) { return label_width + pw * v / top_value; };
  std::string o = fmt::format(
      "<svg xmlns=\"http://www.w3.org/2000/svg\" class=\"chart\" id=\"{}\" viewBox=\"0 0 {} "
      "{:.0f}\" width=\"{}\" height=\"{:.0f}\" role=\"img\" aria-label=\"{}\" "
      "data-points=\"{}\">\n<title>{}</title>\n",
      id, width, height, width, height, xml_escape(title), bars.size(), xml_escape(title));
  o += fmt::format("<text x=\"8\" y=\"18\" class=\"chart-title\">{}</text>\n<g class=\"grid\">\n",
                   xml_escape(title));
  const double step = ticks.size() > 1 ? ticks[1] - ticks[0] : 1.0;
  for (double t : ticks) {
    o += fmt::format(
        "<line x1=\"{0:.2f}\" y1=\"{1:.2f}\" x2=\"{0:.2f}\" y2=\"{2:.2f}\"/><text x=\"{0:.2f}\" "
        "y=\"{3:.2f}\" class=\"tick-x\">{4}</text>\n",
        X(t), top, height - bottom, height - bottom + 16, xml_escape(tick_label(t, step)));
  }
  o += "</g>\n";
  for (std::size_t i = 0; i < bars.size(); ++i) {
    const double y = top + row * static_cast<double>(i);
    const double v = std::isfinite(bars[i].value) ? std::max(0.0, bars[i].value) : 0.0;
    o += fmt::format(
        "<text x=\"{:.2f}\" y=\"{:.2f}\" class=\"bar-label\"><title>{}</title>{}</text>\n<rect "
        "class=\"data\" "
        "x=\"{:.2f}\" y=\"{:.2f}\" width=\"{:.2f}\" height=\"{:.2f}\" fill=\"#2e75b6\"/>\n<text "
        "x=\"{:.2f}\" y=\"{:.2f}\" class=\"bar-value\">{}</text>\n",
        label_width - 8, y + 15, xml_escape(bars[i].label),
        xml_escape(shortened(bars[i].label, label_chars)), label_width, y + 4,
        std::max(0.5, X(v) - label_width), row - 8, X(v) + 4, y + 15,
        xml_escape(fmt::format(fmt::runtime(value_format), bars[i].value)));
  }
  o += fmt::format("<text x=\"{:.2f}\" y=\"{:.2f}\" class=\"axis-x\">{}</text>\n</svg>\n",
                   label_width + pw / 2, height - 8, xml_escape(axis_title(value_axis)));
  return o;
}

std::string element_id(const std::string& text) {
  std::string out;
  for (char c : text) out += std::isalnum(static_cast<unsigned char>(c)) ? c : '-';
  return out;
}

std::string chart_css() {
  return R"css(svg.chart { width: 100%; height: auto; background: #ffffff; }
svg .grid line { stroke: #e3e9ef; stroke-width: 1; }
svg .frame { fill: none; stroke: #7f8c99; stroke-width: 1; }
svg text { font-family: "DejaVu Sans", Arial, sans-serif; font-size: 11px; fill: #333333; }
svg .chart-title { font-size: 13px; font-weight: 600; }
svg .tick-x { text-anchor: middle; }
svg .tick-y { text-anchor: end; }
svg .axis-x, svg .axis-y { text-anchor: middle; font-size: 12px; }
svg .bar-label { text-anchor: end; }
svg .rule-label { font-size: 10px; }
svg .errorbar { stroke-width: 1.2; }
)css";
}

}  // namespace accelcal::report
