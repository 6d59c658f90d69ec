#include "accelcal/design/design_text.hpp"

#include <fmt/format.h>

#include <string>

#include "accelcal/io/table.hpp"

namespace accelcal::design {

namespace {

// K1 also in ppm of the unit's expected value, which is how targets for it are usually set.
std::string with_ppm(double v, const Prediction& p, const DesignSpec& spec) {
  std::string s = fmt::format("{:.4g}", v);
  if (p.coefficient == model::Coefficient::k1) {
    s += fmt::format(" ({:.3g} ppm)", k1_ppm(v, spec));
  }
  return s;
}

void print_design(std::ostream& out, const Design& d, const DesignSpec& spec) {
  out << fmt::format(
      "  mounting    {}\n  positions   {} ({} deg)\n  readings    {} a position, {} run{}\n  DMM   "
      "      {} {} at "
      "{:g} "
      "NPLC\n  resistor    {}\n  level       {}\n  encoder     {}\n  time        {:.1f} min at the "
      "station ({:.1f} min a run)\n  fitted      {}\n\n",
      d.settings.mounting ? std::string(model::code(*d.settings.mounting)) : "the plan's",
      d.position_set, fmt::join(d.positions_deg, ", "), d.samples, d.runs, d.runs == 1 ? "" : "s",
      d.settings.dmm_range, d.settings.dmm_interval, d.settings.nplc, d.settings.resistor_name,
      d.settings.level_name, d.settings.encoder_name, d.total_time_s / 60.0, d.run_time_s / 60.0,
      fmt::join(d.fitted_terms, ", "));
  io::Table t;
  t.column("coefficient", io::Align::left)
      .column("u systematic")
      .column("u random/run")
      .column("k")
      .column("U predicted")
      .column("target")
      .column("met", io::Align::left)
      .column("largest systematic component", io::Align::left)
      .column("unit", io::Align::left);
  for (const auto& p : d.predictions) {
    t.row({p.name, fmt::format("{:.3g}", p.u_systematic), fmt::format("{:.3g}", p.u_random_run),
           fmt::format("{:.2f}", p.coverage_factor), with_ppm(p.expanded, p, spec),
           with_ppm(p.target, p, spec), p.met() ? "yes" : "no",
           fmt::format("{} ({:.3g})", p.dominant.name, p.dominant.std_uncertainty), p.unit});
  }
  io::print_text(out, t);
}

void print_pareto(std::ostream& out, const DesignResult& r) {
  out << "\nU against station time (each line cheaper than the next and further from the "
         "targets; worst U/target over the targets)\n";
  io::Table t;
  t.column("time (min)")
      .column("worst U/target")
      .column("positions", io::Align::left)
      .column("readings")
      .column("runs")
      .column("DMM", io::Align::left)
      .column("resistor", io::Align::left);
  for (const auto& d : r.pareto) {
    t.row({fmt::format("{:.1f}", d.total_time_s / 60.0), fmt::format("{:.3f}", d.worst_ratio()),
           d.position_set, std::to_string(d.samples), std::to_string(d.runs),
           fmt::format("{} {} {:g} NPLC", d.settings.dmm_range, d.settings.dmm_interval,
                       d.settings.nplc),
           d.settings.resistor_name});
  }
  io::print_text(out, t);
}

void print_verification(std::ostream& out, const VerifyResult& v) {
  out << fmt::format(
      "\nChecked by simulation: {} campaigns on the simulated station, instruments drawn from "
      "their specifications\n",
      v.campaigns);
  io::Table t;
  t.column("coefficient", io::Align::left)
      .column("mean error")
      .column("spread (s)")
      .column("u predicted")
      .column("coverage of predicted U")
      .column("coverage of stated U")
      .column("unit", io::Align::left);
  for (const auto& c : v.coefficients) {
    t.row(
        {c.name, fmt::format("{:.3g}", c.mean_error), fmt::format("{:.3g}", c.spread),
         fmt::format("{:.3g}", c.predicted_u),
         fmt::format("{:.3f} ± {:.3f} ({} of {})", c.coverage, c.coverage_u, c.within, v.campaigns),
         fmt::format("{:.3f}", c.coverage_stated), c.unit});
  }
  io::print_text(out, t);
  out << fmt::format(
      "  (U is meant to cover {:g} %; ± is the binomial standard uncertainty of the fraction)\n",
      v.coverage_probability * 100.0);
}

}  // namespace

bool print_design_result(std::ostream& out, const DesignSpec& spec, const DesignResult& r,
                         const std::optional<VerifyResult>& verified) {
  out << "accelcal design: " << spec.file << (spec.title.empty() ? "" : "\n  " + spec.title)
      << "\n  station: " << spec.plan_file << "; " << r.candidates
      << " candidate designs evaluated\n";
  for (const auto& n : r.notes) out << "  left out: " << n << '\n';
  for (const auto& u : r.unreachable) out << "\n" << u.message << '\n';
  if (!r.chosen) {
    out << "\nNo design: " << r.reason << '\n';
    if (!r.pareto.empty()) print_pareto(out, r);
    return false;
  }
  out << "\nThe cheapest design that meets every target\n";
  print_design(out, *r.chosen, spec);
  print_pareto(out, r);
  if (verified) print_verification(out, *verified);
  return true;
}

}  // namespace accelcal::design
