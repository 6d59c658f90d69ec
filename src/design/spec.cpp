#include "accelcal/design/spec.hpp"

#include <fmt/format.h>
#include <filesystem>
#include <sstream>

#include "accelcal/analysis/allan.hpp"
#include "accelcal/core/file.hpp"
#include "accelcal/fit/n_position.hpp"
#include "toml_reader.hpp"

namespace accelcal::design {

namespace {

using detail::TomlReader;

const toml::table* optional_table(const TomlReader& rd, const toml::table& root,
                                  std::string_view key) {
  const toml::node* n = root.get(key);
  return n == nullptr ? nullptr : &rd.table(*n, std::string(key));
}

template <class T>
std::vector<T> number_list(const TomlReader& rd, const toml::table& t, std::string_view key,
                           const std::string& path, std::vector<T> fallback) {
  const toml::node* n = t.get(key);
  if (n == nullptr) return fallback;
  const std::string field = path + "." + std::string(key);
  const toml::array* a = n->as_array();
  if (a == nullptr || a->empty()) rd.fail(*n, field, "'" + std::string(key) + "' must be a list");
  std::vector<T> out;
  for (const toml::node& e : *a) {
    const auto v = e.value<double>();
    if (!v || !(*v > 0.0) || (std::is_integral_v<T> && *v != static_cast<double>(T(*v)))) {
      rd.fail(e, field,
              fmt::format("each of '{}' must be a positive {}", key,
                          std::is_integral_v<T> ? "whole number" : "number"));
    }
    out.push_back(static_cast<T>(*v));
  }
  return out;
}

std::vector<std::string> string_list(const TomlReader& rd, const toml::table& t,
                                     std::string_view key, const std::string& path) {
  const toml::node* n = t.get(key);
  if (n == nullptr) return {};
  const std::string field = path + "." + std::string(key);
  const toml::array* a = n->as_array();
  if (a == nullptr || a->empty()) rd.fail(*n, field, "'" + std::string(key) + "' must be a list");
  std::vector<std::string> out;
  for (const toml::node& e : *a) {
    if (!e.is_string()) rd.fail(e, field, "each of '" + std::string(key) + "' must be a string");
    out.push_back(*e.value<std::string>());
  }
  return out;
}

// [unit]: the serial, any coefficient by its key (k1_mA_per_g, k0_ug, ...), the noise and the
// run-to-run repeatability.
void read_unit(const TomlReader& rd, const toml::table& root, DesignSpec& s) {
  const toml::table* t = optional_table(rd, root, "unit");
  if (t == nullptr) rd.fail_table(root, "unit", "the spec needs a [unit] with k1_mA_per_g");
  for (auto&& [key, value] : *t) {
    const std::string k(key.str());
    if (k == "serial") {
      s.unit_serial = rd.name(*t, "serial", "unit");
    } else if (k == "white_noise_ug") {
      s.unit.white_noise_g = rd.non_negative(*t, k, "unit") * 1e-6;
    } else if (k == "bias_instability_ug") {
      s.unit.bias_instability_g = rd.non_negative(*t, k, "unit") * 1e-6;
    } else if (k == "repeatability_k0_ug") {
      s.unit.repeatability_k0_g = rd.non_negative(*t, k, "unit") * 1e-6;
    } else if (k == "repeatability_k1_ppm") {
      s.unit.repeatability_k1_ppm = rd.non_negative(*t, k, "unit");
    } else if (k == "allan_record" || k == "allan_rate_hz" || k == "allan_column") {
      continue;  // read_allan_record
    } else if (const model::CoefficientInfo* c = model::coefficient_by_key(k)) {
      model::value_of(s.unit.coefficients, c->id) = rd.number(*t, k, "unit") / c->from_si;
    } else {
      std::string keys;
      for (const auto& info : model::coefficients()) keys += std::string(info.key) + ", ";
      rd.fail(value, "unit." + k,
              "'" + k + "' is not a key of [unit]: expected serial, " + keys +
                  "white_noise_ug, bias_instability_ug, repeatability_k0_ug, "
                  "repeatability_k1_ppm, allan_record, allan_rate_hz or allan_column");
    }
  }
  if (!(s.unit.coefficients.k1_A_per_g > 0.0)) {
    rd.fail_table(*t, "unit.k1_mA_per_g", "the unit's k1_mA_per_g must be given and positive");
  }
}

// [unit] allan_record: the record's overlapping ADEV at octave tau, read as `accelcal allan`
// reads it (relative to the spec's directory).
void read_allan_record(const TomlReader& rd, const toml::table& root, const std::string& directory,
                       DesignSpec& s) {
  const toml::table& t = *root.get("unit")->as_table();
  if (!t.contains("allan_record")) {
    if (t.contains("allan_rate_hz") || t.contains("allan_column")) {
      rd.fail_table(t, "unit.allan_record", "allan_rate_hz and allan_column need allan_record");
    }
    return;
  }
  const std::string given = rd.string(t, "allan_record", "unit");
  const std::filesystem::path p(given);
  analysis::AllanFileOptions req;
  req.file =
      (p.is_absolute() ? p : std::filesystem::path(directory) / p).lexically_normal().string();
  req.rate_hz = rd.positive(t, "allan_rate_hz", "unit");
  req.column = rd.optional_string(t, "allan_column", "unit");
  req.unit = "V";
  try {
    const analysis::AllanFileResult a = analysis::analyse_allan(req);
    for (const auto& point : a.points) s.unit.allan.push_back({point.tau_s, point.deviation});
  } catch (const Error& e) {
    rd.fail(*t.get("allan_record"), "unit.allan_record",
            "the Allan record '" + given + "' does not read: " + e.what());
  }
  if (s.unit.allan.empty()) {
    rd.fail(*t.get("allan_record"), "unit.allan_record",
            "the Allan record '" + given + "' gives no deviation");
  }
  s.unit.allan_record = req.file;
}

// [targets]: a coefficient's expanded uncertainty, "40 ppm" (K1 only, of its value), a value
// with its unit ("50 ug") or a number in the coefficient's reported unit.
void read_targets(const TomlReader& rd, const toml::table& root, DesignSpec& s) {
  const toml::table* t = optional_table(rd, root, "targets");
  if (t == nullptr || t->empty()) {
    rd.fail_table(root, "targets", "the spec needs [targets], e.g. K1 = \"40 ppm\"");
  }
  for (auto&& [key, value] : *t) {
    const std::string name(key.str());
    const std::string path = "targets." + name;
    const model::CoefficientInfo* info = model::coefficient_by_name(name);
    if (info == nullptr) {
      rd.fail(value, path,
              "'" + name + "' is not a coefficient: expected one of " + model::coefficient_names());
    }
    Target target{info->id, 0.0, ""};
    const auto text = value.value<std::string>();
    if (text && text->size() > 3 && text->ends_with("ppm")) {
      if (info->id != model::Coefficient::k1) {
        rd.fail(value, path,
                "a target in ppm is one of K1's value; give " + name + " in " +
                    std::string(info->unit));
      }
      double ppm = 0.0;
      try {
        ppm = std::stod(text->substr(0, text->size() - 3));
      } catch (const std::exception&) {
        rd.fail(value, path, "'" + *text + "' is not a number of ppm");
      }
      target.expanded = ppm * 1e-6 * s.unit.coefficients.k1_A_per_g * info->from_si;
    } else {
      target.expanded = rd.quantity(*t, name, "targets", std::string(info->unit));
    }
    if (!(target.expanded > 0.0)) rd.fail(value, path, "a target uncertainty must be positive");
    target.as_given = text ? *text : fmt::format("{} {}", target.expanded, info->unit);
    s.targets.push_back(target);
  }
  std::sort(s.targets.begin(), s.targets.end(),
            [](const Target& a, const Target& b) { return a.coefficient < b.coefficient; });
}

std::string table_text(toml::table t) {
  std::ostringstream os;
  os << t;
  return os.str();
}

void read_candidates(const TomlReader& rd, const toml::table& root, DesignSpec& s) {
  const toml::table* t = optional_table(rd, root, "candidates");
  if (t == nullptr) return;
  const std::string p = "candidates";
  rd.allow_only(*t, p,
                {"mountings", "dmm_ranges", "dmm_intervals", "nplc", "positions", "samples",
                 "max_runs", "dmm_noise_uV_at_1plc", "resistor", "level", "encoder"});
  Candidates& c = s.candidates;
  c.where = detail::toml_location(rd.file(), t->source(), p);
  for (const auto& code : string_list(rd, *t, "mountings", p)) {
    const auto m = model::parse_mounting(code);
    if (!m) {
      rd.fail(*t->get("mountings"), p + ".mountings",
              "'" + code +
                  "' is not a mounting: give \"oa\" (output axis along the head) or "
                  "\"pa\" (pendulous axis)");
    }
    c.mountings.push_back(*m);
  }
  c.dmm_ranges = string_list(rd, *t, "dmm_ranges", p);
  c.dmm_intervals = string_list(rd, *t, "dmm_intervals", p);
  c.nplc = number_list<double>(rd, *t, "nplc", p, {});
  c.position_counts = number_list<int>(rd, *t, "positions", p, c.position_counts);
  for (int n : c.position_counts) {
    if (n != 4 && n < 8) {
      rd.fail(*t->get("positions"), p + ".positions",
              fmt::format("{} positions: give 4 (the four-point tumble) or 8 or more (equally "
                          "spaced, fitted by least squares)",
                          n));
    }
  }
  c.samples = number_list<int>(rd, *t, "samples", p, c.samples);
  if (t->contains("max_runs")) {
    const double r = rd.positive(*t, "max_runs", p);
    if (r != static_cast<int>(r) || r > 1000) {
      rd.fail(*t->get("max_runs"), p + ".max_runs", "max_runs must be a whole number up to 1000");
    }
    c.max_runs = static_cast<int>(r);
  }
  if (t->contains("dmm_noise_uV_at_1plc")) {
    c.dmm_noise_V_at_1plc = rd.non_negative(*t, "dmm_noise_uV_at_1plc", p) * 1e-6;
  }
  auto options = [&](std::string_view key, std::vector<TableOption>& out) {
    if (!t->contains(key)) return;
    for (const toml::table* r : rd.array_of_tables(*t, key)) {
      toml::table copy = *r;
      const std::string path = p + "." + std::string(key);
      const std::string name = rd.string(*r, "name", path);
      copy.erase("name");
      out.push_back(
          {name, table_text(std::move(copy)), detail::toml_location(rd.file(), r->source(), path)});
    }
  };
  options("resistor", c.resistors);
  options("level", c.levels);
  options("encoder", c.encoders);
}

void read_costs(const TomlReader& rd, const toml::table& root, Costs& c) {
  const toml::table* t = optional_table(rd, root, "costs");
  if (t == nullptr) return;
  const std::string p = "costs";
  rd.allow_only(*t, p,
                {"run_setup_s", "head_rate_deg_per_s", "head_settle_s", "settle_s",
                 "reading_overhead_s", "line_hz"});
  auto get = [&](std::string_view key, double& v, bool positive) {
    if (t->contains(key)) v = positive ? rd.positive(*t, key, p) : rd.non_negative(*t, key, p);
  };
  get("run_setup_s", c.run_setup_s, false);
  get("head_rate_deg_per_s", c.head_rate_deg_per_s, true);
  get("head_settle_s", c.head_settle_s, false);
  get("settle_s", c.settle_s, false);
  get("reading_overhead_s", c.reading_overhead_s, false);
  get("line_hz", c.line_hz, true);
}

void read_limits(const TomlReader& rd, const toml::table& root, Limits& l) {
  const toml::table* t = optional_table(rd, root, "limits");
  if (t == nullptr) return;
  rd.allow_only(*t, "limits", {"max_time_h", "angle_step_deg"});
  if (t->contains("max_time_h")) l.max_time_s = rd.positive(*t, "max_time_h", "limits") * 3600.0;
  if (t->contains("angle_step_deg")) l.angle_step_deg = rd.positive(*t, "angle_step_deg", "limits");
}

}  // namespace

DesignSpec parse_design_spec(const std::string& text, const std::string& file,
                             const std::string& directory) {
  const TomlReader rd(file);
  const toml::table root = rd.parse(text);
  rd.allow_only(root, "", {"title", "plan", "unit", "targets", "candidates", "costs", "limits"});
  DesignSpec s;
  s.file = file;
  s.title = rd.optional_string(root, "title", "");
  const std::string plan = rd.string(root, "plan", "");
  const std::filesystem::path plan_path = std::filesystem::path(plan).is_absolute()
                                              ? std::filesystem::path(plan)
                                              : std::filesystem::path(directory) / plan;
  s.plan_file = plan_path.lexically_normal().string();
  try {
    s.plan_text = file::read_text(s.plan_file);
  } catch (const Error& e) {
    rd.fail(*root.get("plan"), "plan", "the plan '" + plan + "' does not read: " + e.what());
  }
  read_unit(rd, root, s);
  read_allan_record(rd, root, directory, s);
  read_targets(rd, root, s);
  read_candidates(rd, root, s);
  read_costs(rd, root, s.costs);
  read_limits(rd, root, s.limits);
  return s;
}

DesignSpec read_design_spec(const std::string& path) {
  const std::filesystem::path p(path);
  return parse_design_spec(file::read_text(path), path, p.parent_path().string());
}

}  // namespace accelcal::design
