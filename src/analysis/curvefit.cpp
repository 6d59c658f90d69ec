#include "accelcal/analysis/curvefit.hpp"

#include <algorithm>
#include <optional>
#include <vector>

#include "accelcal/analysis/analysis_json.hpp"
#include "accelcal/analysis/curvefit_json.hpp"
#include "accelcal/core/error.hpp"
#include "accelcal/io/csv.hpp"

namespace accelcal::analysis {

namespace {

std::vector<double> column(const io::CsvTable& t, const std::string& name, const char* role) {
  const int c = t.column_index(name);
  if (c < 0) {
    std::string list;
    for (const auto& f : t.header.fields) list += (list.empty() ? "" : ", ") + f.text;
    throw Error("no column '" + name + "' (" + role + "); the columns are: " + list,
                SourceLocation{t.file, t.header.line, 1, name});
  }
  std::vector<double> v;
  for (const auto& row : t.rows) v.push_back(io::parse_number(t, row, static_cast<std::size_t>(c)));
  return v;
}

}  // namespace

ColumnFit fit_columns(const ColumnFitOptions& request) {
  const io::CsvTable t = io::read_csv_file(request.file, request.encoding);
  if (t.rows.empty()) {
    throw Error("no data rows after the header", SourceLocation{t.file, t.header.line + 1, 1, ""});
  }
  const auto x = column(t, request.x, "x");
  const auto y = column(t, request.y, "y");
  std::optional<std::vector<double>> u;
  if (!request.weights.empty()) {
    u = column(t, request.weights, "weights");
    for (std::size_t i = 0; i < u->size(); ++i) {
      if (!((*u)[i] > 0.0)) {
        throw Error("an uncertainty of y must be > 0",
                    t.where(t.rows[i], static_cast<std::size_t>(t.column_index(request.weights))));
      }
    }
  }
  std::vector<double> offset(x.size());
  std::transform(x.begin(), x.end(), offset.begin(), [&](double v) { return v - request.x0; });
  ColumnFit out;
  out.n = x.size();
  try {
    out.fit = u ? fit::fit_polynomial(offset, y, request.degree, std::span<const double>(*u))
                : fit::fit_polynomial(offset, y, request.degree);
  } catch (const Error& e) {
    if (e.where()) throw;
    throw Error(e.message(), SourceLocation{request.file, 0, 0, ""});
  }
  if (!out.fit.usable) return out;
  out.correlation = fit::coefficient_correlation(out.fit);
  for (const double at : request.at) {
    fit::Prediction p = fit::predict(out.fit, at - request.x0);
    p.x = at;
    out.predictions.push_back(p);
  }
  return out;
}

namespace {

Json predictions_json(const std::vector<fit::Prediction>& predictions) {
  Json out = Json::array();
  for (const auto& p : predictions) {
    out.push_back({{"x", p.x},
                   {"value", p.value},
                   {"std_uncertainty", p.std_uncertainty},
                   {"new_observation_std_uncertainty",
                    p.new_observation_std_uncertainty ? Json(*p.new_observation_std_uncertainty)
                                                      : Json(nullptr)}});
  }
  return out;
}

}  // namespace

Json column_fit_json(const ColumnFitOptions& a, const ColumnFit& r) {
  const fit::PolynomialFit& f = r.fit;
  Json coefficients = Json::array();
  for (std::size_t j = 0; j < f.coefficients.size(); ++j) {
    coefficients.push_back({{"name", "B" + std::to_string(j)},
                            {"value", f.coefficients[j]},
                            {"std_uncertainty", f.std_uncertainty[j]}});
  }
  return Json{{"file", a.file},
              {"x", a.x},
              {"y", a.y},
              {"x0", a.x0},
              {"degree", a.degree},
              {"n", r.n},
              {"dof", f.dof},
              {"weighted", f.weighted},
              {"usable", f.usable},
              {"reason", f.usable ? Json(nullptr) : Json(f.reason)},
              {"coefficients", std::move(coefficients)},
              {"covariance", matrix_json(f.covariance)},
              {"correlation", matrix_json(r.correlation)},
              {"predictions", predictions_json(r.predictions)},
              {"residual_std", f.residual_std},
              {"condition", f.condition},
              {"warnings", f.warnings}};
}

}  // namespace accelcal::analysis
