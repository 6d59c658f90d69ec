#include "accelcal/station/progress_text.hpp"

#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <ostream>

namespace accelcal::station {

std::string clock_text(double s) {
  const long t = static_cast<long>(s + 0.5);
  return fmt::format("{}:{:02d}:{:02d}", t / 3600, (t / 60) % 60, t % 60);
}

std::string step_text(const Progress& p) {
  return fmt::format("step {}/{}  run {}  {:g} deg  elapsed {}  ETA {}", p.done, p.total, p.repeat,
                     p.angle_deg, clock_text(p.elapsed_s), clock_text(p.eta_s));
}

std::string soak_text(const SoakProgress& s) {
  return fmt::format(
      "soaking at {:g} °C: chamber {:.2f} °C ({:+.2f} °C), {}", s.set_C, s.temperature_C,
      s.distance_C,
      s.held_s > 0.0
          ? fmt::format("{} of {} held, {} left", clock_text(s.held_s), clock_text(s.soak_s),
                        clock_text(s.soak_s - s.held_s))
          : fmt::format("not yet within tolerance, then {} to hold", clock_text(s.soak_s)));
}

namespace {

void bar_progress(SequencerHooks& hooks, std::ostream& out) {
  hooks.progress = [&out](const Progress& p) {
    out << "\r  " << step_text(p) << "   " << std::flush;
  };
  hooks.soak = [&out,
                last = std::chrono::steady_clock::time_point{}](const SoakProgress& s) mutable {
    const auto now = std::chrono::steady_clock::now();
    if (now - last < std::chrono::milliseconds(200)) return;
    last = now;
    out << "\r  " << soak_text(s) << "   " << std::flush;
  };
}

void line_progress(SequencerHooks& hooks, std::ostream& out) {
  hooks.progress = [&out](const Progress& p) { out << step_text(p) << std::endl; };
  hooks.soak = [&out, minute = -1.0, set = 0.0](const SoakProgress& s) mutable {
    if (s.set_C != set) minute = -1.0, set = s.set_C;
    const double m = std::floor(s.elapsed_s / 60.0);
    if (m <= minute) return;
    minute = m;
    out << soak_text(s) << std::endl;
  };
}

}  // namespace

void show_progress(SequencerHooks& hooks, ProgressStyle style, std::ostream& out) {
  if (style == ProgressStyle::bar) bar_progress(hooks, out);
  if (style == ProgressStyle::lines) line_progress(hooks, out);
}

}  // namespace accelcal::station
