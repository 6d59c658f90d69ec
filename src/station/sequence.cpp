#include "accelcal/station/sequence.hpp"

#include "accelcal/core/file.hpp"
#include "accelcal/model/static_model.hpp"

#include <cmath>

#include "toml_reader.hpp"

namespace accelcal::station {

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
  s.unit = rd.string(t, "unit", "sequence");
  if (s.unit.empty()) rd.fail(*t.get("unit"), "sequence.unit", "the unit must not be empty");
  const toml::node& pos = rd.required(t, "positions_deg", "sequence");
  const toml::array* a = pos.as_array();
  if (a == nullptr || a->empty()) {
    rd.fail(pos, "sequence.positions_deg", "positions_deg must be a list of angles in degrees");
  }
  for (const toml::node& e : *a) {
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
    s.mounting = rd.string(t, "mounting", "sequence");
    if (!model::parse_mounting(s.mounting)) {
      rd.fail(*t.get("mounting"), "sequence.mounting", "mounting must be \"oa\" or \"pa\"");
    }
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
  if (const toml::node* on = root.get("turn_on")) {
    const toml::table& to = rd.table(*on, "turn_on");
    rd.allow_only(to, "turn_on", {"cool_down_s", "stabilise_s"});
    Sequence::TurnOn turn_on;
    for (const auto& [key, into] :
         {std::pair<const char*, double*>{"cool_down_s", &turn_on.cool_down_s},
          {"stabilise_s", &turn_on.stabilise_s}}) {
      if (!to.contains(key)) continue;
      *into = rd.quantity(to, key, "turn_on", "s");
      if (!(*into >= 0.0)) {
        rd.fail(*to.get(key), std::string("turn_on.") + key, std::string(key) + " must be >= 0");
      }
    }
    s.turn_on = turn_on;
  }
  return s;
}

Sequence read_sequence(const std::string& plan_path) {
  detail::TomlReader rd(plan_path);
  return parse_sequence(file::read_text(plan_path), plan_path);
}

std::vector<Step> expand(const Sequence& s) {
  std::vector<Step> out;
  std::vector<std::optional<double>> set_points(s.temperatures_C.begin(), s.temperatures_C.end());
  if (set_points.empty()) set_points.push_back(std::nullopt);
  long repeat = 0;
  for (const auto& set_C : set_points) {
    for (int r = 1; r <= s.runs; ++r) {
      ++repeat;
      auto add = [&](double angle, const char* direction) {
        out.push_back({static_cast<long>(out.size()), repeat, angle, direction, set_C});
      };
      if (s.order != Order::reverse) {
        for (double a : s.positions_deg) add(a, "forward");
      }
      if (s.order != Order::forward) {
        for (auto it = s.positions_deg.rbegin(); it != s.positions_deg.rend(); ++it)
          add(*it, "reverse");
      }
    }
  }
  return out;
}

}  // namespace accelcal::station
