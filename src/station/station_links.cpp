#include "accelcal/station/station_links.hpp"

namespace accelcal::station {

StationLinks::StationLinks(const StationFile& st, int samples, RetryObserver on_retry)
    : on_retry_(std::move(on_retry)) {
  dmm_client_ = client(st.dmm_link, "DMM", dmm_reply_bytes(samples));
  head_client_ = client(st.head_link, "positioner", instruments::kMaxReplyBytes);
  dmm_.emplace(*dmm_client_);
  head_.emplace(*head_client_, st.head);
  if (st.level) {
    level_client_ = client(st.level->link, "level", instruments::kMaxReplyBytes);
    level_.emplace(instruments::QueriedValue(*level_client_, st.level->tilt));
    env_.level = &*level_;
  }
  if (st.thermometer) {
    thermometer_client_ = client(st.thermometer->link, "thermometer", instruments::kMaxReplyBytes);
    thermometer_.emplace(instruments::QueriedValue(*thermometer_client_, st.thermometer->tilt));
    env_.thermometer = &*thermometer_;
  }
  if (st.chamber) {
    chamber_client_ = client(st.chamber->link, "chamber", instruments::kMaxReplyBytes);
    chamber_.emplace(*chamber_client_, st.chamber->set_command,
                     instruments::QueriedValue(*chamber_client_, st.chamber->temperature));
    env_.chamber = &*chamber_;
  }
  if (st.supply) {
    supply_client_ = client(st.supply->link, "supply", instruments::kMaxReplyBytes);
    supply_.emplace(*supply_client_);
    env_.supply = &*supply_;
  }
  if (st.commanded_clock) {
    clock_client_ = client(st.head_link, "simulated clock", instruments::kMaxReplyBytes);
    clock_.emplace(*clock_client_);
    env_.clock = &*clock_;
  }
}

std::unique_ptr<instruments::ScpiClient> StationLinks::client(const LinkSpec& spec,
                                                              const std::string& name,
                                                              std::size_t max_reply) {
  links_.push_back(open_link(spec, max_reply));
  auto c = std::make_unique<instruments::ScpiClient>(*links_.back(), name, spec.link);
  if (on_retry_) {
    c->on_retry([this, name](const instruments::InstrumentError& e) { on_retry_(name, e); });
  }
  return c;
}

}  // namespace accelcal::station
