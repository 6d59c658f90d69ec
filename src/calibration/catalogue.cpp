#include "accelcal/calibration/catalogue.hpp"

#include <toml++/toml.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include "accelcal/units/unit.hpp"

#include "accelcal/core/error.hpp"
#include "accelcal/core/file.hpp"
#include "accelcal/core/units.hpp"
#include "error_class_key.hpp"
#include "toml_reader.hpp"

namespace accelcal::calibration {

ErrorClass parse_error_class(const std::string& text, const std::string& where) {
  if (text == "systematic") return ErrorClass::systematic;
  if (text == "random") return ErrorClass::random;
  throw Error("'" + text + "' is not an error class: expected \"systematic\" or \"random\" (" +
              where + ")");
}

const char* to_string(ErrorClass c) {
  return c == ErrorClass::systematic ? "systematic" : "random";
}

const DmmRange& Dmm::range(const std::string& function, const std::string& range_name) const {
  for (const auto& r : ranges) {
    if (r.function == function && r.name == range_name) return r;
  }
  std::string list;
  for (const auto& r : ranges)
    list += (list.empty() ? "" : ", ") + r.function + " \"" + r.name + "\"";
  throw Error("the " + name + " has no " + function + " range \"" + range_name +
              "\"; it has: " + list);
}

double DmmErrorBounds::half_width(double reading) const {
  return gain_relative * std::abs(reading) + offset;
}

DmmErrorBounds dmm_error_bounds(const DmmRange& r, const std::string& interval) {
  auto it = r.accuracy.find(interval);
  if (it == r.accuracy.end()) {
    std::string list;
    for (const auto& [k, v] : r.accuracy) list += (list.empty() ? "" : ", ") + k;
    throw Error("range \"" + r.name + "\" has no accuracy for the interval \"" + interval +
                "\"; it has: " + list);
  }
  return {it->second.percent_of_reading / 100.0,
          it->second.percent_of_range / 100.0 * r.full_scale};
}

DmmErrorBounds dmm_error_bounds(const DmmRange& r, const std::string& interval,
                                double degrees_outside, const std::string& instrument) {
  DmmErrorBounds b = dmm_error_bounds(r, interval);
  if (!(degrees_outside > 0.0)) return b;
  if (!r.temperature_coefficient_per_C) {
    throw Error("the lab band reaches " + format_number(degrees_outside) +
                " degC beyond the band in which the " + instrument +
                " accuracy applies, and the "
                "catalogue gives no temperature coefficient for its " +
                r.function + " range \"" + r.name +
                "\": add temperature_coefficient = [% of reading, % of range] per degC "
                "to the entry, or narrow the lab band");
  }
  b.gain_relative += degrees_outside * r.temperature_coefficient_per_C->percent_of_reading / 100.0;
  b.offset +=
      degrees_outside * r.temperature_coefficient_per_C->percent_of_range / 100.0 * r.full_scale;
  return b;
}

// The NT-11 rule (Yu & Xiong 2018 §3.1): (1 + A x 2 %) x resolution.
double Level::max_error_rad(double reading_digits) const {
  return units::arcsec_to_rad((1.0 + std::abs(reading_digits) * mpe_percent_of_reading / 100.0) *
                              resolution_arcsec);
}

Catalogue::Catalogue(std::string directory) : directory_(std::move(directory)) {}

std::string Catalogue::path_of(const std::string& id) const {
  namespace fs = std::filesystem;
  const fs::path p = fs::path(directory_) / (id + ".toml");
  if (!fs::exists(p)) {
    std::string list;
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(directory_, ec)) {
      if (e.path().extension() == ".toml") {
        list += (list.empty() ? "" : ", ") + e.path().stem().string();
      }
    }
    throw Error("no catalogue entry '" + id + "' in " + directory_ +
                (list.empty() ? std::string(" (the directory has none)") : "; it has: " + list));
  }
  return p.string();
}

namespace {

// The SI unit a DMM function reads in, by the function's name (dcv, acv: V; ohm2w, ohm4w: ohm;
// dci, aci: A); empty when the name says nothing.
std::string function_unit(const std::string& function) {
  if (function.rfind("dcv", 0) == 0 || function.rfind("acv", 0) == 0) return "V";
  if (function.rfind("ohm", 0) == 0) return "ohm";
  if (function.rfind("dci", 0) == 0 || function.rfind("aci", 0) == 0) return "A";
  return "";
}

// A range's full scale in the SI unit of its function (100 mV is 0.1 V); r.unit becomes that
// unit. The unit must be one UDUNITS-2 reads and measure what the function measures.
double range_in_si(const accelcal::detail::TomlReader& rd, const toml::table& t, DmmRange& r) {
  const toml::node& node = *t.get("unit");
  const auto unit = units::Unit::try_parse(r.unit);
  if (!unit) {
    rd.fail(node, "range.unit", "unknown unit '" + r.unit + "' (write V, mV, ohm, kOhm, mA)");
  }
  const std::string si = function_unit(r.function);
  if (si.empty()) return r.full_scale;
  const auto base = units::Unit::parse(si);
  if (!unit->commensurable(base)) {
    rd.fail(node, "range.unit",
            "a " + r.function + " range reads in " + si + ", not in '" + r.unit + "'");
  }
  r.unit = si;
  return r.full_scale * unit->factor_to(base);
}

using accelcal::detail::TomlReader;

void require_kind(const TomlReader& rd, const toml::table& t, const std::string& kind) {
  const std::string k = rd.string(t, "kind", "");
  if (k != kind) rd.fail(*t.get("kind"), "kind", "this entry is a " + k + ", not a " + kind);
}

}  // namespace

Dmm Catalogue::dmm(const std::string& id) const {
  const std::string path = path_of(id);
  TomlReader rd(path);
  const toml::table root = rd.parse_file();
  require_kind(rd, root, "dmm");
  rd.allow_only(root, "the entry",
                {"kind", "name", "source", "tcal_half_band_C", "classes", "range"});
  Dmm d;
  d.id = id;
  d.name = rd.string(root, "name", "");
  d.source = rd.optional_string(root, "source", "");
  d.tcal_half_band_C = rd.optional_number(root, "tcal_half_band_C", "").value_or(5.0);
  if (const toml::node* c = root.get("classes")) {
    const toml::table& classes = rd.table(*c, "classes");
    rd.allow_only(classes, "classes", {"gain", "offset"});
    d.gain_class = detail::error_class_key(rd, classes, "gain", "classes", d.gain_class);
    d.offset_class = detail::error_class_key(rd, classes, "offset", "classes", d.offset_class);
  }
  for (const toml::table* t : rd.array_of_tables(root, "range")) {
    rd.allow_only(
        *t, "range",
        {"function", "name", "full_scale", "unit", "accuracy", "temperature_coefficient"});
    DmmRange r;
    r.function = rd.string(*t, "function", "range");
    r.name = rd.string(*t, "name", "range");
    r.full_scale = rd.positive(*t, "full_scale", "range");
    r.unit = rd.optional_string(*t, "unit", "range");
    if (!r.unit.empty()) r.full_scale = range_in_si(rd, *t, r);
    const toml::table& acc = rd.table(*t->get("accuracy"), "range.accuracy");
    for (auto&& [k, v] : acc) {
      const toml::array* pair = v.as_array();
      if (pair == nullptr || pair->size() != 2 || !(*pair)[0].is_number() ||
          !(*pair)[1].is_number()) {
        rd.fail(v, "range.accuracy." + std::string(k.str()),
                "an accuracy is [% of reading, % of range], two numbers");
      }
      const double a = *(*pair)[0].value<double>();
      const double b = *(*pair)[1].value<double>();
      if (!(a >= 0.0) || !(b >= 0.0)) {
        rd.fail(v, "range.accuracy." + std::string(k.str()), "accuracy figures must be >= 0");
      }
      r.accuracy[std::string(k.str())] = {a, b};
    }
    if (const toml::node* tc = t->get("temperature_coefficient")) {
      const toml::array* pair = tc->as_array();
      if (pair == nullptr || pair->size() != 2 || !(*pair)[0].is_number() ||
          !(*pair)[1].is_number() || !(*(*pair)[0].value<double>() >= 0.0) ||
          !(*(*pair)[1].value<double>() >= 0.0)) {
        rd.fail(
            *tc, "range.temperature_coefficient",
            "a temperature coefficient is [% of reading, % of range] per degC, two numbers >= 0");
      }
      r.temperature_coefficient_per_C =
          DmmAccuracy{*(*pair)[0].value<double>(), *(*pair)[1].value<double>()};
    }
    d.ranges.push_back(std::move(r));
  }
  return d;
}

Level Catalogue::level(const std::string& id) const {
  const std::string path = path_of(id);
  TomlReader rd(path);
  const toml::table root = rd.parse_file();
  require_kind(rd, root, "level");
  rd.allow_only(
      root, "the entry",
      {"kind", "name", "source", "resolution_arcsec", "mpe_percent_of_reading", "classes"});
  Level l;
  l.id = id;
  l.name = rd.string(root, "name", "");
  l.source = rd.optional_string(root, "source", "");
  l.resolution_arcsec = rd.positive(root, "resolution_arcsec", "");
  l.mpe_percent_of_reading = rd.optional_number(root, "mpe_percent_of_reading", "").value_or(0.0);
  if (const toml::node* c = root.get("classes")) {
    const toml::table& classes = rd.table(*c, "classes");
    rd.allow_only(classes, "classes", {"level"});
    l.level_class = detail::error_class_key(rd, classes, "level", "classes", l.level_class);
  }
  return l;
}

Encoder Catalogue::encoder(const std::string& id) const {
  const std::string path = path_of(id);
  TomlReader rd(path);
  const toml::table root = rd.parse_file();
  require_kind(rd, root, "encoder");
  rd.allow_only(
      root, "the entry",
      {"kind", "name", "source", "ruling_error_arcsec", "counting_error_arcsec", "classes"});
  Encoder e;
  e.id = id;
  e.name = rd.string(root, "name", "");
  e.source = rd.optional_string(root, "source", "");
  e.ruling_error_arcsec = rd.non_negative(root, "ruling_error_arcsec", "");
  e.counting_error_arcsec = rd.non_negative(root, "counting_error_arcsec", "");
  if (const toml::node* c = root.get("classes")) {
    const toml::table& classes = rd.table(*c, "classes");
    rd.allow_only(classes, "classes", {"ruling", "counting"});
    e.ruling_class = detail::error_class_key(rd, classes, "ruling", "classes", e.ruling_class);
    e.counting_class =
        detail::error_class_key(rd, classes, "counting", "classes", e.counting_class);
  }
  return e;
}

std::string catalogue_directory(const std::string& given) {
  if (!given.empty()) return given;
  if (const char* env = std::getenv("ACCELCAL_CATALOGUE")) return env;
  // Beside the program (a build tree), else where it is installed (bin/../share/accelcal, or
  // libexec/accelcal/../../share/accelcal for accelcal-full).
  const std::string found = file::beside_program(
      {"catalogue", "../share/accelcal/catalogue", "../../share/accelcal/catalogue"},
      file::Installed::directory);
  if (!found.empty()) return found;
  return "catalogue";  // the working directory's, as a last resort (named in any error)
}

}  // namespace accelcal::calibration
