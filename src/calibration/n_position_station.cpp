#include "accelcal/calibration/n_position_station.hpp"

#include <fmt/format.h>

#include <cmath>

#include "accelcal/core/dual.hpp"
#include "accelcal/core/error.hpp"
#include "accelcal/core/units.hpp"
#include "station_inputs.hpp"

namespace accelcal::calibration {

namespace {

// Least squares min |A x - b| by modified Gram-Schmidt with one reorthogonalisation ("twice is
// enough"), on any scalar type. The columns come pre-scaled to unit size, so the small designs
// of a tumble (cond ~ 10) lose nothing against Householder QR.
template <class T>
std::vector<T> least_squares(std::vector<std::vector<T>> cols, const std::vector<T>& b) {
  using std::sqrt;
  const std::size_t p = cols.size();
  const std::size_t n = b.size();
  std::vector<std::vector<T>> r(p, std::vector<T>(p, T(0.0)));
  for (std::size_t j = 0; j < p; ++j) {
    for (int pass = 0; pass < 2; ++pass) {
      for (std::size_t i = 0; i < j; ++i) {
        T dot(0.0);
        for (std::size_t k = 0; k < n; ++k) dot = dot + cols[i][k] * cols[j][k];
        r[i][j] = r[i][j] + dot;
        for (std::size_t k = 0; k < n; ++k) cols[j][k] = cols[j][k] - dot * cols[i][k];
      }
    }
    T norm2(0.0);
    for (std::size_t k = 0; k < n; ++k) norm2 = norm2 + cols[j][k] * cols[j][k];
    r[j][j] = sqrt(norm2);
    for (std::size_t k = 0; k < n; ++k) cols[j][k] = cols[j][k] / r[j][j];
  }
  std::vector<T> qtb(p, T(0.0));
  for (std::size_t j = 0; j < p; ++j) {
    for (std::size_t k = 0; k < n; ++k) qtb[j] = qtb[j] + cols[j][k] * b[k];
  }
  std::vector<T> x(p, T(0.0));
  for (std::size_t j = p; j-- > 0;) {
    T s = qtb[j];
    for (std::size_t i = j + 1; i < p; ++i) s = s - r[j][i] * x[i];
    x[j] = s / r[j][j];
  }
  return x;
}

// Inputs: E_1..E_n, dmm_gain, dmm_offset, R, t0, d_1..d_n, g.
struct NPositionStation {
  std::vector<double> angle_rad;
  std::vector<model::Mounting> mounting;
  std::vector<fit::Term> terms;
  std::vector<double> column_scale;  ///< 1 / |column| at the nominal angles

  template <class T>
  std::vector<T> operator()(std::span<const T> x) const {
    const std::size_t n = angle_rad.size();
    const T& gain = x[n];
    const T& offset = x[n + 1];
    const T& r = x[n + 2];
    const T& t0 = x[n + 3];
    const T& g = x[2 * n + 4];
    std::vector<T> b(n);
    std::vector<std::vector<T>> cols(terms.size(), std::vector<T>(n));
    for (std::size_t i = 0; i < n; ++i) {
      b[i] = (x[i] - offset) / (1.0 + gain) / r;
      const auto a = model::gravity_components(mounting[i], T(angle_rad[i]) + x[n + 4 + i], t0, g);
      for (std::size_t k = 0; k < terms.size(); ++k)
        cols[k][i] = fit::design_column(terms[k], a) * column_scale[k];
    }
    std::vector<T> beta = least_squares(std::move(cols), b);
    for (std::size_t k = 0; k < terms.size(); ++k) beta[k] = beta[k] * column_scale[k];
    const T k1 = beta[0];
    std::vector<T> out(terms.size());
    out[0] = k1 * 1e3;
    for (std::size_t k = 1; k < terms.size(); ++k) out[k] = beta[k] / k1 * 1e6;
    return out;
  }
};

std::string term_unit(fit::Term t) {
  switch (t) {
    case fit::Term::k1:
      return "mA/g";
    case fit::Term::k0:
      return "µg";
    case fit::Term::delta_o:
    case fit::Term::delta_p:
      return "µrad";
    case fit::Term::k3:
      return "µg/g³";
    default:
      return "µg/g²";
  }
}

}  // namespace

StationModel n_position_station_model(const Plan& plan, std::span<const PositionVoltage> positions,
                                      std::span<const fit::Term> terms) {
  if (terms.empty() || terms.front() != fit::Term::k1) {
    throw Error("the N-position station model needs K1 as its first term");
  }
  if (positions.size() < terms.size()) {
    throw Error(
        fmt::format("{} positions cannot determine {} terms", positions.size(), terms.size()));
  }
  NPositionStation f;
  f.terms.assign(terms.begin(), terms.end());
  std::vector<detail::ReadingInput> readings;
  std::vector<std::string> angle_errors;
  for (std::size_t i = 0; i < positions.size(); ++i) {
    const PositionVoltage& p = positions[i];
    f.angle_rad.push_back(units::deg_to_rad(p.angle_deg));
    f.mounting.push_back(p.mounting);
    const std::string where =
        fmt::format("position {}: {} deg, {}", i + 1, p.angle_deg, model::code(p.mounting));
    readings.push_back({fmt::format("E{}", i + 1), where, p.output_V, p.s_V, p.samples});
    angle_errors.push_back(fmt::format("d{}", i + 1));
  }
  for (fit::Term t : terms) {
    double sum = 0.0;
    for (std::size_t i = 0; i < positions.size(); ++i) {
      const double c = fit::design_column(
          t, model::gravity_components(f.mounting[i], f.angle_rad[i], plan.level_angle_rad,
                                       plan.gravity.value_g()));
      sum += c * c;
    }
    if (!(sum > 0.0)) {
      throw Error(fit::term_name(t) + " does not enter the model at these positions");
    }
    f.column_scale.push_back(1.0 / std::sqrt(sum));
  }
  StationModel m{{}, {}, uncertainty::ModelFunction(terms.size(), f), {}, {}, {}};
  detail::add_station_inputs(m, plan, readings, angle_errors);
  for (fit::Term t : terms) {
    m.output_names.push_back(fit::term_name(t));
    m.output_units.push_back(term_unit(t));
  }
  return m;
}

}  // namespace accelcal::calibration
