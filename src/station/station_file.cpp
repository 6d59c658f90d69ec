#include "accelcal/station/station_file.hpp"

#include "accelcal/model/coefficient.hpp"

#include "accelcal/core/file.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "accelcal/core/units.hpp"
#include "accelcal/core/utc.hpp"
#include "gravity_table.hpp"
#include "simulator_table.hpp"
#include "toml_reader.hpp"
#include "toml_values.hpp"

namespace accelcal::station {

namespace {

using detail::TomlReader;
using detail::whole;

std::string text_of(const std::string& path) {
  return file::read_text(path);
}

// The keys of a table that describes a link, followed by the table's own.
std::vector<std::string_view> link_keys_and(std::initializer_list<std::string_view> own) {
  std::vector<std::string_view> keys{"tcp",           "serial",     "baud",
                                     "data_bits",     "parity",     "stop_bits",
                                     "hardware_flow", "timeout_ms", "retries"};
  keys.insert(keys.end(), own);
  return keys;
}

LinkSpec read_link(const TomlReader& rd, const toml::table& t, const std::string& path) {
  LinkSpec l;
  if (t.contains("tcp") == t.contains("serial")) {
    rd.fail_table(t, path,
                  "[" + path +
                      "] needs exactly one of tcp = \"host:port\" or serial = "
                      "\"/dev/ttyS0\"");
  }
  if (t.contains("tcp")) {
    const std::string a = rd.string(t, "tcp", path);
    const auto colon = a.rfind(':');
    instruments::TcpOptions o;
    int port = 0;
    try {
      if (colon == std::string::npos || colon == 0) throw std::invalid_argument("");
      std::size_t used = 0;
      port = std::stoi(a.substr(colon + 1), &used);
      if (used != a.size() - colon - 1) throw std::invalid_argument("");
    } catch (const std::exception&) {
      rd.fail(*t.get("tcp"), path + ".tcp", "tcp must be \"host:port\", e.g. \"127.0.0.1:5025\"");
    }
    o.host = a.substr(0, colon);
    o.port = port;
    try {
      o.validate();
    } catch (const Error& e) {
      rd.fail(*t.get("tcp"), path + ".tcp", e.message());
    }
    l.tcp = o;
  } else {
    instruments::SerialOptions o;
    o.device = rd.string(t, "serial", path);
    if (t.contains("baud")) o.baud = whole(rd, t, "baud", path, 300, 4000000);
    if (t.contains("data_bits")) o.data_bits = whole(rd, t, "data_bits", path, 5, 8);
    if (t.contains("stop_bits")) o.stop_bits = whole(rd, t, "stop_bits", path, 1, 2);
    if (t.contains("parity")) {
      const std::string p = rd.string(t, "parity", path);
      o.parity = p.size() == 1 ? p[0] : '?';
    }
    if (t.contains("hardware_flow")) {
      const auto b = t.get("hardware_flow")->value<bool>();
      if (!b) rd.fail(*t.get("hardware_flow"), path + ".hardware_flow", "must be true or false");
      o.hardware_flow = *b;
    }
    try {
      o.validate();
    } catch (const Error& e) {
      rd.fail(*t.get("serial"), path + ".serial", e.message());
    }
    l.serial = o;
  }
  if (t.contains("timeout_ms")) {
    l.link.timeout = std::chrono::milliseconds(whole(rd, t, "timeout_ms", path, 1, 3600000));
  }
  if (t.contains("retries")) l.link.retries = whole(rd, t, "retries", path, 0, 20);
  return l;
}

}  // namespace

StationFile parse_station_file(const std::string& text, const std::string& file) {
  TomlReader rd(file);
  const toml::table root = rd.parse(text);
  rd.allow_only(root, "the station file",
                {"title", "site", "dmm", "positioner", "level", "thermometer", "chamber", "supply",
                 "simulator"});
  StationFile s;
  s.file = file;
  s.text = text;
  s.title = rd.optional_string(root, "title", "");
  if (const toml::node* site = root.get("site")) {
    s.site_gravity = read_gravity_table(rd, rd.table(*site, "site"), "site");
  }

  const toml::table& d = rd.table(rd.required(root, "dmm", ""), "dmm");
  rd.allow_only(d, "dmm", link_keys_and({"range_V", "nplc", "line_hz"}));
  s.dmm_link = read_link(rd, d, "dmm");
  if (d.contains("range_V")) s.dmm.range_V = rd.positive_quantity(d, "range_V", "dmm", "V");
  if (d.contains("nplc")) s.dmm.nplc = rd.positive(d, "nplc", "dmm");
  if (d.contains("line_hz")) s.dmm.line_hz = rd.positive_quantity(d, "line_hz", "dmm", "Hz");
  try {
    s.dmm.validate();
  } catch (const Error& e) {
    rd.fail_table(d, "dmm", e.message());
  }

  const toml::table& p = rd.table(rd.required(root, "positioner", ""), "positioner");
  rd.allow_only(p, "positioner",
                link_keys_and({"move_command", "angle_decimals", "move_reply", "position_query",
                               "position_reply", "settled_query", "settled_reply", "busy_reply",
                               "error_reply", "settle_timeout_s", "poll_interval_s",
                               "position_tolerance_deg", "move_retries"}));
  s.head_link = read_link(rd, p, "positioner");
  for (auto [key, field] : {std::pair{"move_command", &s.head.move_command},
                            std::pair{"move_reply", &s.head.move_reply},
                            std::pair{"position_query", &s.head.position_query},
                            std::pair{"position_reply", &s.head.position_reply},
                            std::pair{"settled_query", &s.head.settled_query},
                            std::pair{"settled_reply", &s.head.settled_reply},
                            std::pair{"busy_reply", &s.head.busy_reply},
                            std::pair{"error_reply", &s.head.error_reply}}) {
    if (p.contains(key)) *field = rd.string(p, key, "positioner");
  }
  if (p.contains("angle_decimals"))
    s.head.angle_decimals = whole(rd, p, "angle_decimals", "positioner", 0, 9);
  if (p.contains("settle_timeout_s"))
    s.settle_timeout_s = rd.positive(p, "settle_timeout_s", "positioner");
  if (p.contains("poll_interval_s"))
    s.poll_interval_s = rd.positive(p, "poll_interval_s", "positioner");
  // Ten counts of the last commanded decimal, never coarser than 0.01 deg (a head commanded in
  // whole degrees is still meant to be at the plan's angle).
  s.position_tolerance_deg = std::min(10.0 * std::pow(10.0, -s.head.angle_decimals), 0.01);
  if (p.contains("position_tolerance_deg")) {
    s.position_tolerance_deg = rd.positive(p, "position_tolerance_deg", "positioner");
    if (s.position_tolerance_deg >= 1.0) {
      rd.fail(*p.get("position_tolerance_deg"), "positioner.position_tolerance_deg",
              "position_tolerance_deg must be below 1 deg (a tumble position is meant to the "
              "head's resolution)");
    }
  }
  if (p.contains("move_retries"))
    s.move_retries = whole(rd, p, "move_retries", "positioner", 0, 10);
  try {
    s.head.validate();
  } catch (const Error& e) {
    rd.fail_table(p, "positioner", e.message());
  }

  auto value_query = [&](const toml::table& t, const std::string& path, const char* default_query) {
    instruments::ValueQuery q;
    q.query = t.contains("query") ? rd.string(t, "query", path) : default_query;
    if (t.contains("reply")) q.reply = rd.string(t, "reply", path);
    if (t.contains("scale")) q.scale = rd.number(t, "scale", path);
    try {
      q.validate(path);
    } catch (const Error& e) {
      rd.fail_table(t, path, e.message());
    }
    return q;
  };
  if (const toml::node* ln = root.get("level")) {
    const toml::table& l = rd.table(*ln, "level");
    rd.allow_only(l, "level", link_keys_and({"query", "reply", "scale"}));
    s.level = LevelSpec{read_link(rd, l, "level"), value_query(l, "level", "TILT?")};
  }
  if (const toml::node* tn = root.get("thermometer")) {
    const toml::table& t = rd.table(*tn, "thermometer");
    rd.allow_only(t, "thermometer", link_keys_and({"query", "reply", "scale"}));
    s.thermometer =
        LevelSpec{read_link(rd, t, "thermometer"), value_query(t, "thermometer", "TEMP?")};
  }
  if (const toml::node* cn = root.get("chamber")) {
    const toml::table& c = rd.table(*cn, "chamber");
    rd.allow_only(c, "chamber",
                  link_keys_and({"query", "reply", "scale", "set_command", "soak_tolerance_C",
                                 "soak_s", "soak_timeout_s"}));
    ChamberSpec ch;
    ch.link = read_link(rd, c, "chamber");
    ch.temperature = value_query(c, "chamber", "TEMP?");
    if (c.contains("set_command")) ch.set_command = rd.string(c, "set_command", "chamber");
    if (ch.set_command.find("{value}") == std::string::npos) {
      rd.fail(*c.get("set_command"), "chamber.set_command", "set_command must contain {value}");
    }
    if (c.contains("soak_tolerance_C"))
      ch.soak_tolerance_C = rd.positive(c, "soak_tolerance_C", "chamber");
    if (c.contains("soak_s")) ch.soak_s = rd.non_negative(c, "soak_s", "chamber");
    if (c.contains("soak_timeout_s"))
      ch.soak_timeout_s = rd.positive(c, "soak_timeout_s", "chamber");
    s.chamber = ch;
  }
  if (const toml::node* pn = root.get("supply")) {
    const toml::table& ps = rd.table(*pn, "supply");
    rd.allow_only(ps, "supply",
                  link_keys_and({"output", "voltage_V", "current_limit_A", "stabilise_s"}));
    SupplySpec sp;
    sp.link = read_link(rd, ps, "supply");
    if (ps.contains("output")) sp.settings.output = rd.string(ps, "output", "supply");
    if (auto v = rd.optional_number(ps, "voltage_V", "supply")) sp.settings.voltage_V = *v;
    if (ps.contains("current_limit_A")) {
      sp.settings.current_limit_A = rd.positive(ps, "current_limit_A", "supply");
    }
    if (ps.contains("stabilise_s")) sp.stabilise_s = rd.non_negative(ps, "stabilise_s", "supply");
    try {
      sp.settings.validate();
    } catch (const Error& e) {
      rd.fail_table(ps, "supply", e.message());
    }
    s.supply = sp;
  }
  if (const toml::node* sim = root.get("simulator")) {
    // The station reads the table's clock and port; the rest is the simulator's
    // (simulator::parse_station_sim, which sim-server calls).
    const detail::SimulatorClockKeys k =
        detail::read_simulator_clock_keys(rd, rd.table(*sim, "simulator"));
    s.simulated = true;
    s.commanded_clock = k.commanded;
    s.simulator_port = k.port;
    s.clock_scale = k.time_scale;
    s.clock_start_utc = k.start_utc;
  }
  return s;
}

StationFile read_station_file(const std::string& path) {
  return parse_station_file(text_of(path), path);
}

std::unique_ptr<instruments::Transport> open_link(const LinkSpec& spec,
                                                  std::size_t max_reply_bytes) {
  if (spec.tcp) {
    instruments::TcpOptions o = *spec.tcp;
    o.max_line_bytes = max_reply_bytes;
    return instruments::open_tcp(o);
  }
  instruments::SerialOptions o = *spec.serial;
  o.max_line_bytes = max_reply_bytes;
  return instruments::open_serial(o);
}

namespace {

std::string link_address(const LinkSpec& l) {
  if (l.tcp) return "tcp " + l.tcp->host + ":" + std::to_string(l.tcp->port);
  return "serial " + l.serial->device;
}

}  // namespace

std::string station_key(const StationFile& s) {
  return "dmm " + link_address(s.dmm_link) + ", head " + link_address(s.head_link);
}

std::size_t dmm_reply_bytes(int samples) {
  constexpr std::size_t kPerReading = 24;  // 16 characters and a comma, with room to spare
  return std::max(instruments::kMaxReplyBytes,
                  static_cast<std::size_t>(std::max(samples, 1)) * kPerReading);
}

}  // namespace accelcal::station
