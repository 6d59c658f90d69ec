#include "accelcal/live/eta.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>

namespace accelcal::live {

namespace {

using calibration::Step;

double seconds_between(utc::Instant a, utc::Instant b) {
  return std::chrono::duration<double>(b - a).count();
}

std::optional<utc::Instant> instant(const std::string& text) {
  return utc::parse(text);
}

// Soaks still ahead of step `done`: each set point the steps from `done` on begin.
int soaks_ahead(const std::vector<Step>& steps, std::size_t done) {
  int n = 0;
  for (std::size_t k = done; k < steps.size(); ++k) {
    n += steps[k].set_C && (k == 0 || steps[k - 1].set_C != steps[k].set_C);
  }
  return n;
}

}  // namespace

std::vector<TimedSoak> soaks_of(const std::vector<store::Event>& events) {
  std::vector<TimedSoak> soaks;
  for (const auto& e : events) {
    if (e.kind != "chamber") continue;
    const auto t = instant(e.time_utc);
    if (!t) continue;
    if (e.message.rfind("set point", 0) == 0) soaks.push_back({*t, std::nullopt});
    if (e.message.rfind("soaked at", 0) == 0 && !soaks.empty() && !soaks.back().end) {
      soaks.back().end = *t;
    }
  }
  return soaks;
}

PaceStart pace_start(utc::Instant started, const std::vector<store::Event>& events) {
  PaceStart p{started, 0};
  for (const auto& e : events) {
    long step = 0;
    const auto t = instant(e.time_utc);
    if (e.kind == "resumed" && t && std::sscanf(e.message.c_str(), "from step %ld", &step) == 1) {
      p = {*t, step - 1};
    }
  }
  return p;
}

std::optional<double> remaining_s(const std::vector<Step>& steps, long done, const PaceStart& from,
                                  const std::vector<TimedSoak>& soaks, utc::Instant now) {
  const long steps_since = done - from.steps_done;
  if (steps_since <= 0 || done >= static_cast<long>(steps.size())) {
    return done >= static_cast<long>(steps.size()) ? std::optional<double>(0.0) : std::nullopt;
  }
  double soak_s_since = 0.0, soaks_done_s = 0.0;
  int soaks_done = 0;
  std::optional<double> open_s;
  for (const auto& s : soaks) {
    const double length = seconds_between(s.start, s.end.value_or(now));
    if (s.start >= from.at) soak_s_since += length;
    if (s.end) {
      soaks_done_s += length;
      ++soaks_done;
    } else {
      open_s = length;
    }
  }
  const double per_step = (seconds_between(from.at, now) - soak_s_since) / steps_since;
  double eta = std::max(0.0, per_step) * static_cast<double>(steps.size() - done);
  int ahead = soaks_ahead(steps, static_cast<std::size_t>(done));
  if (ahead == 0) return eta;
  if (soaks_done == 0) return std::nullopt;
  const double per_soak = soaks_done_s / soaks_done;
  if (open_s) {
    eta += std::max(0.0, per_soak - *open_s);
    --ahead;
  }
  return eta + per_soak * ahead;
}

}  // namespace accelcal::live
