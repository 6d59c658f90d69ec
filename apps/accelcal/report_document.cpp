#include "report_document.hpp"

#include "accelcal/core/file.hpp"

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <fstream>

#include "accelcal/core/error.hpp"
#include "accelcal/core/file.hpp"
#include "accelcal/report/certificate.hpp"
#include "accelcal/store/store.hpp"
#include "budget_report.hpp"
#include "fit_output.hpp"
#include "tumble_fit.hpp"

#ifndef ACCELCAL_VERSION
#define ACCELCAL_VERSION "unknown"
#endif

namespace accelcal::cli {

ReportJson report_document(ReportParts parts) {
  std::vector<std::string> units;
  for (const auto& f : parts.fit["fits"]) {
    const auto u = f.value("unit", std::string());
    if (std::find(units.begin(), units.end(), u) == units.end()) units.push_back(u);
  }
  std::string list;
  for (const auto& u : units) list += (list.empty() ? "" : ", ") + u;
  ReportJson meta{
      {"title", "Calibration of accelerometer" + std::string(units.size() > 1 ? "s " : " ") + list +
                    " in the Earth's gravity field"},
      {"source", parts.source},
      {"generated_utc", store::utc_now()},
      {"accelcal_version", ACCELCAL_VERSION}};
  return ReportJson{
      {"report", std::move(meta)},
      {"identification",
       parts.identification.is_null() ? ReportJson::object() : std::move(parts.identification)},
      {"fit", std::move(parts.fit)},
      {"budget", std::move(parts.budget)},
      {"allan", std::move(parts.allan)}};
}

void evaluate_for_report(const calibration::Plan& plan, const calibration::Catalogue& catalogue,
                         const io::TumbleData& data, std::uint64_t trials, std::uint64_t seed,
                         ReportParts& parts) {
  FitSettings settings;
  use_plan(settings, plan);
  const FitReport report = fit_tumble_data(data, settings);
  parts.fit = fit_report_json(data, settings, report);
  if (all_four_point(report)) {
    BudgetReport budget = evaluate_budget(plan, &data);
    budget.monte_carlo = budget_monte_carlo(plan, budget, trials, seed);
    parts.budget = budget_json(plan, catalogue, budget);
  }
}

void write_report_html(const ReportJson& doc, const std::string& path,
                       const file::OutputOptions& options) {
  file::write_output(path, report::certificate_html(doc), options);
}

}  // namespace accelcal::cli
