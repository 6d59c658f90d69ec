#include "accelcal/station/station_file.hpp"

#include "accelcal/model/coefficient.hpp"

#include "accelcal/core/file.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "accelcal/core/units.hpp"
#include "accelcal/core/utc.hpp"
#include "gravity_table.hpp"
#include "toml_reader.hpp"

namespace accelcal::station {

namespace {

using detail::TomlReader;

std::string text_of(const std::string& path) {
  return file::read_text(path);
}

int whole(const TomlReader& rd, const toml::table& t, std::string_view key, const std::string& path,
          int lo, int hi) {
  const double v = rd.number(t, key, path);
  if (v != std::floor(v) || v < lo || v > hi) {
    rd.fail(*t.get(key), path + "." + std::string(key),
            std::string(key) + " must be a whole number in " + std::to_string(lo) + ".." +
                std::to_string(hi));
  }
  return static_cast<int>(v);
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

// A date or a date and time (TOML's, or a string in ISO 8601), UTC.
utc::Instant date_key(const TomlReader& rd, const toml::table& t, std::string_view key,
                      const std::string& path) {
  const toml::node& n = rd.required(t, key, path);
  std::string text;
  if (const auto d = n.value<toml::date>()) {
    text = fmt::format("{:04d}-{:02d}-{:02d}", d->year, d->month, d->day);
  } else if (const auto dt = n.value<toml::date_time>()) {
    if (!dt->offset) {
      rd.fail(n, path + "." + std::string(key),
              "a date and time needs its offset from UTC (Z for UTC itself): no local times");
    }
    const int off = dt->offset->minutes;
    text =
        fmt::format("{:04d}-{:02d}-{:02d}T{:02d}:{:02d}:{:02d}{}{:02d}:{:02d}", dt->date.year,
                    dt->date.month, dt->date.day, dt->time.hour, dt->time.minute, dt->time.second,
                    off < 0 ? '-' : '+', std::abs(off) / 60, std::abs(off) % 60);
  } else if (const auto s = n.value<std::string>()) {
    text = *s;
  }
  const auto instant = utc::parse(text);
  if (!instant) {
    rd.fail(n, path + "." + std::string(key),
            "'" + std::string(key) +
                "' must be a date such as 2024-03-01 or 2024-03-01T09:00:00Z (" + utc::kRangeText +
                ")");
  }
  return *instant;
}

// [simulator.unit] aging: drift and random walk from reference_date to the station's date.
void age_unit(const TomlReader& rd, const toml::table& u, const std::string& up,
              simulator::StationSimOptions& o) {
  simulator::AgingSim a;
  bool ages = false;
  auto rate = [&](std::string_view key, double& into, double scale) {
    if (auto v = rd.optional_number(u, key, up)) {
      into = *v * scale;
      ages = true;
    }
  };
  rate("k1_drift_ppm_per_year", a.k1_ppm_per_year, 1.0);
  rate("k0_drift_ug_per_year", a.k0_g_per_year, 1e-6);
  rate("k1_walk_ppm_per_sqrt_year", a.k1_walk_ppm_per_sqrt_year, 1.0);
  rate("k0_walk_ug_per_sqrt_year", a.k0_walk_g_per_sqrt_year, 1e-6);
  if (u.contains("aging_seed")) {
    a.seed = static_cast<std::uint64_t>(whole(rd, u, "aging_seed", up, 0, 2147483647));
  }
  if (!u.contains("reference_date")) {
    if (ages) {
      rd.fail_table(u, up + ".reference_date",
                    "a unit that ages needs the date its coefficients hold: reference_date");
    }
    return;
  }
  const utc::Instant reference = date_key(rd, u, "reference_date", up);
  const auto now =
      o.start_utc.empty() ? std::chrono::system_clock::now() : *utc::parse(o.start_utc);
  const double years = utc::years_between(reference, now);
  if (years < 0.0) {
    rd.fail(*u.get("reference_date"), up + ".reference_date",
            "the reference date lies after the station's date: a unit ages forward only");
  }
  o.unit = simulator::aged(o.unit, a, years);
}

// The simulated station's gravity: gravity_m_s2, normal gravity at latitude_deg (and
// height_m), or gravity_g (in g_n); else the site's, else g_n.
double simulated_gravity_g(const TomlReader& rd, const toml::table& t,
                           const std::optional<gravity::SiteGravity>& site) {
  const int given = int(t.contains("gravity_m_s2")) + int(t.contains("latitude_deg")) +
                    int(t.contains("gravity_g"));
  if (given > 1) {
    rd.fail_table(t, "simulator",
                  "give the simulated station's gravity one way: gravity_m_s2, latitude_deg "
                  "(with height_m) or gravity_g");
  }
  if (t.contains("height_m") && !t.contains("latitude_deg"))
    rd.fail(*t.get("height_m"), "simulator.height_m", "height_m goes with latitude_deg");
  if (t.contains("gravity_g")) {
    const double g = rd.positive(t, "gravity_g", "simulator");
    check_gravity_range(rd, *t.get("gravity_g"), "simulator.gravity_g",
                        g * constants::standard_gravity_m_per_s2);
    return g;
  }
  if (t.contains("gravity_m_s2")) {
    const double v = acceleration_m_s2(rd, t, "gravity_m_s2", "simulator");
    check_gravity_range(rd, *t.get("gravity_m_s2"), "simulator.gravity_m_s2", v);
    return v / constants::standard_gravity_m_per_s2;
  }
  if (t.contains("latitude_deg")) {
    gravity::ComputedSpec spec;
    spec.latitude_deg = rd.number(t, "latitude_deg", "simulator");
    if (t.contains("height_m")) spec.height_m = rd.quantity(t, "height_m", "simulator", "m");
    try {
      return gravity::computed(spec).value_g();
    } catch (const Error& e) {
      rd.fail(*t.get("latitude_deg"), "simulator.latitude_deg", e.message());
    }
  }
  return site ? site->value_g() : 1.0;
}

simulator::StationSimOptions read_simulator(const TomlReader& rd, const toml::table& t,
                                            const std::optional<gravity::SiteGravity>& site) {
  rd.allow_only(t, "simulator",
                {"port", "time_scale", "seed", "resistance_ohm", "gravity_g", "gravity_m_s2",
                 "latitude_deg", "height_m", "level_angle_urad", "chamber_C",
                 "chamber_time_constant_s", "unit", "head", "dmm", "date", "clock"});
  simulator::StationSimOptions o;
  if (t.contains("clock")) {
    const std::string c = rd.string(t, "clock", "simulator");
    if (c != "wall" && c != "commands") {
      rd.fail(*t.get("clock"), "simulator.clock",
              "'" + c +
                  "' is not a clock: \"commands\" (moved by the run's commands, "
                  "reproducible) or \"wall\" (with the wall clock at time_scale)");
    }
    o.manual_clock = c == "commands";
  }
  if (t.contains("date")) o.start_utc = utc::format(date_key(rd, t, "date", "simulator"));
  if (t.contains("time_scale")) o.time_scale = rd.positive(t, "time_scale", "simulator");
  if (t.contains("seed"))
    o.seed = static_cast<std::uint64_t>(whole(rd, t, "seed", "simulator", 0, 2147483647));
  if (t.contains("resistance_ohm"))
    o.resistance_ohm = rd.positive(t, "resistance_ohm", "simulator");
  o.gravity_g = simulated_gravity_g(rd, t, site);
  if (auto v = rd.optional_number(t, "level_angle_urad", "simulator"))
    o.level_angle_rad = *v * 1e-6;
  if (auto v = rd.optional_number(t, "chamber_C", "simulator")) o.chamber_start_C = *v;
  if (t.contains("chamber_time_constant_s")) {
    o.chamber_time_constant_s = rd.positive(t, "chamber_time_constant_s", "simulator");
  }
  const std::string up = "simulator.unit";
  const toml::table& u = rd.table(rd.required(t, "unit", "simulator"), up);
  rd.allow_only(u, up,
                {"mounting",
                 "k1_mA_per_g",
                 "k0_ug",
                 "k2_ug_per_g2",
                 "k3_ug_per_g3",
                 "kip_ug_per_g2",
                 "kio_ug_per_g2",
                 "kpp_ug_per_g2",
                 "koo_ug_per_g2",
                 "delta_o_urad",
                 "delta_p_urad",
                 "white_noise_ug",
                 "bias_instability_ug",
                 "random_walk_ug_per_sqrt_s",
                 "k0_tc_ug_per_C",
                 "k1_tc_ppm_per_C",
                 "reference_C",
                 "supply_current_mA",
                 "turn_on_k0_sigma_ug",
                 "turn_on_k1_sigma_ppm",
                 "warm_up_amplitude_ug",
                 "warm_up_time_constant_s",
                 "dead_band_ug",
                 "reference_date",
                 "k1_drift_ppm_per_year",
                 "k0_drift_ug_per_year",
                 "k1_walk_ppm_per_sqrt_year",
                 "k0_walk_ug_per_sqrt_year",
                 "aging_seed"});
  // The coefficients by their registry keys, each in its reported unit (k1_mA_per_g, k0_ug, ...).
  auto& c = o.unit.coefficients;
  for (const auto& info : model::coefficients()) {
    if (info.id == model::Coefficient::k1) {
      c.k1_A_per_g = rd.positive(u, info.key, up) / info.from_si;
    } else if (auto v = rd.optional_number(u, info.key, up)) {
      model::value_of(c, info.id) = *v / info.from_si;
    }
  }
  auto micro = [&](std::string_view key, double& into) {
    if (auto v = rd.optional_number(u, key, up)) into = *v * 1e-6;
  };
  micro("white_noise_ug", o.unit.white_noise_g);
  micro("bias_instability_ug", o.unit.bias_instability_g);
  micro("random_walk_ug_per_sqrt_s", o.unit.random_walk_g_per_sqrt_s);
  micro("k0_tc_ug_per_C", o.unit.k0_tc_g_per_C);
  if (u.contains("turn_on_k0_sigma_ug")) {
    o.unit.turn_on_k0_sigma_g = rd.non_negative(u, "turn_on_k0_sigma_ug", up) * 1e-6;
  }
  if (u.contains("turn_on_k1_sigma_ppm")) {
    o.unit.turn_on_k1_sigma_ppm = rd.non_negative(u, "turn_on_k1_sigma_ppm", up);
  }
  micro("warm_up_amplitude_ug", o.unit.warm_up_amplitude_g);
  if (u.contains("warm_up_time_constant_s")) {
    o.unit.warm_up_time_constant_s = rd.positive(u, "warm_up_time_constant_s", up);
  }
  if (u.contains("dead_band_ug"))
    o.unit.dead_band_g = rd.non_negative(u, "dead_band_ug", up) * 1e-6;
  if (auto v = rd.optional_number(u, "k1_tc_ppm_per_C", up)) o.unit.k1_tc_ppm_per_C = *v;
  if (auto v = rd.optional_number(u, "reference_C", up)) o.unit.reference_C = *v;
  if (u.contains("supply_current_mA")) {
    o.unit.supply_current_A = rd.non_negative(u, "supply_current_mA", up) * 1e-3;
  }
  age_unit(rd, u, up, o);
  if (u.contains("mounting")) {
    const auto m = model::parse_mounting(rd.string(u, "mounting", up));
    if (!m) rd.fail(*u.get("mounting"), up + ".mounting", "must be oa or pa");
    o.unit.mounting = *m;
  }
  if (const toml::node* hn = t.get("head")) {
    const std::string hp = "simulator.head";
    const toml::table& h = rd.table(*hn, hp);
    rd.allow_only(h, hp, {"rate_deg_per_s", "settle_s", "overshoot_deg", "angle_error"});
    if (h.contains("rate_deg_per_s")) o.head.rate_deg_per_s = rd.positive(h, "rate_deg_per_s", hp);
    if (h.contains("settle_s")) o.head.settle_s = rd.non_negative(h, "settle_s", hp);
    if (auto v = rd.optional_number(h, "overshoot_deg", hp)) o.head.overshoot_deg = *v;
    if (const toml::node* e = h.get("angle_error")) {
      const toml::array* a = e->as_array();
      if (a == nullptr) rd.fail(*e, hp + ".angle_error", "angle_error must be a list");
      for (const toml::node& k : *a) {
        const toml::array* triple = k.as_array();
        if (triple == nullptr || triple->size() != 3 || !(*triple)[0].is_number() ||
            !(*triple)[1].is_number() || !(*triple)[2].is_number()) {
          rd.fail(k, hp + ".angle_error",
                  "each angle error term is [order, amplitude_arcsec, phase_rad]");
        }
        o.head.angle_error.push_back({static_cast<int>(*(*triple)[0].value<double>()),
                                      *(*triple)[1].value<double>(),
                                      *(*triple)[2].value<double>()});
      }
    }
  }
  if (const toml::node* dn = t.get("dmm")) {
    const std::string dp = "simulator.dmm";
    const toml::table& d = rd.table(*dn, dp);
    rd.allow_only(d, dp,
                  {"identity", "gain_ppm", "offset_uV", "range_errors", "noise_uV_at_1plc",
                   "resolution_digits"});
    if (d.contains("identity")) o.dmm.identity = rd.string(d, "identity", dp);
    if (auto v = rd.optional_number(d, "gain_ppm", dp)) o.dmm.gain_error = *v * 1e-6;
    if (auto v = rd.optional_number(d, "offset_uV", dp)) o.dmm.offset_V = *v * 1e-6;
    if (const toml::node* re = d.get("range_errors")) {
      const toml::array* a = re->as_array();
      if (a == nullptr) rd.fail(*re, dp + ".range_errors", "range_errors must be a list");
      for (const toml::node& k : *a) {
        const toml::array* e = k.as_array();
        if (e == nullptr || e->size() != 3 || !(*e)[0].is_number() || !(*e)[1].is_number() ||
            !(*e)[2].is_number() || !(*(*e)[0].value<double>() > 0.0)) {
          rd.fail(k, dp + ".range_errors", "each entry is [range_V, gain_ppm, offset_uV]");
        }
        o.dmm.range_errors.push_back({*(*e)[0].value<double>(), *(*e)[1].value<double>() * 1e-6,
                                      *(*e)[2].value<double>() * 1e-6});
      }
    }
    if (d.contains("noise_uV_at_1plc")) {
      o.dmm.noise_V_at_1plc = rd.non_negative(d, "noise_uV_at_1plc", dp) * 1e-6;
    }
    if (d.contains("resolution_digits")) {
      o.dmm.resolution_digits = rd.positive(d, "resolution_digits", dp);
    }
  }
  try {
    o.validate();
  } catch (const Error& e) {
    rd.fail_table(t, "simulator", e.message());
  }
  return o;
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
    const toml::table& t = rd.table(*sim, "simulator");
    if (t.contains("port")) s.simulator_port = whole(rd, t, "port", "simulator", 0, 65534);
    s.simulator = read_simulator(rd, t, s.site_gravity);
    s.clock_scale = s.simulator->time_scale;
    s.clock_start_utc = s.simulator->start_utc;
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
