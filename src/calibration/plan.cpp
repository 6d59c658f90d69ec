#include "accelcal/calibration/plan.hpp"

#include "accelcal/fit/n_position.hpp"
#include "accelcal/uncertainty/propagation.hpp"

#include <fmt/format.h>
#include <algorithm>
#include <cmath>

#include "error_class_key.hpp"
#include "gravity_table.hpp"
#include "toml_reader.hpp"

namespace accelcal::calibration {

namespace {

using accelcal::detail::TomlReader;

// Runs f, turning a catalogue error without a location into one at the plan's table.
template <class F>
auto at_table(const TomlReader& rd, const toml::table& t, const std::string& path, F&& f) {
  try {
    return f();
  } catch (const Error& e) {
    if (e.where() && !e.where()->file.empty() && e.where()->file != rd.file()) throw;
    rd.fail_table(t, path, e.message());
  }
}

// An instrument's `certificate_number`, as names are kept; "" when the table has none.
std::string certificate_number(const TomlReader& rd, const toml::table& t,
                               const std::string& path) {
  return t.contains("certificate_number") ? rd.name(t, "certificate_number", path) : "";
}

}  // namespace

namespace {

// [item] and [customer]: what a certificate names (every key a string; serial and name required).
void read_item_and_customer(const TomlReader& rd, const toml::table& root, Plan& p) {
  if (const toml::node* n = root.get("item")) {
    const toml::table& t = rd.table(*n, "item");
    rd.allow_only(t, "item", {"manufacturer", "model", "serial", "description"});
    p.item =
        Item{rd.optional_string(t, "manufacturer", "item"), rd.optional_string(t, "model", "item"),
             rd.name(t, "serial", "item"), rd.optional_string(t, "description", "item")};
  }
  if (const toml::node* n = root.get("customer")) {
    const toml::table& t = rd.table(*n, "customer");
    rd.allow_only(t, "customer", {"name", "address"});
    p.customer =
        Customer{rd.string(t, "name", "customer"), rd.optional_string(t, "address", "customer")};
  }
}

// [limits]: a coefficient's tolerance limits, lower and/or upper, each a value with its unit
// ("1.30 mA/g", "-2 mg") or a number in the coefficient's reported unit.
void read_limits(const TomlReader& rd, const toml::table& root, Plan& p) {
  const toml::node* n = root.get("limits");
  if (n == nullptr) return;
  const toml::table& t = rd.table(*n, "limits");
  for (auto&& [key, value] : t) {
    const std::string name(key.str());
    const std::string path = "limits." + name;
    const model::CoefficientInfo* info = model::coefficient_by_name(name);
    if (info == nullptr) {
      rd.fail(value, path,
              "'" + name + "' is not a coefficient: expected one of " + model::coefficient_names());
    }
    const toml::table& l = rd.table(value, path);
    rd.allow_only(l, path, {"lower", "upper"});
    const std::string unit(info->unit);
    SpecLimit s{info->id, {}};
    if (l.contains("lower")) s.limits.lower = rd.quantity(l, "lower", path, unit);
    if (l.contains("upper")) s.limits.upper = rd.quantity(l, "upper", path, unit);
    if (!s.limits.lower && !s.limits.upper) {
      rd.fail(value, path, "give the limit's 'lower', 'upper' or both, e.g. upper = \"5 mg\"");
    }
    if (s.limits.lower && s.limits.upper && !(*s.limits.lower < *s.limits.upper)) {
      rd.fail(value, path,
              fmt::format("the lower limit {} {} is not below the upper {} {}", *s.limits.lower,
                          unit, *s.limits.upper, unit));
    }
    p.limits.push_back(s);
  }
  std::sort(p.limits.begin(), p.limits.end(),
            [](const SpecLimit& a, const SpecLimit& b) { return a.coefficient < b.coefficient; });
}

// [fit] terms = ["K1", "K0", "K2", "delta_o"]: the model an N-position run is fitted with.
void read_fit_terms(const TomlReader& rd, const toml::table& root, Plan& p) {
  const toml::node* n = root.get("fit");
  if (n == nullptr) return;
  const toml::table& t = rd.table(*n, "fit");
  rd.allow_only(t, "fit", {"terms"});
  const toml::node& list = rd.required(t, "terms", "fit");
  const toml::array* a = list.as_array();
  if (a == nullptr || a->empty()) rd.fail(list, "fit.terms", "fit.terms must be a list of terms");
  for (const toml::node& e : *a) {
    const auto name = e.value<std::string>();
    const auto term = name ? fit::term_from_name(*name) : std::nullopt;
    if (!term) {
      rd.fail(e, "fit.terms", "each of fit.terms must be one of " + model::coefficient_names());
    }
    if (std::find(p.fit_terms.begin(), p.fit_terms.end(), *term) != p.fit_terms.end()) {
      rd.fail(e, "fit.terms", "the term " + *name + " is given twice");
    }
    p.fit_terms.push_back(*term);
  }
  if (std::find(p.fit_terms.begin(), p.fit_terms.end(), model::Coefficient::k1) ==
      p.fit_terms.end()) {
    rd.fail(list, "fit.terms", "fit.terms must include K1");
  }
}

Plan parse_plan_table(const TomlReader& rd, const toml::table& root, const Catalogue& catalogue) {
  const std::string& path = rd.file();
  rd.allow_only(
      root, "the plan",
      {"title",     "mounting", "positions_deg", "coverage", "coverage_factor", "nominal_output_V",
       "gravity",   "lab",      "dmm",           "resistor", "level",           "encoder",
       "published", "sequence", "turn_on",       "warm_up",  "bias_stability",  "threshold",
       "item",      "customer", "limits",        "fit"});
  Plan p;
  read_item_and_customer(rd, root, p);
  read_limits(rd, root, p);
  read_fit_terms(rd, root, p);
  p.file = path;
  p.title = rd.optional_string(root, "title", "");
  // The tables themselves are the sequencer's to read (calibration::parse_sequence).
  if (root.contains("turn_on")) p.test = StaticTest::turn_on;
  if (root.contains("warm_up")) p.test = StaticTest::warm_up;
  if (root.contains("bias_stability")) p.test = StaticTest::bias_stability;
  if (root.contains("threshold")) p.test = StaticTest::threshold;
  if (root.contains("mounting")) {
    const auto m = model::parse_mounting(rd.string(root, "mounting", ""));
    if (!m) rd.fail(*root.get("mounting"), "mounting", "mounting must be \"oa\" or \"pa\"");
    p.mounting = *m;
  }
  if (const toml::node* n = root.get("positions_deg")) {
    const toml::array* a = n->as_array();
    bool four = a != nullptr && a->size() == 4;
    for (std::size_t k = 0; four && k < 4; ++k) {
      four = (*a)[k].is_number() && *(*a)[k].value<double>() == 90.0 * static_cast<double>(k);
    }
    if (!four) {
      rd.fail(*n, "positions_deg",
              "the budget models the four-point tumble: positions_deg must be [0, 90, 180, 270]");
    }
  }
  if (root.contains("coverage") && root.contains("coverage_factor")) {
    rd.fail(*root.get("coverage_factor"), "coverage_factor",
            "give coverage or coverage_factor, not both");
  }
  if (auto c = rd.optional_number(root, "coverage", "")) {
    if (!(*c > 0.0 && *c < 1.0))
      rd.fail(*root.get("coverage"), "coverage", "coverage must lie in (0, 1)");
    if (*c > uncertainty::kHighestCoverage) {
      rd.fail(*root.get("coverage"), "coverage",
              "coverage " + format_number(*c) +
                  " is too close to 1 (the coverage factor grows "
                  "without bound): give at most " +
                  format_number(uncertainty::kHighestCoverage));
    }
    p.coverage_probability = *c;
  }
  if (root.contains("coverage_factor"))
    p.coverage_factor = rd.positive(root, "coverage_factor", "");
  if (root.contains("nominal_output_V"))
    p.nominal_output_V = rd.positive_quantity(root, "nominal_output_V", "", "V");

  if (const toml::node* n = root.get("gravity")) {
    p.gravity = accelcal::detail::read_gravity_table(rd, rd.table(*n, "gravity"), "gravity");
    p.gravity_stated = true;
  }
  if (const toml::node* n = root.get("lab")) {
    const toml::table& lab = rd.table(*n, "lab");
    rd.allow_only(lab, "lab", {"temperature_C", "half_range_C", "temperature_class"});
    p.lab_temperature_C = rd.quantity(lab, "temperature_C", "lab", "degC");
    p.lab_half_range_C = rd.non_negative(lab, "half_range_C", "lab");
    p.temperature_class =
        detail::error_class_key(rd, lab, "temperature_class", "lab", p.temperature_class);
  }

  const toml::table& dmm = rd.table(rd.required(root, "dmm", ""), "dmm");
  rd.allow_only(dmm, "dmm",
                {"catalogue", "function", "range", "interval", "nplc", "gain", "offset",
                 "certificate_number"});
  p.dmm_certificate = certificate_number(rd, dmm, "dmm");
  if (dmm.contains("nplc")) p.dmm_nplc = rd.positive(dmm, "nplc", "dmm");
  p.dmm =
      at_table(rd, dmm, "dmm", [&] { return catalogue.dmm(rd.string(dmm, "catalogue", "dmm")); });
  p.dmm_range = at_table(rd, dmm, "dmm", [&] {
    return p.dmm.range(rd.string(dmm, "function", "dmm"), rd.string(dmm, "range", "dmm"));
  });
  p.dmm_interval = rd.string(dmm, "interval", "dmm");
  // Beyond the band where the accuracy applies, the entry's temperature coefficient adds to it.
  const double outside_C = std::max(0.0, p.lab_half_range_C - p.dmm.tcal_half_band_C);
  p.dmm_bounds = at_table(rd, dmm, "dmm", [&] {
    return dmm_error_bounds(p.dmm_range, p.dmm_interval, outside_C, p.dmm.name);
  });
  p.gain_class = detail::error_class_key(rd, dmm, "gain", "dmm", p.dmm.gain_class);
  p.offset_class = detail::error_class_key(rd, dmm, "offset", "dmm", p.dmm.offset_class);
  const toml::table& res = rd.table(rd.required(root, "resistor", ""), "resistor");
  rd.allow_only(res, "resistor", {"value_ohm", "tcr_ppm_per_C", "measured", "certificate"});
  p.resistor_ohm = rd.positive_quantity(res, "value_ohm", "resistor", "ohm");
  p.tcr_ppm_per_C = rd.non_negative(res, "tcr_ppm_per_C", "resistor");
  if (res.contains("measured") == res.contains("certificate")) {
    rd.fail_table(res, "resistor",
                  "say how the resistor's value is known: [resistor.measured] (by a catalogue "
                  "DMM) or [resistor.certificate] (expanded uncertainty and coverage factor), one "
                  "of the two");
  }
  if (const toml::node* c = res.get("certificate")) {
    const toml::table& cert = rd.table(*c, "resistor.certificate");
    rd.allow_only(cert, "resistor.certificate",
                  {"expanded_ohm", "coverage_factor", "class", "certificate_number"});
    p.resistor_certificate = certificate_number(rd, cert, "resistor.certificate");
    const double big_u = rd.non_negative(cert, "expanded_ohm", "resistor.certificate");
    const double k = rd.positive(cert, "coverage_factor", "resistor.certificate");
    p.resistor_certificate_u_ohm = big_u / k;
    p.resistor_instrument = fmt::format("certificate, U = {} ohm (k = {})", big_u, k);
    p.resistor_class =
        detail::error_class_key(rd, cert, "class", "resistor.certificate", ErrorClass::systematic);
  } else {
    const toml::table& meas = rd.table(*res.get("measured"), "resistor.measured");
    rd.allow_only(meas, "resistor.measured",
                  {"catalogue", "function", "range", "interval", "class", "certificate_number"});
    p.resistor_certificate = certificate_number(rd, meas, "resistor.measured");
    const Dmm ohmmeter = at_table(rd, meas, "resistor.measured", [&] {
      return catalogue.dmm(rd.string(meas, "catalogue", "resistor.measured"));
    });
    const std::string fn = rd.string(meas, "function", "resistor.measured");
    const std::string rn = rd.string(meas, "range", "resistor.measured");
    const std::string iv = rd.string(meas, "interval", "resistor.measured");
    const DmmRange& rr = at_table(rd, meas, "resistor.measured",
                                  [&]() -> const DmmRange& { return ohmmeter.range(fn, rn); });
    const DmmErrorBounds rb = at_table(rd, meas, "resistor.measured", [&] {
      return dmm_error_bounds(rr, iv, std::max(0.0, p.lab_half_range_C - ohmmeter.tcal_half_band_C),
                              ohmmeter.name);
    });
    p.resistor_half_width_ohm = rb.half_width(p.resistor_ohm);
    p.resistor_instrument = ohmmeter.name + ", " + fn + " " + rn + ", " + iv;
    p.resistor_class =
        detail::error_class_key(rd, meas, "class", "resistor.measured", ErrorClass::systematic);
  }

  const toml::table& lev = rd.table(rd.required(root, "level", ""), "level");
  rd.allow_only(lev, "level",
                {"catalogue", "reading_digits", "angle_rad", "class", "certificate_number"});
  p.level_certificate = certificate_number(rd, lev, "level");
  p.level = at_table(rd, lev, "level",
                     [&] { return catalogue.level(rd.string(lev, "catalogue", "level")); });
  p.level_reading_digits = rd.non_negative(lev, "reading_digits", "level");
  if (lev.contains("angle_rad")) p.level_angle_rad = rd.quantity(lev, "angle_rad", "level", "rad");
  p.level_class = detail::error_class_key(rd, lev, "class", "level", p.level.level_class);

  const toml::table& enc = rd.table(rd.required(root, "encoder", ""), "encoder");
  rd.allow_only(enc, "encoder", {"catalogue", "ruling", "counting", "certificate_number"});
  p.encoder_certificate = certificate_number(rd, enc, "encoder");
  p.encoder = at_table(rd, enc, "encoder",
                       [&] { return catalogue.encoder(rd.string(enc, "catalogue", "encoder")); });
  p.ruling_class = detail::error_class_key(rd, enc, "ruling", "encoder", p.encoder.ruling_class);
  p.counting_class =
      detail::error_class_key(rd, enc, "counting", "encoder", p.encoder.counting_class);

  if (const toml::node* n = root.get("published")) {
    const toml::table& pub = rd.table(*n, "published");
    rd.allow_only(pub, "published",
                  {"u_level_rad", "u_output_V", "u_angle_rad", "u_resistance_ohm"});
    p.published = PublishedFigures{rd.non_negative(pub, "u_level_rad", "published"),
                                   rd.non_negative(pub, "u_output_V", "published"),
                                   rd.non_negative(pub, "u_angle_rad", "published"),
                                   rd.non_negative(pub, "u_resistance_ohm", "published")};
  }
  return p;
}

}  // namespace

Plan read_plan(const std::string& path, const Catalogue& catalogue) {
  const TomlReader rd(path);
  return parse_plan_table(rd, rd.parse_file(), catalogue);
}

Plan parse_plan(const std::string& text, const std::string& file, const Catalogue& catalogue) {
  const TomlReader rd(file);
  return parse_plan_table(rd, rd.parse(text), catalogue);
}

std::string apply_site_gravity(Plan& plan, const gravity::SiteGravity& site) {
  if (!plan.gravity_stated) {
    plan.gravity = site;
    return {};
  }
  const gravity::SiteGravity& own = plan.gravity;
  if (!own.per_standard_gravity() && site.per_standard_gravity()) {
    // An assumption gives way to what the station knows of its site.
    plan.gravity = site;
    return "the plan assumes g_n for the site's gravity; the station's site gravity (" +
           gravity::describe(site) + ") is used instead";
  }
  if (own.origin == site.origin && own.value_m_per_s2 == site.value_m_per_s2 &&
      own.std_uncertainty_m_per_s2 == site.std_uncertainty_m_per_s2) {
    return {};
  }
  return "the plan's [gravity] (" + gravity::describe(own) +
         ") is used instead of the station's "
         "site gravity (" +
         gravity::describe(site) + ")";
}

}  // namespace accelcal::calibration
