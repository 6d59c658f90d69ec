#include "accelcal/calibration/sequence.hpp"

#include <fmt/format.h>

#include <cmath>
#include <numbers>

#include "accelcal/core/file.hpp"
#include "accelcal/model/static_model.hpp"
#include "accelcal/units/unit.hpp"

#include "toml_reader.hpp"

namespace accelcal::calibration {

namespace {

// A duration of the plan's test table, >= 0 (or > 0), in s.
double seconds(const detail::TomlReader& rd, const toml::table& t, const char* key,
               const std::string& table, bool positive) {
  const double v = rd.quantity(t, key, table, "s");
  if (positive ? !(v > 0.0) : !(v >= 0.0)) {
    rd.fail(*t.get(key), table + "." + key,
            std::string(key) + (positive ? " must be > 0" : " must be >= 0"));
  }
  return v;
}

void read_turn_on(const detail::TomlReader& rd, const toml::table& to, Sequence& s) {
  rd.allow_only(to, "turn_on", {"cool_down_s", "stabilise_s"});
  Sequence::TurnOn turn_on;
  if (to.contains("cool_down_s"))
    turn_on.cool_down_s = seconds(rd, to, "cool_down_s", "turn_on", false);
  if (to.contains("stabilise_s"))
    turn_on.stabilise_s = seconds(rd, to, "stabilise_s", "turn_on", false);
  s.turn_on = turn_on;
}

// A record's length and interval: at least two readings, at most a million.
void check_record(const detail::TomlReader& rd, const toml::table& t, const std::string& table,
                  double duration_s, double interval_s) {
  const double n = duration_s / interval_s;
  if (n < 2.0 || n > 1e6) {
    rd.fail(*t.get("interval_s"), table + ".interval_s",
            fmt::format("duration_s / interval_s = {:g} readings: a record needs 2 to 1e6", n));
  }
}

void read_warm_up(const detail::TomlReader& rd, const toml::table& t, Sequence& s) {
  rd.allow_only(t, "warm_up", {"cool_down_s", "duration_s", "interval_s", "band"});
  Sequence::WarmUp w;
  if (t.contains("cool_down_s")) w.cool_down_s = seconds(rd, t, "cool_down_s", "warm_up", false);
  w.duration_s = seconds(rd, t, "duration_s", "warm_up", true);
  w.interval_s = seconds(rd, t, "interval_s", "warm_up", true);
  check_record(rd, t, "warm_up", w.duration_s, w.interval_s);
  w.band_g = rd.positive_quantity(t, "band", "warm_up", "g");
  s.warm_up = w;
}

void read_bias_stability(const detail::TomlReader& rd, const toml::table& t, Sequence& s) {
  rd.allow_only(t, "bias_stability", {"duration_s", "interval_s", "average_s", "warm_up_s"});
  Sequence::BiasStability b;
  b.duration_s = seconds(rd, t, "duration_s", "bias_stability", true);
  b.interval_s = seconds(rd, t, "interval_s", "bias_stability", true);
  check_record(rd, t, "bias_stability", b.duration_s, b.interval_s);
  b.average_s = seconds(rd, t, "average_s", "bias_stability", true);
  const double m = b.average_s / b.interval_s;
  if (std::abs(m - std::round(m)) > 1e-9 * m || b.average_s * 2.0 > b.duration_s) {
    rd.fail(*t.get("average_s"), "bias_stability.average_s",
            fmt::format("average_s must be a whole number of intervals ({:g} s) and at most half "
                        "the record ({:g} s)",
                        b.interval_s, b.duration_s));
  }
  if (t.contains("warm_up_s")) b.warm_up_s = seconds(rd, t, "warm_up_s", "bias_stability", false);
  s.bias_stability = b;
}

std::vector<double> list_of(const detail::TomlReader& rd, const toml::table& t, const char* key,
                            const std::string& table, const std::string& unit) {
  const toml::node& n = rd.required(t, key, table);
  const toml::array* a = n.as_array();
  const std::string field = table + "." + key;
  if (a == nullptr || a->empty()) rd.fail(n, field, std::string(key) + " must be a list");
  std::vector<double> out;
  for (const toml::node& e : *a) {
    double v = 0.0;
    if (e.is_number()) {
      v = *e.value<double>();
    } else if (e.is_string()) {
      try {
        v = units::value_in(*e.value<std::string>(), unit, field);
      } catch (const Error& err) {
        rd.fail(e, field, err.message());
      }
    } else {
      rd.fail(e, field, "each entry must be a number in " + unit + " or a value with its unit");
    }
    if (!std::isfinite(v)) rd.fail(e, field, "each entry must be finite");
    out.push_back(v);
  }
  return out;
}

void read_threshold(const detail::TomlReader& rd, const toml::table& t, Sequence& s) {
  rd.allow_only(t, "threshold", {"inputs", "steps", "fraction", "cycles", "warm_up_s"});
  Sequence::Threshold th;
  if (t.contains("inputs")) th.inputs_g = list_of(rd, t, "inputs", "threshold", "g");
  th.steps_g = list_of(rd, t, "steps", "threshold", "g");
  for (std::size_t k = 0; k < th.steps_g.size(); ++k) {
    if (!(th.steps_g[k] > 0.0) || (k > 0 && !(th.steps_g[k] > th.steps_g[k - 1]))) {
      rd.fail(*t.get("steps"), "threshold.steps", "the steps must be > 0 and ascending");
    }
  }
  for (double in : th.inputs_g) {
    if (!(in >= 0.0) || !(in + th.steps_g.back() <= 1.0)) {
      rd.fail(*t.get(t.contains("inputs") ? "inputs" : "steps"), "threshold.inputs",
              fmt::format("each input plus the largest step must lie in [0, 1] g (a tilt of the "
                          "head), got {:g} g + {:g} g",
                          in, th.steps_g.back()));
    }
  }
  if (t.contains("fraction")) {
    th.fraction = rd.number(t, "fraction", "threshold");
    if (!(th.fraction > 0.0 && th.fraction <= 1.0))
      rd.fail(*t.get("fraction"), "threshold.fraction", "fraction must lie in (0, 1]");
  }
  if (t.contains("cycles")) {
    const double c = rd.number(t, "cycles", "threshold");
    if (c != std::floor(c) || c < 1 || c > 100)
      rd.fail(*t.get("cycles"), "threshold.cycles", "cycles must be a whole number in 1..100");
    th.cycles = static_cast<int>(c);
  }
  if (t.contains("warm_up_s")) th.warm_up_s = seconds(rd, t, "warm_up_s", "threshold", false);
  s.threshold = th;
}

// The plan's test tables: at most one of them; a record needs one position.
void read_test_tables(const detail::TomlReader& rd, const toml::table& root, Sequence& s) {
  const char* found = nullptr;
  for (const char* key : {"turn_on", "warm_up", "bias_stability", "threshold"}) {
    const toml::node* n = root.get(key);
    if (n == nullptr) continue;
    if (found != nullptr) {
      rd.fail(
          *n, key,
          fmt::format("a plan is one test: it has [{}] and [{}]; make a plan of each", found, key));
    }
    found = key;
    const toml::table& t = rd.table(*n, key);
    const std::string_view k(key);
    if (k == "turn_on") read_turn_on(rd, t, s);
    if (k == "warm_up") read_warm_up(rd, t, s);
    if (k == "bias_stability") read_bias_stability(rd, t, s);
    if (k == "threshold") read_threshold(rd, t, s);
  }
  if (is_record(s) && s.positions_deg.size() != 1) {
    rd.fail(*root.get("sequence")->as_table()->get("positions_deg"), "sequence.positions_deg",
            fmt::format("a [{}] record is taken at one position: give positions_deg = [angle] "
                        "(IA horizontal for the bias: [0])",
                        found));
  }
}

// The steps a run of the plan takes, counted without expanding them.
double steps_per_run(const Sequence& s) {
  if (is_record(s)) {
    const double duration = s.warm_up ? s.warm_up->duration_s : s.bias_stability->duration_s;
    return std::floor(duration / record_interval_s(s) + 1e-9) + 1.0;
  }
  if (s.threshold) {
    return static_cast<double>(s.threshold->inputs_g.size() * s.threshold->steps_g.size()) *
           (2.0 * s.threshold->cycles + 1.0);
  }
  return static_cast<double>(s.positions_deg.size()) * (s.order == Order::both ? 2.0 : 1.0);
}

// A plan of more steps than a station takes in years is a mistake in it, and would not fit in
// memory: refused at its runs.
void check_size(const detail::TomlReader& rd, const toml::table& t, const Sequence& s) {
  constexpr double kMaxSteps = 1e7;
  const double steps = steps_per_run(s) * s.runs *
                       static_cast<double>(std::max<std::size_t>(1, s.temperatures_C.size()));
  if (steps > kMaxSteps) {
    rd.fail(*t.get("runs"), "sequence.runs",
            fmt::format("the plan has {:.0f} steps ({:.0f} a run): at most {:.0f}", steps,
                        steps_per_run(s), kMaxSteps));
  }
}

}  // namespace

Sequence parse_sequence(const std::string& plan_text, const std::string& file) {
  detail::TomlReader rd(file);
  const toml::table root = rd.parse(plan_text);
  const toml::node* n = root.get("sequence");
  if (n == nullptr) {
    rd.fail_table(root, "sequence",
                  "the plan has no [sequence] table: `accelcal run` needs the unit, "
                  "positions_deg, samples and runs (docs/plan-file.md)");
  }
  const toml::table& t = rd.table(*n, "sequence");
  rd.allow_only(t, "sequence",
                {"unit", "positions_deg", "order", "settle_s", "samples", "runs", "mounting",
                 "temperatures_C"});
  Sequence s;
  s.unit = rd.name(t, "unit", "sequence");
  const bool threshold = root.contains("threshold");
  if (threshold && t.contains("positions_deg")) {
    rd.fail(*t.get("positions_deg"), "sequence.positions_deg",
            "a threshold test's positions come from [threshold] inputs and steps: leave "
            "positions_deg out");
  }
  const toml::node* pos = threshold ? nullptr : &rd.required(t, "positions_deg", "sequence");
  const toml::array* a = pos != nullptr ? pos->as_array() : nullptr;
  if (pos != nullptr && (a == nullptr || a->empty())) {
    rd.fail(*pos, "sequence.positions_deg", "positions_deg must be a list of angles in degrees");
  }
  for (std::size_t k = 0; a != nullptr && k < a->size(); ++k) {
    const toml::node& e = (*a)[k];
    const auto v = e.value<double>();
    if (!e.is_number() || !v || !std::isfinite(*v)) {
      rd.fail(e, "sequence.positions_deg", "each position must be a finite number of degrees");
    }
    s.positions_deg.push_back(*v);
  }
  const std::string order = t.contains("order") ? rd.string(t, "order", "sequence") : "forward";
  if (order == "forward") {
    s.order = Order::forward;
  } else if (order == "reverse") {
    s.order = Order::reverse;
  } else if (order == "both") {
    s.order = Order::both;
  } else {
    rd.fail(*t.get("order"), "sequence.order", "order must be forward, reverse or both");
  }
  if (t.contains("mounting")) {
    const auto m = model::parse_mounting(rd.string(t, "mounting", "sequence"));
    if (!m) rd.fail(*t.get("mounting"), "sequence.mounting", "mounting must be \"oa\" or \"pa\"");
    s.mounting = *m;
  }
  if (t.contains("settle_s")) {
    s.settle_s = rd.quantity(t, "settle_s", "sequence", "s");
    if (s.settle_s < 0.0)
      rd.fail(*t.get("settle_s"), "sequence.settle_s", "'settle_s' must be >= 0");
  }
  auto whole = [&](std::string_view key, int lo, int hi) {
    const double v = rd.number(t, key, "sequence");
    if (v != std::floor(v) || v < lo || v > hi) {
      rd.fail(*t.get(key), "sequence." + std::string(key),
              std::string(key) + " must be a whole number in " + std::to_string(lo) + ".." +
                  std::to_string(hi));
    }
    return static_cast<int>(v);
  };
  s.samples = whole("samples", 1, 50000);
  s.runs = whole("runs", 1, 100000);
  if (const toml::node* tn = t.get("temperatures_C")) {
    const toml::array* ta = tn->as_array();
    if (ta == nullptr || ta->empty()) {
      rd.fail(*tn, "sequence.temperatures_C", "temperatures_C must be a list of set points, degC");
    }
    for (const toml::node& e : *ta) {
      const auto v = e.value<double>();
      if (!e.is_number() || !v || !(*v > -100.0 && *v < 300.0)) {
        rd.fail(e, "sequence.temperatures_C",
                "each set point must be a number in (-100, 300) degC");
      }
      s.temperatures_C.push_back(*v);
    }
  }
  read_test_tables(rd, root, s);
  check_size(rd, t, s);
  return s;
}

Sequence read_sequence(const std::string& plan_path) {
  detail::TomlReader rd(plan_path);
  return parse_sequence(file::read_text(plan_path), plan_path);
}

double record_interval_s(const Sequence& s) {
  if (s.warm_up) return s.warm_up->interval_s;
  if (s.bias_stability) return s.bias_stability->interval_s;
  return 0.0;
}

std::vector<ThresholdPoint> threshold_points(const Sequence::Threshold& t) {
  std::vector<ThresholdPoint> out;
  auto angle_deg = [](double input_g) { return std::asin(input_g) * 180.0 / std::numbers::pi; };
  for (std::size_t i = 0; i < t.inputs_g.size(); ++i) {
    for (std::size_t k = 0; k < t.steps_g.size(); ++k) {
      const double base = angle_deg(t.inputs_g[i]);
      const double stepped = angle_deg(t.inputs_g[i] + t.steps_g[k]);
      for (int c = 0; c < t.cycles; ++c) {
        out.push_back({i, k, false, base});
        out.push_back({i, k, true, stepped});
      }
      out.push_back({i, k, false, base});
    }
  }
  return out;
}

namespace {

// One run's angles and, for a record, when each reading is due.
void add_run(const Sequence& s, std::vector<Step>& out, long repeat, std::optional<double> set_C) {
  auto add = [&](double angle, model::Direction direction, std::optional<double> due = {}) {
    out.push_back({static_cast<long>(out.size()), repeat, angle, direction, set_C, due});
  };
  if (is_record(s)) {
    const double interval = record_interval_s(s);
    const double duration = s.warm_up ? s.warm_up->duration_s : s.bias_stability->duration_s;
    // A warm-up's record holds its first reading at the turn-on and its last at duration_s;
    // a stability record duration_s / interval_s readings.
    const long n = static_cast<long>(std::floor(duration / interval + 1e-9)) + (s.warm_up ? 1 : 0);
    for (long k = 0; k < n; ++k) add(s.positions_deg[0], model::Direction::forward, k * interval);
    return;
  }
  if (s.threshold) {
    for (const ThresholdPoint& p : threshold_points(*s.threshold))
      add(p.angle_deg, model::Direction::forward);
    return;
  }
  if (s.order != Order::reverse) {
    for (double a : s.positions_deg) add(a, model::Direction::forward);
  }
  if (s.order != Order::forward) {
    for (auto it = s.positions_deg.rbegin(); it != s.positions_deg.rend(); ++it)
      add(*it, model::Direction::reverse);
  }
}

}  // namespace

std::vector<Step> expand(const Sequence& s) {
  std::vector<Step> out;
  std::vector<std::optional<double>> set_points(s.temperatures_C.begin(), s.temperatures_C.end());
  if (set_points.empty()) set_points.push_back(std::nullopt);
  long repeat = 0;
  for (const auto& set_C : set_points) {
    for (int r = 1; r <= s.runs; ++r) add_run(s, out, ++repeat, set_C);
  }
  return out;
}

}  // namespace accelcal::calibration
