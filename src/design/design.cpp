#include "accelcal/design/design.hpp"

#include <fmt/format.h>
#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "accelcal/core/check.hpp"
#include "accelcal/core/units.hpp"
#include "predict.hpp"
#include "toml_reader.hpp"

namespace accelcal::design {

namespace {

// One instrument configuration of the search: its settings and the plan they make.
struct Config {
  Settings settings;
  calibration::Plan plan;
};

// One evaluated (configuration, position set, NPLC, samples, runs): what the front and the
// choice compare, before it is made a Design.
struct Evaluated {
  std::size_t config = 0;
  std::size_t position_set = 0;
  double nplc = 0.0;
  int samples = 0;
  int runs = 0;
  double total_time_s = 0.0;
  double worst_ratio = 0.0;
};

toml::table spec_plan_table(const DesignSpec& spec) {
  return accelcal::detail::TomlReader(spec.plan_file).parse(spec.plan_text);
}

// The spec's plan with `s` in it: the DMM's range, interval and NPLC (when chosen: > 0), the
// resistor's, level's and encoder's tables.
toml::table configured_plan(const DesignSpec& spec, const Settings& s) {
  toml::table t = spec_plan_table(spec);
  toml::table* dmm = t["dmm"].as_table();
  if (dmm == nullptr)
    throw Error("the plan has no [dmm]", SourceLocation{spec.plan_file, 0, 0, "dmm"});
  if (s.mounting) t.insert_or_assign("mounting", std::string(model::code(*s.mounting)));
  dmm->insert_or_assign("range", s.dmm_range);
  dmm->insert_or_assign("interval", s.dmm_interval);
  if (s.nplc > 0.0) dmm->insert_or_assign("nplc", s.nplc);
  auto replace = [&](const char* key, const std::vector<TableOption>& options, std::size_t i) {
    if (options.empty()) return;
    t.insert_or_assign(key, accelcal::detail::TomlReader(spec.file).parse(options.at(i).toml));
  };
  replace("resistor", spec.candidates.resistors, s.resistor);
  replace("level", spec.candidates.levels, s.level);
  replace("encoder", spec.candidates.encoders, s.encoder);
  return t;
}

// TOML with numbers as people write them (0.95, not 0.94999999999999996): every value written
// here is one a plan states to a few digits.
std::string text_of(const toml::table& t) {
  std::ostringstream os;
  os << toml::toml_formatter(
      t, toml::toml_formatter::default_flags | toml::format_flags::relaxed_float_precision);
  return os.str() + "\n";
}

calibration::Plan plan_of(const DesignSpec& spec, const Settings& s,
                          const calibration::Catalogue& catalogue) {
  return calibration::parse_plan(text_of(configured_plan(spec, s)), spec.plan_file, catalogue);
}

// A candidate that does not make a plan, said at the candidate's place in the spec (the plan
// made from it is text of the design's own, whose lines are nobody's).
[[noreturn]] void refuse_candidate(const DesignSpec& spec, const Settings& s, const Error& e) {
  const std::string field = e.where() ? e.where()->field : "";
  const Candidates& c = spec.candidates;
  auto option = [&](const char* key, const std::vector<TableOption>& o, std::size_t i) {
    throw Error(fmt::format("the {} '{}' does not make a plan with {}: {}", key, o.at(i).name,
                            spec.plan_file, e.message()),
                o.at(i).where);
  };
  if (field.starts_with("resistor") && !c.resistors.empty())
    option("resistor", c.resistors, s.resistor);
  if (field.starts_with("level") && !c.levels.empty()) option("level", c.levels, s.level);
  if (field.starts_with("encoder") && !c.encoders.empty()) option("encoder", c.encoders, s.encoder);
  SourceLocation where = c.where;
  where.field = "candidates";
  throw Error(fmt::format("the DMM's {} range on its {} specification does not make a plan with "
                          "{}: {}",
                          s.dmm_range, s.dmm_interval, spec.plan_file, e.message()),
              where);
}

std::vector<Config> configurations(const DesignSpec& spec,
                                   const calibration::Catalogue& catalogue) {
  // The plan as written first: its own errors at its own lines.
  (void)calibration::parse_plan(spec.plan_text, spec.plan_file, catalogue);
  const toml::table base = spec_plan_table(spec);
  const auto* dmm = base["dmm"].as_table();
  auto plan_string = [&](const char* key) {
    const auto* n = dmm == nullptr ? nullptr : dmm->get(key);
    return n != nullptr && n->is_string() ? *n->value<std::string>() : std::string();
  };
  std::vector<std::string> ranges = spec.candidates.dmm_ranges;
  if (ranges.empty()) ranges.push_back(plan_string("range"));
  std::vector<std::string> intervals = spec.candidates.dmm_intervals;
  if (intervals.empty()) intervals.push_back(plan_string("interval"));
  auto count = [](const std::vector<TableOption>& o) { return std::max<std::size_t>(1, o.size()); };
  auto name = [](const std::vector<TableOption>& o, std::size_t i) {
    return o.empty() ? std::string("the plan's") : o[i].name;
  };
  const Candidates& c = spec.candidates;
  std::vector<std::optional<model::Mounting>> mountings(c.mountings.begin(), c.mountings.end());
  if (mountings.empty()) mountings.push_back(std::nullopt);
  std::vector<Config> out;
  for (const auto& mounting : mountings) {
    for (const auto& range : ranges) {
      for (const auto& interval : intervals) {
        for (std::size_t r = 0; r < count(c.resistors); ++r) {
          for (std::size_t l = 0; l < count(c.levels); ++l) {
            for (std::size_t e = 0; e < count(c.encoders); ++e) {
              Settings s{mounting,
                         range,
                         interval,
                         0.0,
                         r,
                         l,
                         e,
                         name(c.resistors, r),
                         name(c.levels, l),
                         name(c.encoders, e)};
              try {
                out.push_back({s, plan_of(spec, s, catalogue)});
                out.back().settings.mounting = out.back().plan.mounting;
              } catch (const Error& error) {
                refuse_candidate(spec, s, error);
              }
            }
          }
        }
      }
    }
  }
  return out;
}

bool on_grid(double angle, double step) {
  if (step <= 0.0) return true;
  const double q = angle / step;
  return std::abs(q - std::round(q)) <= 1e-9 * std::max(1.0, std::abs(q));
}

// A position set and how its runs are fitted: with the largest set of terms it identifies, or
// with the four-point model's terms (and the wanted ones), which depend on the mounting.
struct PositionChoice {
  std::vector<double> positions;
  bool four_point_model = false;
  std::string name;
};

std::string position_set_name(int count) {
  return count == 4 ? "four-point" : fmt::format("{} equally spaced", count);
}

// The four-point model's terms for the mounting, with the wanted ones the model lacks.
std::vector<model::Coefficient> four_point_terms(const DesignSpec& spec,
                                                 const calibration::Plan& plan) {
  using C = model::Coefficient;
  std::vector<C> t{
      C::k1, C::k0,
      plan.mounting == model::Mounting::output_axis_along_head ? C::delta_o : C::delta_p, C::k2};
  for (const Target& target : spec.targets) {
    if (std::find(t.begin(), t.end(), target.coefficient) == t.end()) {
      t.push_back(target.coefficient);
    }
  }
  return t;
}

std::string terms_text(const std::vector<model::Coefficient>& terms) {
  std::string s;
  for (auto t : terms) s += (s.empty() ? "" : ", ") + std::string(model::info(t).name);
  return s;
}

// Each position count on the head's steps: the four-point tumble, or N equally spaced fitted
// with the largest set they identify and with the four-point model's terms (and the wanted).
// Equally spaced: for trigonometric fitting of degree d (the static model is one of degree 3
// in the indexing angle) N >= 2d + 1 equally spaced positions are D-optimal among designs of N
// positions ([Pukelsheim1993] ch. 9), whatever the parametrisation.
std::vector<PositionChoice> position_choices(const DesignSpec& spec,
                                             std::vector<std::string>& notes) {
  std::vector<PositionChoice> out;
  for (int count : spec.candidates.position_counts) {
    std::vector<double> p = position_set(count);
    if (!std::all_of(p.begin(), p.end(),
                     [&](double a) { return on_grid(a, spec.limits.angle_step_deg); })) {
      notes.push_back(fmt::format("{}: not on the head's {} deg steps", position_set_name(count),
                                  spec.limits.angle_step_deg));
      continue;
    }
    if (count == 4) {
      out.push_back({p, false, position_set_name(count)});
      continue;
    }
    out.push_back({p, false, position_set_name(count) + ", the terms they identify"});
    out.push_back({p, true, position_set_name(count) + ", fitting the four-point model's terms"});
  }
  return out;
}

// The cheapest runs meeting every target for one candidate, or max_runs when none does.
int runs_needed(const DesignSpec& spec, const Config& c,
                const std::vector<detail::TargetParts>& parts, double noise_V) {
  for (int n = 1; n <= spec.candidates.max_runs; ++n) {
    bool all = true;
    for (std::size_t i = 0; i < spec.targets.size() && all; ++i) {
      all = detail::predict(spec.targets[i], parts[i], noise_V, n, spec, c.plan).met();
    }
    if (all) return n;
  }
  return spec.candidates.max_runs;
}

double worst_ratio_of(const DesignSpec& spec, const Config& c,
                      const std::vector<detail::TargetParts>& parts, double noise_V, int runs) {
  double worst = 0.0;
  for (std::size_t i = 0; i < spec.targets.size(); ++i) {
    const Prediction p = detail::predict(spec.targets[i], parts[i], noise_V, runs, spec, c.plan);
    worst = std::max(worst, p.expanded / p.target);
  }
  return worst;
}

// Time against the worst ratio: sorted by time, each kept only if it beats every cheaper one.
std::vector<Evaluated> pareto_front(std::vector<Evaluated> all, std::size_t limit) {
  std::sort(all.begin(), all.end(), [](const Evaluated& a, const Evaluated& b) {
    return a.total_time_s != b.total_time_s ? a.total_time_s < b.total_time_s
                                            : a.worst_ratio < b.worst_ratio;
  });
  std::vector<Evaluated> front;
  double best = std::numeric_limits<double>::infinity();
  for (const auto& e : all) {
    if (e.worst_ratio < best * (1.0 - 1e-12)) {
      front.push_back(e);
      best = e.worst_ratio;
    }
  }
  if (front.size() > limit) {
    // Keep the cheapest and the best, and thin the rest evenly.
    std::vector<Evaluated> thinned;
    for (std::size_t i = 0; i < limit; ++i) {
      thinned.push_back(front[i * (front.size() - 1) / (limit - 1)]);
    }
    front = std::move(thinned);
  }
  return front;
}

}  // namespace

double Design::worst_ratio() const {
  double w = 0.0;
  for (const auto& p : predictions) w = std::max(w, p.expanded / p.target);
  return w;
}

void DesignOptions::validate() const {
  if (pareto_limit < 2) throw Error("pareto_limit must be at least 2");
}

double k1_ppm(double value, const DesignSpec& spec) {
  const double k1 = spec.unit.coefficients.k1_A_per_g * model::info(model::Coefficient::k1).from_si;
  return value / k1 * 1e6;
}

std::vector<double> position_set(int count) {
  if (count == 4) return {0.0, 90.0, 180.0, 270.0};
  std::vector<double> out;
  for (int i = 0; i < count; ++i) out.push_back(360.0 * i / count);
  return out;
}

double run_time_s(const Costs& c, const std::vector<double>& positions_deg, int samples,
                  double nplc) {
  // A run starts where the last one ended: the head goes back to the first position.
  double travel = std::abs(positions_deg.back() - positions_deg.front());
  for (std::size_t i = 1; i < positions_deg.size(); ++i) {
    travel += std::abs(positions_deg[i] - positions_deg[i - 1]);
  }
  const double reading_s = nplc / c.line_hz + c.reading_overhead_s;
  const double per_position = c.head_settle_s + c.settle_s + samples * reading_s;
  return c.run_setup_s + travel / c.head_rate_deg_per_s +
         static_cast<double>(positions_deg.size()) * per_position;
}

namespace {

// The search over every candidate: the budget of each configuration and position set once,
// then the readings, NPLC and runs on top of it.
class Search {
 public:
  Search(const DesignSpec& spec, const calibration::Catalogue& catalogue,
         std::vector<std::string>& notes)
      : spec_(spec),
        configs_(configurations(spec, catalogue)),
        sets_(position_choices(spec, notes)),
        nplcs_(spec.candidates.nplc.empty()
                   ? std::vector<double>{configs_.front().plan.dmm_nplc.value_or(10.0)}
                   : spec.candidates.nplc) {
    budgets(notes);
  }

  // Each target no design meets with runs without end (its systematic part), and why.
  std::vector<UnreachableTarget> unreachable() const {
    std::vector<UnreachableTarget> out;
    for (std::size_t i = 0; i < spec_.targets.size(); ++i) {
      UnreachableTarget best = lowest(i);
      if (best.lowest > spec_.targets[i].expanded && std::isfinite(best.lowest)) {
        describe(spec_.targets[i], best);
        out.push_back(best);
      }
    }
    return out;
  }

  // Every candidate within the limits, up to the runs that meet every target.
  std::vector<Evaluated> evaluate() const {
    std::vector<Evaluated> all;
    for (std::size_t c = 0; c < configs_.size(); ++c) {
      for (std::size_t s = 0; s < sets_.size(); ++s) {
        if (!parts_[c][s].usable) continue;
        for (double nplc : nplcs_) {
          for (int samples : spec_.candidates.samples) add_runs(c, s, nplc, samples, all);
        }
      }
    }
    return all;
  }

  Design make(const Evaluated& e) const {
    const Config& c = configs_[e.config];
    const PositionChoice& set = sets_[e.position_set];
    const auto& p = parts_[e.config][e.position_set];
    Design d;
    d.settings = c.settings;
    d.settings.nplc = e.nplc;
    d.positions_deg = set.positions;
    d.fit_terms = terms_of(e.config, e.position_set);
    d.position_set = d.fit_terms.empty()
                         ? set.name
                         : position_set_name(static_cast<int>(set.positions.size())) +
                               ", fitting " + terms_text(d.fit_terms);
    d.nominal_output_V =
        spec_.unit.coefficients.k1_A_per_g * c.plan.resistor_ohm * c.plan.gravity.value_g();
    d.samples = e.samples;
    d.runs = e.runs;
    d.run_time_s = run_time_s(spec_.costs, d.positions_deg, e.samples, e.nplc);
    d.total_time_s = e.total_time_s;
    d.fitted_terms = p.fitted_terms;
    const double noise = detail::position_noise_V(spec_, c.plan, e.nplc, e.samples);
    for (std::size_t i = 0; i < spec_.targets.size(); ++i) {
      d.predictions.push_back(
          detail::predict(spec_.targets[i], p.targets[i], noise, e.runs, spec_, c.plan));
    }
    return d;
  }

 private:
  // parts_[config][set]: the budget split at each configuration and position set; a set that
  // gives the same fit as the one before it at the same positions is left out.
  void budgets(std::vector<std::string>& notes) {
    parts_.resize(configs_.size());
    for (std::size_t c = 0; c < configs_.size(); ++c) {
      for (std::size_t s = 0; s < sets_.size(); ++s) {
        const PositionChoice& set = sets_[s];
        parts_[c].push_back(
            detail::position_set_parts(spec_, configs_[c].plan, set.positions, terms_of(c, s)));
        auto& p = parts_[c].back();
        if (p.usable && s > 0 && sets_[s - 1].positions == set.positions &&
            parts_[c][s - 1].usable && parts_[c][s - 1].fitted_terms == p.fitted_terms) {
          p.usable = false;
          continue;
        }
        const std::string note = fmt::format("{}: {}", set.name, p.reason);
        if (!p.usable && std::find(notes.begin(), notes.end(), note) == notes.end()) {
          notes.push_back(note);
        }
      }
    }
  }

  std::vector<model::Coefficient> terms_of(std::size_t config, std::size_t set) const {
    return sets_[set].four_point_model ? four_point_terms(spec_, configs_[config].plan)
                                       : std::vector<model::Coefficient>{};
  }

  UnreachableTarget lowest(std::size_t i) const {
    UnreachableTarget best;
    best.lowest = std::numeric_limits<double>::infinity();
    for (std::size_t c = 0; c < configs_.size(); ++c) {
      for (std::size_t s = 0; s < sets_.size(); ++s) {
        const auto& p = parts_[c][s];
        if (!p.usable) continue;
        const Prediction at_infinity =
            detail::predict(spec_.targets[i], p.targets[i], 0.0, 1 << 30, spec_, configs_[c].plan);
        if (at_infinity.expanded < best.lowest) {
          best.lowest = at_infinity.expanded;
          best.settings = configs_[c].settings;
          best.position_set = sets_[s].name;
          best.limiting = p.targets[i].dominant;
        }
      }
    }
    return best;
  }

  void describe(const Target& t, UnreachableTarget& best) const {
    const model::CoefficientInfo& info = model::info(t.coefficient);
    best.coefficient = t.coefficient;
    best.name = std::string(info.name);
    best.unit = std::string(info.unit);
    best.target = t.expanded;
    // K1 also in ppm of the unit's value, as its targets are usually set.
    auto in_unit = [&](double v) {
      std::string text = fmt::format("{:.3g} {}", v, best.unit);
      if (t.coefficient == model::Coefficient::k1) {
        text += fmt::format(" ({:.3g} ppm)", k1_ppm(v, spec_));
      }
      return text;
    };
    best.message = fmt::format(
        "U({}) is bounded below by {} (u = {}): no design reaches less than {} (the target is "
        "{}); best with DMM {} {}, resistor {}, {}",
        best.name, best.limiting.name, in_unit(best.limiting.std_uncertainty), in_unit(best.lowest),
        t.as_given, best.settings.dmm_range, best.settings.dmm_interval,
        best.settings.resistor_name, best.position_set);
  }

  void add_runs(std::size_t c, std::size_t s, double nplc, int samples,
                std::vector<Evaluated>& all) const {
    const auto& p = parts_[c][s];
    const double noise = detail::position_noise_V(spec_, configs_[c].plan, nplc, samples);
    const double one_run = run_time_s(spec_.costs, sets_[s].positions, samples, nplc);
    const int needed = runs_needed(spec_, configs_[c], p.targets, noise);
    for (int n = 1; n <= needed; ++n) {
      const double total = one_run * n;
      if (spec_.limits.max_time_s && total > *spec_.limits.max_time_s) break;
      all.push_back(
          {c, s, nplc, samples, n, total, worst_ratio_of(spec_, configs_[c], p.targets, noise, n)});
    }
  }

  const DesignSpec& spec_;
  std::vector<Config> configs_;
  std::vector<PositionChoice> sets_;
  std::vector<double> nplcs_;
  std::vector<std::vector<detail::PositionSetParts>> parts_;
};

std::string no_design_reason(const DesignSpec& spec, const DesignResult& r) {
  if (!r.unreachable.empty()) {
    return fmt::format("{} of the targets cannot be met at any cost (unreachable)",
                       r.unreachable.size());
  }
  if (r.candidates == 0) {
    return "no candidate is usable: every position set or range was left out (notes)";
  }
  return fmt::format("no candidate meets every target within {} runs{}", spec.candidates.max_runs,
                     spec.limits.max_time_s
                         ? fmt::format(" and {:.3g} h", *spec.limits.max_time_s / 3600.0)
                         : std::string());
}

}  // namespace

DesignResult design_campaign(const DesignSpec& spec, const calibration::Catalogue& catalogue,
                             const DesignOptions& options) {
  options.validate();
  DesignResult result;
  const Search search(spec, catalogue, result.notes);
  result.unreachable = search.unreachable();
  const std::vector<Evaluated> all = search.evaluate();
  result.candidates = all.size();
  for (const auto& e : pareto_front(all, options.pareto_limit)) {
    result.pareto.push_back(search.make(e));
  }
  const Evaluated* cheapest = nullptr;
  for (const auto& e : all) {
    if (e.worst_ratio <= 1.0 && (cheapest == nullptr || e.total_time_s < cheapest->total_time_s)) {
      cheapest = &e;
    }
  }
  if (cheapest != nullptr) {
    result.chosen = search.make(*cheapest);
  } else {
    result.reason = no_design_reason(spec, result);
  }
  return result;
}

std::string plan_text(const DesignSpec& spec, const Design& d) {
  toml::table t = configured_plan(spec, d.settings);
  t.insert_or_assign("nominal_output_V", d.nominal_output_V);
  toml::array positions;
  for (double a : d.positions_deg) positions.push_back(a);
  const auto* mounting = t.get("mounting");
  toml::table sequence;
  sequence.insert_or_assign("unit", spec.unit_serial);
  sequence.insert_or_assign("positions_deg", positions);
  sequence.insert_or_assign("order", "forward");
  if (mounting != nullptr && mounting->is_string()) {
    sequence.insert_or_assign("mounting", *mounting->value<std::string>());
  }
  sequence.insert_or_assign("settle_s", spec.costs.settle_s);
  sequence.insert_or_assign("samples", d.samples);
  sequence.insert_or_assign("runs", d.runs);
  t.insert_or_assign("sequence", std::move(sequence));
  t.insert_or_assign("title", (spec.title.empty() ? std::string("Designed campaign") : spec.title) +
                                  ": " + d.position_set + ", " + std::to_string(d.runs) + " runs");
  if (!d.fit_terms.empty()) {
    toml::array terms;
    for (auto term : d.fit_terms) terms.push_back(std::string(model::info(term).name));
    toml::table fit;
    fit.insert_or_assign("terms", std::move(terms));
    t.insert_or_assign("fit", std::move(fit));
  }
  std::string head = fmt::format(
      "# Designed by `accelcal design {}`: {}, {} readings a position, {} runs, DMM {} {} at "
      "{} NPLC, resistor {}.\n# Station time {:.1f} min. Predicted U:",
      spec.file, d.position_set, d.samples, d.runs, d.settings.dmm_range, d.settings.dmm_interval,
      d.settings.nplc, d.settings.resistor_name, d.total_time_s / 60.0);
  for (const auto& p : d.predictions) {
    head += fmt::format(" {} {:.4g} {} (target {:.4g});", p.name, p.expanded, p.unit, p.target);
  }
  return head + "\n" + text_of(t);
}

calibration::Plan design_plan(const DesignSpec& spec, const Design& d,
                              const calibration::Catalogue& catalogue) {
  return calibration::parse_plan(plan_text(spec, d), spec.plan_file, catalogue);
}

}  // namespace accelcal::design
