#include "accelcal/simulator/station_sim_file.hpp"

#include <chrono>
#include <optional>
#include <string>

#include "accelcal/core/file.hpp"
#include "accelcal/core/gravity.hpp"
#include "accelcal/core/units.hpp"
#include "accelcal/core/utc.hpp"
#include "accelcal/model/coefficient.hpp"
#include "gravity_table.hpp"
#include "simulator_table.hpp"
#include "toml_reader.hpp"
#include "toml_values.hpp"

namespace accelcal::simulator {

namespace {

using detail::date_key;
using detail::read_simulator_clock_keys;
using detail::SimulatorClockKeys;
using detail::TomlReader;
using detail::whole;

// [simulator.unit] aging: drift and random walk from reference_date to the station's date.
void age_unit(const TomlReader& rd, const toml::table& u, const std::string& up,
              StationSimOptions& o) {
  AgingSim a;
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
  o.unit = aged(o.unit, a, years);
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

// [simulator.unit]: the simulated accelerometer's truth, aged to the station's date.
void read_unit(const TomlReader& rd, const toml::table& t, StationSimOptions& o) {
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
}

// [simulator.head]: the dividing head's motion and its angle errors.
void read_head(const TomlReader& rd, const toml::node& hn, HeadSim& head) {
  const std::string hp = "simulator.head";
  const toml::table& h = rd.table(hn, hp);
  rd.allow_only(h, hp, {"rate_deg_per_s", "settle_s", "overshoot_deg", "angle_error"});
  if (h.contains("rate_deg_per_s")) head.rate_deg_per_s = rd.positive(h, "rate_deg_per_s", hp);
  if (h.contains("settle_s")) head.settle_s = rd.non_negative(h, "settle_s", hp);
  if (auto v = rd.optional_number(h, "overshoot_deg", hp)) head.overshoot_deg = *v;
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
      head.angle_error.push_back({static_cast<int>(*(*triple)[0].value<double>()),
                                  *(*triple)[1].value<double>(), *(*triple)[2].value<double>()});
    }
  }
}

// [simulator.dmm]: the simulated DMM's errors, noise and resolution.
void read_dmm(const TomlReader& rd, const toml::node& dn, DmmSim& dmm) {
  const std::string dp = "simulator.dmm";
  const toml::table& d = rd.table(dn, dp);
  rd.allow_only(d, dp,
                {"identity", "gain_ppm", "offset_uV", "range_errors", "noise_uV_at_1plc",
                 "resolution_digits"});
  if (d.contains("identity")) dmm.identity = rd.string(d, "identity", dp);
  if (auto v = rd.optional_number(d, "gain_ppm", dp)) dmm.gain_error = *v * 1e-6;
  if (auto v = rd.optional_number(d, "offset_uV", dp)) dmm.offset_V = *v * 1e-6;
  if (const toml::node* re = d.get("range_errors")) {
    const toml::array* a = re->as_array();
    if (a == nullptr) rd.fail(*re, dp + ".range_errors", "range_errors must be a list");
    for (const toml::node& k : *a) {
      const toml::array* e = k.as_array();
      if (e == nullptr || e->size() != 3 || !(*e)[0].is_number() || !(*e)[1].is_number() ||
          !(*e)[2].is_number() || !(*(*e)[0].value<double>() > 0.0)) {
        rd.fail(k, dp + ".range_errors", "each entry is [range_V, gain_ppm, offset_uV]");
      }
      dmm.range_errors.push_back({*(*e)[0].value<double>(), *(*e)[1].value<double>() * 1e-6,
                                  *(*e)[2].value<double>() * 1e-6});
    }
  }
  if (d.contains("noise_uV_at_1plc")) {
    dmm.noise_V_at_1plc = rd.non_negative(d, "noise_uV_at_1plc", dp) * 1e-6;
  }
  if (d.contains("resolution_digits")) {
    dmm.resolution_digits = rd.positive(d, "resolution_digits", dp);
  }
}

StationSimOptions read_simulator(const TomlReader& rd, const toml::table& t,
                                 const std::optional<gravity::SiteGravity>& site) {
  rd.allow_only(t, "simulator",
                {"port", "time_scale", "seed", "resistance_ohm", "gravity_g", "gravity_m_s2",
                 "latitude_deg", "height_m", "level_angle_urad", "chamber_C",
                 "chamber_time_constant_s", "unit", "head", "dmm", "date", "clock"});
  StationSimOptions o;
  const SimulatorClockKeys clock = read_simulator_clock_keys(rd, t);
  o.manual_clock = clock.commanded;
  o.start_utc = clock.start_utc;
  o.time_scale = clock.time_scale;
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
  read_unit(rd, t, o);
  if (const toml::node* hn = t.get("head")) read_head(rd, *hn, o.head);
  if (const toml::node* dn = t.get("dmm")) read_dmm(rd, *dn, o.dmm);
  try {
    o.validate();
  } catch (const Error& e) {
    rd.fail_table(t, "simulator", e.message());
  }
  return o;
}

}  // namespace

StationSimOptions parse_station_sim(const std::string& text, const std::string& file) {
  TomlReader rd(file);
  const toml::table root = rd.parse(text);
  const toml::node* sim = root.get("simulator");
  if (sim == nullptr) {
    throw Error(
        "the station file has no [simulator] table: sim-server needs the simulated "
        "unit (docs/station-file.md)",
        SourceLocation{file, 0, 0, "simulator"});
  }
  std::optional<gravity::SiteGravity> site;
  if (const toml::node* s = root.get("site")) {
    site = detail::read_gravity_table(rd, rd.table(*s, "site"), "site");
  }
  return read_simulator(rd, rd.table(*sim, "simulator"), site);
}

StationSimOptions read_station_sim(const std::string& path) {
  return parse_station_sim(file::read_text(path), path);
}

}  // namespace accelcal::simulator
