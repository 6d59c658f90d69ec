// Charts for reports, as inline SVG: x-y charts (lines, points with error bars, step
// histograms, shaded bands, reference lines) on linear or logarithmic axes, and horizontal
// bar charts. Output is well-formed XML with no external references, so it can be embedded in
// a self-contained HTML file. Every chart has a title and axes labelled with their units.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace accelcal::report {

struct Axis {
  std::string label;               ///< e.g. "K1"
  std::string unit;                ///< e.g. "mA/g"; shown as "label (unit)"
  bool log = false;                ///< base-10 logarithmic (all values must be > 0)
  std::optional<double> min, max;  ///< default: the data's range, padded to whole ticks
  std::vector<double> ticks;       ///< explicit ticks (e.g. every 90°); default: chosen
};

/// Tick positions for a linear axis over [lo, hi]: multiples of 1, 2 or 5 × 10^k, at most
/// `max_ticks` intervals, the first ≤ lo and the last ≥ hi. A zero-width range is widened.
std::vector<double> linear_ticks(double lo, double hi, int max_ticks = 6);

/// Tick positions for a log axis over [lo, hi] (0 < lo ≤ hi): the decades 10^k from the one at
/// or below lo to the one at or above hi; where that gives fewer than three ticks, 2 and 5 ×
/// 10^k are added.
std::vector<double> log_ticks(double lo, double hi);

/// A tick's label: as few digits as tell neighbouring ticks apart (`step` the tick spacing);
/// exponent form outside 1e-3..1e5.
std::string tick_label(double value, double step);

enum class Mark { line, points, line_and_points };

struct Series {
  std::string name;  ///< legend entry
  std::vector<double> x, y;
  Mark mark = Mark::line;
  std::string color = "#1f4e79";
  bool dashed = false;
  /// Error bars (absolute low and high y), empty or one per point.
  std::vector<double> y_low, y_high;
};

/// A shaded region between two curves over x.
struct Band {
  std::string name;
  std::vector<double> x, low, high;
  std::string color = "#9dc3e6";
};

/// A horizontal (y = at) or vertical (x = at) reference line with a label.
struct Rule {
  bool vertical = false;
  double at = 0.0;
  std::string label;
  std::string color = "#7f7f7f";
  bool dashed = true;
  int label_row = 0;        ///< vertical rules: which line of labels under the top (0, 1, ...)
  bool label_left = false;  ///< vertical rules: the label to the left of the line
};

/// A histogram as bars: counts[i] over [edges[i], edges[i+1]).
struct Histogram {
  std::string name;
  std::vector<double> edges, counts;
  std::string color = "#9dc3e6";
};

class Chart {
 public:
  /// `id` is the chart's element id (letters, digits, '-'); `title` is shown above it.
  Chart(std::string id, std::string title, Axis x, Axis y);
  Chart& add(Series s);
  Chart& add(Band b);
  Chart& add(Rule r);
  Chart& add(Histogram h);
  /// The number of data elements drawn (points, segments of lines, bars, bands).
  std::size_t data_count() const;
  /// The chart as an `<svg>` element, `width` × `height` in CSS pixels (it scales to fit).
  std::string svg(int width = 640, int height = 360) const;

 private:
  std::string id_, title_;
  Axis x_, y_;
  std::vector<Series> series_;
  std::vector<Band> bands_;
  std::vector<Rule> rules_;
  std::vector<Histogram> histograms_;
};

struct Bar {
  std::string label;
  double value = 0.0;
};

/// Horizontal bars in the order given (a Pareto chart when sorted by value), from zero, with
/// each bar's value printed beside it using `value_format` (fmt syntax, e.g. "{:.1f} %").
std::string bar_chart_svg(const std::string& id, const std::string& title,
                          const std::vector<Bar>& bars, const Axis& value_axis,
                          const std::string& value_format = "{:.3g}", int width = 640);

/// The CSS the charts are drawn with (frame, grid, ticks, labels): a page that embeds charts
/// puts it in its `<style>`.
std::string chart_css();

/// `text` as an element id (a chart's): letters and digits kept, anything else '-'.
std::string element_id(const std::string& text);

/// Text for XML: & < > " escaped.
std::string xml_escape(const std::string& text);

}  // namespace accelcal::report
