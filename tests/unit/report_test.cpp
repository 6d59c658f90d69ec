// The report module: axis ticks, labels, the mapping of data to the plot, rounding to the
// uncertainty, and the certificate's sections and data island.
#include <gtest/gtest.h>

#include <cmath>
#include <regex>

#include "accelcal/core/error.hpp"
#include "accelcal/report/page.hpp"
#include "accelcal/report/page_json.hpp"
#include "accelcal/report/svg_chart.hpp"

namespace accelcal::report {
namespace {

TEST(Ticks, LinearAreRoundNumbersCoveringTheRange) {
  EXPECT_EQ(linear_ticks(0.0, 1.0, 5), (std::vector<double>{0.0, 0.2, 0.4, 0.6, 0.8, 1.0}));
  // The seed's K1 values: steps of 1e-5 or 2e-5 mA/g, covering 0.1998318 to 0.1998894.
  const auto k1 = linear_ticks(0.1998318, 0.1998894, 6);
  ASSERT_GE(k1.size(), 2u);
  EXPECT_LE(k1.front(), 0.1998318);
  EXPECT_GE(k1.back(), 0.1998894);
  EXPECT_LE(k1.size(), 7u);
  const double step = k1[1] - k1[0];
  EXPECT_NEAR(step, 1e-5, 1e-15);
  for (double t : k1) EXPECT_NEAR(std::remainder(t, step), 0.0, 1e-12) << t;
  // Negative ranges and zero itself, printed as 0 rather than -1e-17.
  const auto around = linear_ticks(-0.07, 0.09, 8);
  EXPECT_NE(std::find(around.begin(), around.end(), 0.0), around.end());
  // A range of one value is widened, not divided by zero.
  const auto one = linear_ticks(5.0, 5.0);
  EXPECT_LT(one.front(), 5.0);
  EXPECT_GT(one.back(), 5.0);
  EXPECT_THROW(linear_ticks(0.0, NAN), Error);
}

TEST(Ticks, LogarithmicAreDecadesOrOneTwoFive) {
  EXPECT_EQ(log_ticks(0.02, 900.0), (std::vector<double>{0.01, 0.1, 1.0, 10.0, 100.0, 1000.0}));
  EXPECT_EQ(log_ticks(2.0, 8.0), (std::vector<double>{1.0, 2.0, 5.0, 10.0}));
  EXPECT_THROW(log_ticks(0.0, 10.0), Error);
  EXPECT_THROW(log_ticks(-1.0, 10.0), Error);
}

TEST(Ticks, LabelsTellNeighboursApart) {
  EXPECT_EQ(tick_label(0.19984, 1e-5), "0.19984");
  EXPECT_EQ(tick_label(250.0, 50.0), "250");
  EXPECT_EQ(tick_label(0.5, 0.1), "0.5");
  EXPECT_EQ(tick_label(0.0, 0.1), "0");
  EXPECT_EQ(tick_label(2e-31, 5e-32), "2.0e-31");
  EXPECT_EQ(tick_label(1e-5, 1e-5), "1e-05");
}

// JCGM 100:2008 7.2.6: U to at most two significant digits, the value to the same place.
TEST(Rounding, ValueToTheDecimalPlaceOfTheUncertainty) {
  auto r = round_to_uncertainty(0.1998352375, 3.328e-5);
  EXPECT_EQ(r.value, "0.199835");
  EXPECT_EQ(r.uncertainty, "0.000033");
  // The GUM's own example (7.2.2): m_s = 100.021 47 g, u = 0.35 mg.
  r = round_to_uncertainty(100.02147, 0.00035);
  EXPECT_EQ(r.value, "100.02147");
  EXPECT_EQ(r.uncertainty, "0.00035");
  // U = 0.0996 rounds to 0.10: the value goes to two decimals, not three.
  r = round_to_uncertainty(3.14159, 0.0996);
  EXPECT_EQ(r.value, "3.14");
  EXPECT_EQ(r.uncertainty, "0.10");
  r = round_to_uncertainty(-208.67, 88.2);
  EXPECT_EQ(r.value, "-209");
  EXPECT_EQ(r.uncertainty, "88");
  r = round_to_uncertainty(12345.0, 876.0);  // U of 3 digits: the value to the tens
  EXPECT_EQ(r.value, "12350");
  EXPECT_EQ(r.uncertainty, "880");
  EXPECT_EQ(pretty_unit("ug/g2"), "µg/g²");
  EXPECT_EQ(pretty_unit("mA/g"), "mA/g");
}

double attribute(const std::string& svg, const std::string& element, const std::string& name) {
  const std::regex re("<" + element + "[^>]* " + name + "=\"([-0-9.]+)\"");
  std::smatch m;
  if (!std::regex_search(svg, m, re)) return NAN;
  return std::stod(m[1]);
}

// A point at the axes' lower ends lands on the plot's lower left corner, one at their upper
// ends on the upper right: the inverse of the mapping, checked at both ends.
TEST(Chart, MapsDataOntoThePlotArea) {
  Chart c("t", "A test", Axis{"angle", "°", false, 0.0, 300.0, {}},
          Axis{"dev", "µg", false, -1.0, 1.0, {}});
  c.add(Series{"lo", {0.0}, {-1.0}, Mark::points, "#000000", false, {}, {}});
  const std::string lo = c.svg(640, 360);
  Chart d("t", "A test", Axis{"angle", "°", false, 0.0, 300.0, {}},
          Axis{"dev", "µg", false, -1.0, 1.0, {}});
  d.add(Series{"hi", {300.0}, {1.0}, Mark::points, "#000000", false, {}, {}});
  const std::string hi = d.svg(640, 360);
  const double left = attribute(lo, "rect", "x");  // the frame's first attribute is x
  EXPECT_NEAR(attribute(lo, "circle", "cx"), 84.0, 0.01);
  EXPECT_NEAR(attribute(lo, "circle", "cy"), 360.0 - 50.0, 0.01);
  EXPECT_NEAR(attribute(hi, "circle", "cx"), 640.0 - 34.0, 0.01);
  EXPECT_NEAR(attribute(hi, "circle", "cy"), 50.0, 0.01);  // legend row: the plot starts at 50
  EXPECT_FALSE(std::isnan(left));
  EXPECT_NE(lo.find("angle (°)"), std::string::npos);
  EXPECT_NE(lo.find("dev (µg)"), std::string::npos);
  EXPECT_NE(lo.find("<title>A test</title>"), std::string::npos);
  EXPECT_NE(lo.find("data-points=\"1\""), std::string::npos);
}

TEST(Chart, LogAxesSkipWhatTheyCannotShow) {
  Chart c("log", "Allan", Axis{"tau", "s", true, {}, {}, {}}, Axis{"sigma", "g", true, {}, {}, {}});
  c.add(Series{"adev",
               {0.1, 1.0, 10.0, -1.0},
               {1e-3, 3e-4, 1e-4, 5.0},
               Mark::line_and_points,
               "#000000",
               false,
               {},
               {}});
  const std::string svg = c.svg();
  // Three points drawn, the one at tau = -1 left out; ticks at decades.
  std::size_t circles = 0;
  for (auto at = svg.find("<circle"); at != std::string::npos; at = svg.find("<circle", at + 1))
    ++circles;
  EXPECT_EQ(circles, 3u);
  EXPECT_NE(svg.find(">0.1<"), std::string::npos);
  EXPECT_NE(svg.find(">10<"), std::string::npos);
}

TEST(Chart, ExplicitTicksAreTheOnesDrawn) {
  Chart c("angles", "Residuals", Axis{"angle", "°", false, 0.0, 360.0, {0, 90, 180, 270, 360}},
          Axis{"r", "µg", false, {}, {}, {}});
  c.add(Series{"", {45.0, 300.0}, {0.1, -0.2}, Mark::points, "#000000", false, {}, {}});
  const std::string svg = c.svg();
  for (const char* label : {">90<", ">180<", ">270<", ">360<"})
    EXPECT_NE(svg.find(label), std::string::npos) << label;
  EXPECT_EQ(svg.find(">100<"), std::string::npos);
}

TEST(Chart, RefusesInconsistentSeriesAndEscapesText) {
  Chart c("bad", "x", Axis{}, Axis{});
  EXPECT_THROW(c.add(Series{"s", {1.0, 2.0}, {1.0}, Mark::line, "#000", false, {}, {}}), Error);
  EXPECT_THROW(c.add(Histogram{"h", {0.0, 1.0}, {1.0, 2.0}, "#000"}), Error);
  EXPECT_EQ(xml_escape("a < b & \"c\" > d"), "a &lt; b &amp; &quot;c&quot; &gt; d");
  const std::string bars = bar_chart_svg("p", "R & <T>", {{"R: a<b", 66.6}, {"gain", 7.4}},
                                         Axis{"share", "%", false, {}, {}, {}}, "{:.1f} %");
  EXPECT_EQ(bars.find("R & <T>"), std::string::npos);
  EXPECT_NE(bars.find("R &amp; &lt;T&gt;"), std::string::npos);
  EXPECT_NE(bars.find("66.6 %"), std::string::npos);
  // A label too long for its column is cut with an ellipsis, whole in its tooltip.
  const std::string label = "R: measured with Keysight 34401A, ohm4w 1 kOhm, 1y, µΩ";
  const std::string cut =
      bar_chart_svg("q", "t", {{label, 1.0}}, Axis{"s", "%", false, {}, {}, {}});
  EXPECT_NE(cut.find("<title>" + label + "</title>R: measured with Keysight 34401A, ohm…"),
            std::string::npos)
      << cut;
}

nlohmann::ordered_json small_document() {
  using J = nlohmann::ordered_json;
  J fits = J::array();
  for (int run = 1; run <= 3; ++run) {
    fits.push_back(J{{"unit", "SN<1>"},
                     {"run", run},
                     {"method", "four_point"},
                     {"usable", true},
                     {"k1_mA_per_g", 0.2 + 1e-6 * run},
                     {"observations",
                      J::array({J{{"angle_deg", 0.0}, {"mean_output", 1e-4 * run}, {"samples", 10}},
                                J{{"angle_deg", 90.0}, {"mean_output", 0.1}, {"samples", 10}}})}});
  }
  return J{{"report", {{"title", "Test report"}, {"source", "a test"}}},
           {"identification", J::object()},
           {"fit",
            {{"input", {{"file", "t.csv"}, {"output_unit", "V"}, {"resistance_ohm", 500.0}}},
             {"fits", fits},
             {"summaries", J::array({J{{"unit", "SN<1>"},
                                       {"quantity", "k1_mA_per_g"},
                                       {"n", 3},
                                       {"mean", 0.200002},
                                       {"s", 1e-6}}})}}},
           {"budget", nullptr},
           {"allan", nullptr}};
}

TEST(Certificate, HasEverySectionAndCarriesItsDocument) {
  const auto doc = small_document();
  const std::string html = report_html(doc);
  for (const char* id : {"identification", "conditions", "method", "results", "budget", "residuals",
                         "repeatability", "monte-carlo", "allan", "temperature", "verdicts"})
    EXPECT_NE(html.find(std::string("<section id=\"") + id + "\">"), std::string::npos) << id;
  EXPECT_NE(html.find("id=\"chart-residuals\""), std::string::npos);
  // An id made from a serial number keeps to letters, digits and '-'.
  EXPECT_NE(html.find("id=\"chart-run-SN-1-\""), std::string::npos);
  // The data island parses back to the document; the "<" in the serial is escaped in it.
  const std::string open = "<script type=\"application/json\" id=\"accelcal-report-data\">";
  const auto a = html.find(open);
  ASSERT_NE(a, std::string::npos);
  const auto b = html.find("</script>", a);
  const std::string island = html.substr(a + open.size(), b - a - open.size());
  EXPECT_EQ(island.find('<'), std::string::npos);
  EXPECT_EQ(nlohmann::ordered_json::parse(island), doc);
  // Without a budget the report says so instead of inventing one.
  EXPECT_NE(html.find("No budget"), std::string::npos);
  EXPECT_NE(html.find("No Monte Carlo"), std::string::npos);
  // Printed on A4 (issue 18): the results and per-run tables repeat their header on each page
  // (a header row inside <thead>, shown as a table header group) and rows are not split.
  EXPECT_NE(html.find("<table class=\"results\">\n<thead><tr>"), std::string::npos);
  EXPECT_NE(html.find("<table class=\"runs\">\n<thead><tr>"), std::string::npos);
  EXPECT_NE(html.find("thead { display: table-header-group; }"), std::string::npos);
  EXPECT_NE(html.find("tr { break-inside: avoid;"), std::string::npos);
}

}  // namespace
}  // namespace accelcal::report
