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

void Timeline::wait_s(double station_s) {
  if (!(station_s > 0.0)) return;
  const double from_s = clock_ != nullptr ? clock_->now_s() : 0.0;
  const auto begin = Clock::now();
  const auto until = begin + std::chrono::duration<double>(station_s / scale_);
  while (Clock::now() < until && !stopping()) {
    if (hooks_.heartbeat) hooks_.heartbeat();
    std::this_thread::sleep_for(std::min<Clock::duration>(
        std::chrono::milliseconds(20),
        std::chrono::duration_cast<Clock::duration>(until - Clock::now())));
  }
  if (clock_ == nullptr) return;
  // The whole wait, not the host's measure of it; a stop cuts it where it came.
  const double waited_s =
      stopping() ? std::min(station_s,
                            std::chrono::duration<double>(Clock::now() - begin).count() * scale_)
                 : station_s;
  clock_->move_to_s(from_s + waited_s);
}

}  // namespace accelcal::station
