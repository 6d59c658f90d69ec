#include "timeline.hpp"

#include <algorithm>
#include <thread>

namespace accelcal::station {

using Clock = std::chrono::steady_clock;

Timeline::Timeline(const StationFile& station, instruments::SimulatedClock* clock,
                   const SequencerHooks& hooks)
    : scale_(station.clock_scale), clock_(clock), hooks_(hooks), start_(Clock::now()) {}

double Timeline::host_s() const {
  return std::chrono::duration<double>(Clock::now() - start_).count() * scale_;
}

double Timeline::now_s() {
  return clock_ != nullptr ? clock_->now_s() : host_s();
}

bool Timeline::stopping() const {
  return hooks_.stop != nullptr && hooks_.stop->load();
}

double Timeline::sleep_s(double station_s) {
  const auto begin = Clock::now();
  const auto until = begin + std::chrono::duration<double>(station_s / scale_);
  while (Clock::now() < until && !stopping()) {
    if (hooks_.heartbeat) hooks_.heartbeat();
    std::this_thread::sleep_for(std::min<Clock::duration>(
        std::chrono::milliseconds(20),
        std::chrono::duration_cast<Clock::duration>(until - Clock::now())));
  }
  // The whole wait, not the host's measure of it; a stop cuts it where it came.
  if (!stopping()) return station_s;
  return std::min(station_s, std::chrono::duration<double>(Clock::now() - begin).count() * scale_);
}

void Timeline::wait_s(double station_s) {
  if (!(station_s > 0.0)) return;
  if (clock_ == nullptr) {
    sleep_s(station_s);
    return;
  }
  const double from_s = clock_->now_s();
  clock_->move_to_s(from_s + sleep_s(station_s));
}

void Timeline::wait_until_s(double t_s) {
  const double from_s = now_s();
  if (!(t_s > from_s)) return;
  const double slept_s = sleep_s(t_s - from_s);
  if (clock_ != nullptr) clock_->move_to_s(stopping() ? from_s + slept_s : t_s);
}

}  // namespace accelcal::station
