#include "accelcal/uncertainty/model_file.hpp"

#include "accelcal/core/file.hpp"

#include <toml++/toml.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <functional>
#include <map>
#include <memory>
#include <set>
#include <sstream>
#include "accelcal/units/unit.hpp"
#include "model_units.hpp"
#include "toml_reader.hpp"

namespace accelcal::uncertainty {

namespace {

using Reader = accelcal::detail::TomlReader;

SourceLocation at(const std::string& file, const toml::source_region& r, std::string field) {
  return accelcal::detail::toml_location(file, r, std::move(field));
}

bool is_identifier(std::string_view s) {
  if (s.empty() || !(std::isalpha(static_cast<unsigned char>(s[0])) || s[0] == '_')) return false;
  return std::all_of(s.begin(), s.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_';
  });
}

constexpr std::array<std::string_view, 10> kParameterKeys = {"distribution",
                                                             "std_uncertainty",
                                                             "expanded_uncertainty",
                                                             "coverage_factor",
                                                             "half_width",
                                                             "lower",
                                                             "upper",
                                                             "scale",
                                                             "dof",
                                                             "beta"};

// Reads the distribution keys of an input or a component table into a Component. For an input,
// `value` may be set by bounds (midpoint) or samples (mean).
std::optional<Component> read_uncertainty(const Reader& rd, const toml::table& t,
                                          const std::string& path, bool is_component,
                                          std::optional<double>& value) {
  const toml::node* dist_node = t.get("distribution");
  std::string dist = dist_node ? rd.string(t, "distribution", path) : std::string();
  const bool has_samples = t.contains("samples");
  if (dist.empty()) {
    if (has_samples) {
      dist = "type_a";
    } else if (t.contains("std_uncertainty") || t.contains("expanded_uncertainty")) {
      dist = "normal";
    } else if (t.contains("half_width") || t.contains("lower") || t.contains("upper") ||
               t.contains("scale") || t.contains("beta")) {
      throw Error(
          "say which distribution these parameters describe: add distribution = "
          "\"rectangular\" (or triangular, arcsine, trapezoidal, student_t)",
          at(rd.file(), t.source(), path));
    } else {
      if (t.contains("dof")) {
        rd.fail(*t.get("dof"), path + ".dof", "'dof' given without an uncertainty");
      }
      return std::nullopt;  // an exact constant
    }
  }

  auto dof = rd.optional_number(t, "dof", path).value_or(kInfiniteDof);
  if (t.contains("dof") && !(dof > 0.0)) {
    rd.fail(*t.get("dof"), path + ".dof", "'dof' must be > 0 (leave it out for infinite)");
  }
  // Which parameter keys each distribution takes; any other is an error.
  std::vector<std::string_view> used{"distribution", "dof"};
  auto require = [&](std::string_view key) {
    if (!t.contains(key)) {
      throw Error("a " + dist + " distribution needs '" + std::string(key) + "'",
                  at(rd.file(), t.source(), path));
    }
    used.push_back(key);
    return rd.number(t, key, path);
  };
  auto non_negative = [&](std::string_view key, double v) {
    if (!(v >= 0.0)) {
      rd.fail(*t.get(key), path + "." + std::string(key),
              "'" + std::string(key) + "' must be >= 0, got " + format_number(v));
    }
    return v;
  };
  // Half-width from `half_width`, from `lower` and `upper`, or from the standard deviation
  // `std_uncertainty` (u = a / divisor, the divisor of the distribution's shape).
  auto half_width = [&](double divisor) -> double {
    if (t.contains("half_width")) return non_negative("half_width", require("half_width"));
    if (t.contains("std_uncertainty")) {
      return divisor * non_negative("std_uncertainty", require("std_uncertainty"));
    }
    if (!t.contains("lower") && !t.contains("upper")) {
      throw Error("a " + dist +
                      " distribution needs 'half_width', 'lower' and 'upper', or 'std_uncertainty'",
                  at(rd.file(), t.source(), path));
    }
    const double lo = require("lower");
    const double hi = require("upper");
    if (!(hi > lo))
      rd.fail(*t.get("upper"), path + ".upper", "'upper' must be greater than 'lower'");
    const double mid = 0.5 * (lo + hi);
    if (is_component) {
      if (std::abs(mid) > 1e-12 * (hi - lo)) {
        rd.fail(*t.get("lower"), path + ".lower",
                "a component is a zero-mean correction: its bounds must be symmetric about 0 "
                "(give half_width instead)");
      }
    } else if (value) {
      if (std::abs(*value - mid) > 1e-12 * std::max(std::abs(mid), hi - lo)) {
        rd.fail(*t.get("lower"), path + ".lower",
                "'value' " + format_number(*value) + " is not the midpoint " + format_number(mid) +
                    " of [lower, upper]: leave 'value' out, or give half_width");
      }
    } else {
      value = mid;
    }
    return 0.5 * (hi - lo);
  };

  Component c;
  try {
    if (dist == "normal") {
      if (t.contains("std_uncertainty")) {
        c = normal_component(non_negative("std_uncertainty", require("std_uncertainty")), dof);
      } else if (t.contains("expanded_uncertainty")) {
        const double big_u = non_negative("expanded_uncertainty", require("expanded_uncertainty"));
        c = normal_from_expanded(big_u, require("coverage_factor"), dof);
      } else {
        throw Error(
            "a normal distribution needs 'std_uncertainty', or 'expanded_uncertainty' "
            "and 'coverage_factor'",
            at(rd.file(), t.source(), path));
      }
    } else if (dist == "rectangular") {
      c = rectangular_component(half_width(std::sqrt(3.0)), dof);
    } else if (dist == "triangular") {
      c = triangular_component(half_width(std::sqrt(6.0)), dof);
    } else if (dist == "arcsine") {
      c = arcsine_component(half_width(std::sqrt(2.0)), dof);
    } else if (dist == "trapezoidal") {
      const double beta = require("beta");
      if (!(beta >= 0.0 && beta <= 1.0)) {
        rd.fail(*t.get("beta"), path + ".beta",
                "'beta' must lie in [0, 1], got " + format_number(beta));
      }
      c = trapezoidal_component(half_width(std::sqrt(6.0 / (1.0 + beta * beta))), beta, dof);
    } else if (dist == "student_t") {
      if (!t.contains("dof")) {
        throw Error("a student_t distribution needs 'dof'", at(rd.file(), t.source(), path));
      }
      c = student_t_component(non_negative("scale", require("scale")), dof);
    } else if (dist == "type_a") {
      if (is_component) {
        rd.fail(*dist_node, path + ".distribution",
                "a component cannot be type_a from samples: give its std_uncertainty and dof "
                "(the samples' mean belongs to the input's value)");
      }
      if (!has_samples) {
        throw Error("a type_a input needs 'samples'", at(rd.file(), t.source(), path));
      }
      if (t.contains("dof")) {
        rd.fail(*t.get("dof"), path + ".dof", "'dof' of a type_a input is n - 1 from its samples");
      }
      used.push_back("samples");
      const toml::node& sn = *t.get("samples");
      const toml::array* arr = sn.as_array();
      if (arr == nullptr) rd.fail(sn, path + ".samples", "'samples' must be an array of numbers");
      std::vector<double> obs;
      for (const toml::node& e : *arr) {
        if (!e.is_number() || !std::isfinite(*e.value<double>())) {
          rd.fail(e, path + ".samples", "every sample must be a finite number");
        }
        obs.push_back(*e.value<double>());
      }
      if (value) {
        rd.fail(*t.get("value"), path + ".value",
                "'value' of a type_a input is the mean of its samples: leave it out");
      }
      auto ta = type_a_component(obs);
      value = ta.mean;
      c = ta.component;
    } else {
      rd.fail(*dist_node, path + ".distribution",
              "unknown distribution '" + dist +
                  "': expected normal, rectangular, triangular, arcsine, student_t, trapezoidal "
                  "or type_a");
    }
  } catch (const Error& e) {
    if (e.where()) throw;
    throw Error(e.message(), at(rd.file(), t.source(), path));
  }
  for (auto key : kParameterKeys) {
    if (t.contains(key) && std::find(used.begin(), used.end(), key) == used.end()) {
      rd.fail(*t.get(key), path + "." + std::string(key),
              "'" + std::string(key) + "' does not apply to a " + dist + " distribution");
    }
  }
  if (has_samples && dist != "type_a") {
    rd.fail(*t.get("samples"), path + ".samples", "'samples' make a type_a input");
  }
  return c;
}

// A `unit` must be one UDUNITS-2 reads (with accelcal's g, unit.hpp).
units::Unit check_unit(const Reader& rd, const toml::table& t, const std::string& path,
                       const std::string& unit) {
  try {
    return units::Unit::parse(unit);
  } catch (const Error& e) {
    rd.fail(*t.get("unit"), path + ".unit", e.message());
  }
}

Input read_input(const Reader& rd, const std::string& name, const toml::node& node,
                 const toml::source_region& key_source) {
  const std::string path = "input." + name;
  if (!is_identifier(name) || name == "pi") {
    throw Error("input name '" + name +
                    "' cannot be used in equations: use letters, digits and '_', not starting "
                    "with a digit, and not 'pi'",
                at(rd.file(), key_source, path));
  }
  const toml::table& t = rd.table(node, path);
  rd.allow_only(t, path,
                {"value", "unit", "description", "distribution", "std_uncertainty",
                 "expanded_uncertainty", "coverage_factor", "half_width", "lower", "upper", "scale",
                 "dof", "beta", "samples", "component"});
  Input in;
  in.name = name;
  in.unit = rd.optional_string(t, "unit", path);
  check_unit(rd, t, path, in.unit);
  in.description = rd.optional_string(t, "description", path);
  std::optional<double> value = rd.optional_number(t, "value", path);

  if (t.contains("component")) {
    for (auto key : kParameterKeys) {
      if (t.contains(key)) {
        rd.fail(*t.get(key), path + "." + std::string(key),
                "an input with [[" + path +
                    ".component]] tables takes its uncertainty from them: "
                    "move '" +
                    std::string(key) + "' into a component");
      }
    }
    const toml::node& cn = *t.get("component");
    const toml::array* arr = cn.as_array();
    if (arr == nullptr || !arr->is_array_of_tables()) {
      rd.fail(cn, path + ".component", "write the components as [[" + path + ".component]] tables");
    }
    std::set<std::string> names;
    std::size_t index = 0;
    for (const toml::node& e : *arr) {
      ++index;
      const std::string cpath = path + ".component[" + std::to_string(index) + "]";
      const toml::table& ct = *e.as_table();
      rd.allow_only(
          ct, cpath,
          {"name", "description", "distribution", "std_uncertainty", "expanded_uncertainty",
           "coverage_factor", "half_width", "lower", "upper", "scale", "dof", "beta"});
      if (!ct.contains("name")) {
        throw Error("a component needs a 'name'", at(rd.file(), ct.source(), cpath));
      }
      const std::string cname = rd.string(ct, "name", cpath);
      if (!names.insert(cname).second) {
        rd.fail(*ct.get("name"), cpath + ".name", "component name '" + cname + "' is used twice");
      }
      std::optional<double> unused;
      auto comp = read_uncertainty(rd, ct, cpath, true, unused);
      if (!comp) {
        throw Error("component '" + cname +
                        "' has no uncertainty: give a distribution and its "
                        "parameters",
                    at(rd.file(), ct.source(), cpath));
      }
      comp->name = cname;
      in.components.push_back(*comp);
    }
  } else if (auto comp = read_uncertainty(rd, t, path, false, value)) {
    in.components.push_back(*comp);
  }
  if (!value) {
    throw Error("input '" + name + "' needs a 'value' (its estimate)",
                at(rd.file(), t.source(), path));
  }
  in.value = *value;
  return in;
}

// The samples of input `name` ([input.NAME].samples), empty when it has none.
std::vector<double> samples_of(const toml::table& root, const std::string& name) {
  std::vector<double> out;
  const toml::node* n = root.at_path("input")[name]["samples"].node();
  if (n == nullptr || !n->is_array()) return out;
  for (const toml::node& e : *n->as_array()) out.push_back(e.value<double>().value_or(NAN));
  return out;
}

// [JCGM100] eq. (17): r(q, w) = s(q, w) / (s(q) s(w)) of two inputs' means from one set of
// simultaneous observations (the k-th sample of each taken together).
double coefficient_from_samples(const Reader& rd, const toml::table& root, const Correlation& c,
                                const toml::table& t, const std::string& path) {
  const std::vector<double> q = samples_of(root, c.a);
  const std::vector<double> w = samples_of(root, c.b);
  if (q.empty() || w.empty() || q.size() != w.size()) {
    throw Error("give 'coefficient': it comes from the samples only when both '" + c.a + "' and '" +
                    c.b + "' have samples of one set of simultaneous observations (" +
                    std::to_string(q.size()) + " and " + std::to_string(w.size()) + " samples)",
                at(rd.file(), t.source(), path));
  }
  const double n = static_cast<double>(q.size());
  double mq = 0.0, mw = 0.0;
  for (std::size_t k = 0; k < q.size(); ++k) {
    mq += q[k] / n;
    mw += w[k] / n;
  }
  double sqw = 0.0, sqq = 0.0, sww = 0.0;
  for (std::size_t k = 0; k < q.size(); ++k) {
    sqw += (q[k] - mq) * (w[k] - mw);
    sqq += (q[k] - mq) * (q[k] - mq);
    sww += (w[k] - mw) * (w[k] - mw);
  }
  if (!(sqq > 0.0 && sww > 0.0)) {
    throw Error("the samples of '" + (sqq > 0.0 ? c.b : c.a) +
                    "' do not vary: no correlation coefficient follows from them",
                at(rd.file(), t.source(), path));
  }
  return sqw / std::sqrt(sqq * sww);
}

// Output k's equation, dimensionally checked, with unit conversions in place and converted to
// the output's unit; output_units[k] is set to that unit (the equation's own when none is
// declared). Outputs it uses are checked already (dependency order).
Expression checked_units(ModelFile& m, std::size_t k, const std::vector<units::Unit>& input_units,
                         std::vector<units::Unit>& output_units,
                         const std::map<std::string, std::size_t>& input_index,
                         const std::map<std::string, std::size_t>& output_index) {
  ModelOutput& o = m.outputs[k];
  std::vector<units::Unit> variable_units;
  for (const auto& name : o.expression.names()) {
    auto in = input_index.find(name);
    variable_units.push_back(in != input_index.end() ? input_units[in->second]
                                                     : output_units[output_index.at(name)]);
  }
  detail::UnitChecked c = detail::check_units(o.expression, variable_units, o.name, o.where);
  if (o.unit.empty()) {
    output_units[k] = c.unit;
    if (!c.unit.dimensionless()) o.unit = c.unit.text();
    return c.expression;
  }
  const units::Unit declared = units::Unit::parse(o.unit);
  output_units[k] = declared;
  if (!c.unit.commensurable(declared) ||
      ((c.unit.has_offset() || declared.has_offset()) && c.unit.text() != declared.text())) {
    throw Error("output '" + o.name + "' is declared in " + units::describe(declared) + " (" +
                    declared.definition() + "), but its equation gives " + units::describe(c.unit) +
                    " (" + c.unit.definition() + ")" + units::gram_hint(c.unit, declared),
                o.where);
  }
  const double f = c.unit.factor_to(declared);
  if (f == 1.0) return c.expression;
  std::vector<double> factors(c.expression.size(), 1.0);
  factors[static_cast<std::size_t>(c.expression.root())] = f;
  return c.expression.scaled(factors);
}

// Output references: a depth-first walk that reports the first cycle it meets.
void order_outputs(const std::vector<ModelOutput>& outputs,
                   const std::vector<std::vector<std::size_t>>& uses,
                   std::vector<std::size_t>& order) {
  std::vector<int> state(outputs.size(), 0);  // 0 new, 1 on the path, 2 done
  std::vector<std::size_t> path;
  std::function<void(std::size_t)> visit = [&](std::size_t k) {
    if (state[k] == 2) return;
    if (state[k] == 1) {
      std::string cycle;
      auto it = std::find(path.begin(), path.end(), k);
      for (; it != path.end(); ++it) cycle += outputs[*it].name + " -> ";
      cycle += outputs[k].name;
      throw Error("the outputs refer to each other in a cycle: " + cycle, outputs[k].where);
    }
    state[k] = 1;
    path.push_back(k);
    for (std::size_t u : uses[k]) visit(u);
    path.pop_back();
    state[k] = 2;
    order.push_back(k);
  };
  for (std::size_t k = 0; k < outputs.size(); ++k) visit(k);
}

// The top-level options (coverage, coverage_factor, truncate_dof, order, ...).
void read_options(const Reader& rd, const toml::table& root, PropagationOptions& options) {
  if (root.contains("coverage") && root.contains("coverage_factor")) {
    rd.fail(*root.get("coverage_factor"), "coverage_factor",
            "give either 'coverage' (a probability) or 'coverage_factor' (a fixed k), not both");
  }
  if (auto p = rd.optional_number(root, "coverage", "")) {
    if (!(*p > 0.0 && *p < 1.0)) {
      rd.fail(*root.get("coverage"), "coverage", "'coverage' must lie strictly between 0 and 1");
    }
    if (*p > kHighestCoverage) {
      rd.fail(*root.get("coverage"), "coverage",
              "'coverage' " + format_number(*p) +
                  " is too close to 1 (the coverage factor grows "
                  "without bound): give at most " +
                  format_number(kHighestCoverage));
    }
    options.coverage_probability = *p;
  }
  if (auto k = rd.optional_number(root, "coverage_factor", "")) {
    if (!(*k > 0.0))
      rd.fail(*root.get("coverage_factor"), "coverage_factor", "'coverage_factor' must be > 0");
    options.coverage_factor = *k;
  }
  if (const toml::node* n = root.get("truncate_dof")) {
    if (!n->is_boolean()) rd.fail(*n, "truncate_dof", "'truncate_dof' must be true or false");
    options.truncate_dof = *n->value<bool>();
  }
  if (const toml::node* n = root.get("order")) {
    if (!n->is_integer() || (*n->value<int64_t>() != 1 && *n->value<int64_t>() != 2)) {
      rd.fail(*n, "order", "'order' must be 1 or 2");
    }
    options.order = static_cast<int>(*n->value<int64_t>());
  }
  if (auto w = rd.optional_number(root, "second_order_warning", "")) {
    if (!(*w >= 0.0))
      rd.fail(*root.get("second_order_warning"), "second_order_warning", "must be >= 0");
    options.second_order_warning = *w;
  }
  if (root.contains("sort")) {
    const std::string s = rd.string(root, "sort", "");
    if (s == "file") {
      options.sort = PropagationOptions::Sort::file;
    } else if (s == "share") {
      options.sort = PropagationOptions::Sort::share;
    } else {
      rd.fail(*root.get("sort"), "sort", "'sort' must be \"file\" or \"share\"");
    }
  }
}

// [input.NAME] tables, in file order.
void read_inputs(const Reader& rd, const toml::table& root, ModelFile& m) {
  if (const toml::node* n = root.get("input")) {
    const toml::table& inputs = rd.table(*n, "input");
    // toml++ iterates keys in sorted order; the budget lists inputs as the file does.
    std::vector<std::pair<const toml::key*, const toml::node*>> in_file_order;
    for (auto&& [k, v] : inputs) in_file_order.emplace_back(&k, &v);
    std::stable_sort(in_file_order.begin(), in_file_order.end(), [](const auto& a, const auto& b) {
      return a.first->source().begin < b.first->source().begin;
    });
    for (const auto& [k, v] : in_file_order) {
      m.inputs.push_back(read_input(rd, std::string(k->str()), *v, k->source()));
    }
  }
}

// [[output]] tables: names, units and parsed equations (names not yet bound).
std::map<std::string, std::size_t> read_outputs(
    const Reader& rd, const toml::table& root, ModelFile& m,
    const std::map<std::string, std::size_t>& input_index) {
  const std::string& file_name = m.file;
  const toml::node* out_node = root.get("output");
  if (out_node == nullptr) {
    throw Error("no [[output]]: a model needs at least one output with a name and an equation",
                SourceLocation{file_name, 1, 1, "output"});
  }
  const toml::array* out_arr = out_node->as_array();
  if (out_arr == nullptr || !out_arr->is_array_of_tables() || out_arr->empty()) {
    rd.fail(*out_node, "output", "write the outputs as [[output]] tables");
  }
  std::map<std::string, std::size_t> output_index;
  std::size_t index = 0;
  for (const toml::node& e : *out_arr) {
    ++index;
    const std::string path = "output[" + std::to_string(index) + "]";
    const toml::table& t = *e.as_table();
    rd.allow_only(t, path, {"name", "unit", "equation", "description"});
    for (auto key : {"name", "equation"}) {
      if (!t.contains(key)) {
        throw Error("an output needs '" + std::string(key) + "'", at(file_name, t.source(), path));
      }
    }
    ModelOutput o;
    o.name = rd.string(t, "name", path);
    if (!is_identifier(o.name) || o.name == "pi") {
      rd.fail(*t.get("name"), path + ".name",
              "output name '" + o.name +
                  "' cannot be used in equations: use letters, digits and "
                  "'_', not starting with a digit");
    }
    if (input_index.count(o.name) != 0) {
      rd.fail(*t.get("name"), path + ".name", "output '" + o.name + "' has the name of an input");
    }
    if (!output_index.emplace(o.name, m.outputs.size()).second) {
      rd.fail(*t.get("name"), path + ".name", "output name '" + o.name + "' is used twice");
    }
    o.unit = rd.optional_string(t, "unit", path);
    if (!o.unit.empty()) check_unit(rd, t, path, o.unit);
    o.description = rd.optional_string(t, "description", path);
    o.equation = rd.string(t, "equation", path);
    const auto& src = t.get("equation")->source();
    // The text starts one column after the opening quote.
    o.where = SourceLocation{file_name, src.begin.line, src.begin.column + 1,
                             "output." + o.name + ".equation"};
    o.expression = Expression::parse(o.equation, o.where);
    m.outputs.push_back(std::move(o));
  }

  return output_index;
}

// Binds the equations' names: inputs by slot, other outputs by inlining them in dependency
// order, each equation dimensionally checked on the way; warns of inputs no output uses.
void bind_outputs(ModelFile& m, const std::map<std::string, std::size_t>& input_index,
                  const std::map<std::string, std::size_t>& output_index) {
  std::vector<std::vector<std::size_t>> uses(m.outputs.size());
  for (std::size_t k = 0; k < m.outputs.size(); ++k) {
    const Expression& e = m.outputs[k].expression;
    for (std::size_t v = 0; v < e.names().size(); ++v) {
      const std::string& name = e.names()[v];
      if (input_index.count(name) != 0) continue;
      auto it = output_index.find(name);
      if (it == output_index.end()) {
        SourceLocation loc = m.outputs[k].where;
        loc.column += e.name_column(v) - 1;
        throw Error("undefined name '" + name + "' in the equation of output '" +
                        m.outputs[k].name + "' (column " + std::to_string(e.name_column(v)) +
                        "): not an input or an output",
                    loc);
      }
      uses[k].push_back(it->second);
    }
  }
  std::vector<std::size_t> order;
  order_outputs(m.outputs, uses, order);
  std::vector<std::string> input_names;
  for (const auto& in : m.inputs) input_names.push_back(in.name);
  std::vector<Expression> bound(m.outputs.size());
  std::vector<units::Unit> output_units(m.outputs.size());
  // Each input's unit parsed once (read_input checked that it parses).
  std::vector<units::Unit> input_units;
  for (const auto& in : m.inputs) input_units.push_back(units::Unit::parse(in.unit));
  for (std::size_t k : order) {
    const Expression e = checked_units(m, k, input_units, output_units, input_index, output_index);
    std::vector<int> slots(e.names().size(), -1);
    std::vector<const Expression*> replace(e.names().size(), nullptr);
    for (std::size_t v = 0; v < e.names().size(); ++v) {
      auto in = input_index.find(e.names()[v]);
      if (in != input_index.end()) {
        slots[v] = static_cast<int>(in->second);
      } else {
        replace[v] = &bound[output_index.at(e.names()[v])];
      }
    }
    bound[k] = e.substitute(slots, replace, input_names);
  }
  std::vector<bool> used(m.inputs.size(), false);
  for (std::size_t k = 0; k < m.outputs.size(); ++k) {
    m.outputs[k].expression = std::move(bound[k]);
    for (const auto& node : m.outputs[k].expression.nodes()) {
      if (node.op == Op::variable) used[static_cast<std::size_t>(node.var)] = true;
    }
  }
  for (std::size_t i = 0; i < m.inputs.size(); ++i) {
    if (!used[i])
      m.warnings.push_back("input '" + m.inputs[i].name + "' is not used by any output");
  }
}

// [[correlation]] tables, checked for a positive semi-definite matrix.
void read_correlations(const Reader& rd, const toml::table& root, ModelFile& m,
                       const std::map<std::string, std::size_t>& input_index) {
  const std::string& file_name = m.file;
  if (const toml::node* n = root.get("correlation")) {
    const toml::array* arr = n->as_array();
    if (arr == nullptr || !arr->is_array_of_tables()) {
      rd.fail(*n, "correlation", "write the correlations as [[correlation]] tables");
    }
    std::size_t ci = 0;
    for (const toml::node& e : *arr) {
      ++ci;
      const std::string path = "correlation[" + std::to_string(ci) + "]";
      const toml::table& t = *e.as_table();
      rd.allow_only(t, path, {"inputs", "coefficient", "joint_sample"});
      if (!t.contains("inputs")) {
        throw Error(
            "a correlation needs 'inputs' (two names), and 'coefficient' unless both "
            "inputs have samples of one set of simultaneous observations",
            at(file_name, t.source(), path));
      }
      const toml::node& names = *t.get("inputs");
      const toml::array* pair = names.as_array();
      if (pair == nullptr || pair->size() != 2 || !(*pair)[0].is_string() ||
          !(*pair)[1].is_string()) {
        rd.fail(names, path + ".inputs",
                "'inputs' must be two input names, e.g. [\"E90\", \"E270\"]");
      }
      Correlation c{*(*pair)[0].value<std::string>(), *(*pair)[1].value<std::string>(), 0.0};
      for (const auto& nm : {c.a, c.b}) {
        if (input_index.count(nm) == 0)
          rd.fail(names, path + ".inputs", "'" + nm + "' is not an input");
      }
      if (t.contains("coefficient")) {
        c.coefficient = rd.number(t, "coefficient", path);
      } else if (c.a != c.b) {
        c.coefficient = coefficient_from_samples(rd, root, c, t, path);
        c.joint_sample = true;  // samples of one set of simultaneous observations
      }
      if (c.a == c.b) rd.fail(names, path + ".inputs", "an input cannot be correlated with itself");
      if (!(std::abs(c.coefficient) <= 1.0)) {
        rd.fail(*t.get("coefficient"), path + ".coefficient",
                "'coefficient' must lie in [-1, 1], got " + format_number(c.coefficient));
      }
      if (const toml::node* j = t.get("joint_sample")) {
        if (!j->is_boolean()) {
          rd.fail(*j, path + ".joint_sample",
                  "'joint_sample' is true (the inputs come from one set of simultaneous "
                  "observations) or false (they were evaluated apart)");
        }
        c.joint_sample = *j->value<bool>();
      }
      m.correlations.push_back(c);
    }
    try {
      correlation_matrix(m.inputs, m.correlations);
    } catch (const Error& e) {
      throw Error(e.message(), at(file_name, n->source(), "correlation"));
    }
  }
}

}  // namespace

ModelFunction ModelFile::function() const {
  auto expressions = std::make_shared<std::vector<Expression>>();
  for (const auto& o : outputs) expressions->push_back(o.expression);
  return ModelFunction(outputs.size(), [expressions](auto x) {
    using T = std::remove_cv_t<typename decltype(x)::element_type>;
    std::vector<T> y;
    y.reserve(expressions->size());
    for (const auto& e : *expressions) y.push_back(e.template evaluate<T>(x));
    return y;
  });
}

std::vector<std::string> ModelFile::output_names() const {
  std::vector<std::string> v;
  for (const auto& o : outputs) v.push_back(o.name);
  return v;
}

std::vector<std::string> ModelFile::output_units() const {
  std::vector<std::string> v;
  for (const auto& o : outputs) v.push_back(o.unit);
  return v;
}

ModelFile parse_model_file(std::string_view text, const std::string& file_name) {
  const Reader rd(file_name);
  const toml::table root = rd.parse(text);
  rd.allow_only(root, "the model file",
                {"title", "description", "coverage", "coverage_factor", "truncate_dof", "order",
                 "second_order_warning", "sort", "output", "input", "correlation"});
  ModelFile m;
  m.file = file_name;
  m.title = rd.optional_string(root, "title", "");
  m.description = rd.optional_string(root, "description", "");
  read_options(rd, root, m.options);
  read_inputs(rd, root, m);
  std::map<std::string, std::size_t> input_index;
  for (std::size_t i = 0; i < m.inputs.size(); ++i) input_index[m.inputs[i].name] = i;
  const auto output_index = read_outputs(rd, root, m, input_index);
  bind_outputs(m, input_index, output_index);
  read_correlations(rd, root, m, input_index);
  return m;
}

ModelFile read_model_file(const std::string& path) {
  return parse_model_file(file::read_text(path), path);
}

}  // namespace accelcal::uncertainty
