#include "accelcal/analysis/curvefit_text.hpp"

#include <fmt/format.h>

#include <string>
#include <vector>

#include "accelcal/core/rounding.hpp"
#include "accelcal/io/table.hpp"

namespace accelcal::analysis {

namespace {

// The coefficients' correlation matrix, three decimals (GUM H.3 states r = -0.930).
void print_correlation(std::ostream& out, const Eigen::MatrixXd& r) {
  io::Table t;
  t.column("r", io::Align::left);
  for (Eigen::Index j = 0; j < r.cols(); ++j) t.column("B" + std::to_string(j));
  for (Eigen::Index i = 0; i < r.rows(); ++i) {
    std::vector<io::TableCell> row{"B" + std::to_string(i)};
    for (Eigen::Index j = 0; j < r.cols(); ++j) row.push_back(fmt::format("{:.3f}", r(i, j)));
    t.row(std::move(row));
  }
  out << "\nCorrelation of the coefficients:\n";
  io::print_text(out, t);
}

// The curve at the x asked for: y with its u (two digits, y to its place, JCGM 100 7.2.6).
void print_predictions(std::ostream& out, const ColumnFitOptions& a,
                       const std::vector<fit::Prediction>& predictions, bool new_observation) {
  if (predictions.empty()) return;
  io::Table t;
  t.column(a.x).column(a.y).column("u");
  if (new_observation) t.column("u of a new observation");
  for (const auto& p : predictions) {
    const rounding::RoundedResult r = rounding::round_result(p.value, p.std_uncertainty);
    std::vector<io::TableCell> row{fmt::format("{:g}", p.x), r.value, r.uncertainty};
    if (new_observation) {
      row.push_back(p.new_observation_std_uncertainty
                        ? rounding::uncertainty_text(*p.new_observation_std_uncertainty)
                        : "— (weighted fit)");
    }
    t.row(std::move(row));
  }
  out << "\nPredicted (u from the coefficients' covariance, JCGM 100 eq. 13):\n";
  io::print_text(out, t);
}

}  // namespace

bool print_column_fit(std::ostream& out, const ColumnFitOptions& a, const ColumnFit& cf,
                      bool new_observation) {
  const fit::PolynomialFit& f = cf.fit;
  const std::string x = a.x0 == 0.0 ? a.x : "(" + a.x + " - " + fmt::format("{:g}", a.x0) + ")";
  out << "accelcal curvefit: " << a.file << ", " << a.y << " = B0 + B1 " << x
      << (a.degree > 1
              ? " + ... + B" + std::to_string(a.degree) + " " + x + "^" + std::to_string(a.degree)
              : "")
      << (f.weighted ? ", weighted by 1/u(" + a.y + ")^2" : "") << "\n\n";
  if (!f.usable) {
    out << "  not usable: " << f.reason << '\n';
    return false;
  }
  io::Table table;
  table.column("coefficient", io::Align::left).column("value").column("std. uncertainty");
  for (std::size_t j = 0; j < f.coefficients.size(); ++j) {
    table.row({"B" + std::to_string(j), fmt::format("{:.15g}", f.coefficients[j]),
               fmt::format("{:.6g}", f.std_uncertainty[j])});
  }
  io::print_text(out, table);
  out << fmt::format(
      "\n  n = {}, dof = {}, residual standard deviation = {:.6g}, condition of the "
      "scaled design = {:.3g}\n",
      cf.n, f.dof, f.residual_std, f.condition);
  for (const auto& w : f.warnings) out << "  warning: " << w << '\n';
  if (f.coefficients.size() > 1) print_correlation(out, cf.correlation);
  print_predictions(out, a, cf.predictions, new_observation);
  return true;
}

}  // namespace accelcal::analysis
