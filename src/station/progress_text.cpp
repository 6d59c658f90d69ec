#include "accelcal/station/progress_text.hpp"

#include <fmt/format.h>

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

}  // namespace accelcal::station
