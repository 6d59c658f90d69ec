// libFuzzer target: every SCPI reply parser on arbitrary replies, and the replies a head or a
// sensor sends matched against the station file's patterns (a reply of any length, as a
// broken or hostile instrument may send), through the drivers themselves.
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "accelcal/core/text.hpp"
#include "accelcal/instruments/instrument_error.hpp"
#include "accelcal/instruments/positioner.hpp"
#include "accelcal/instruments/scpi.hpp"
#include "accelcal/instruments/scpi_client.hpp"
#include "accelcal/instruments/sensors.hpp"
#include "accelcal/instruments/transport.hpp"

namespace {

// A link whose every reply is the fuzzer's input.
class ReplyLink final : public accelcal::instruments::Transport {
 public:
  explicit ReplyLink(std::string reply) : reply_(std::move(reply)) {}
  void write_line(std::string_view) override {}
  std::string read_line(std::chrono::milliseconds) override { return reply_; }
  void reconnect() override {}
  std::string name() const override { return "fuzz link"; }

 private:
  std::string reply_;
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view reply(reinterpret_cast<const char*>(data), size);
  namespace in = accelcal::instruments;
  try {
    (void)in::parse_scpi_readings(reply, "fuzz");
  } catch (const in::InstrumentError&) {
  }
  try {
    (void)in::parse_scpi_error(reply, "fuzz");
  } catch (const in::InstrumentError&) {
  }
  try {
    (void)in::parse_identification(reply, "fuzz");
  } catch (const in::InstrumentError&) {
  }
  if (!accelcal::text::is_valid_utf8(accelcal::text::printable(reply))) __builtin_trap();
  ReplyLink link{std::string(reply)};
  in::ScpiClient client(link, "fuzz", {std::chrono::milliseconds(10), 0});
  in::AsciiPositioner head(client, {});
  try {
    (void)head.position_deg();
  } catch (const accelcal::Error&) {
  }
  try {
    (void)head.settled();
  } catch (const accelcal::Error&) {
  }
  in::ValueQuery q;
  q.query = "TEMP?";
  q.reply = "([-+0-9.eE]+)";
  in::QueriedValue sensor(client, q);
  try {
    (void)sensor.read();
  } catch (const accelcal::Error&) {
  }
  return 0;
}
