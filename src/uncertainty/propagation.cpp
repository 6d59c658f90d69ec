#include "accelcal/uncertainty/propagation.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include "accelcal/core/check.hpp"
#include "accelcal/uncertainty/coverage.hpp"
#include "accelcal/units/unit.hpp"

namespace accelcal::uncertainty {

namespace {

// Second-order terms cost n^2 model sweeps on nested duals; beyond this many inputs they are
// left out unless asked for.

std::string percent_text(double fraction) {
  return fmt::format("{:.1f} %", 100.0 * fraction);
}

}  // namespace

std::string_view to_string(DofMethod m) {
  switch (m) {
    case DofMethod::welch_satterthwaite:
      return "welch_satterthwaite";
    case DofMethod::correlated_groups:
      return "correlated_groups";
    case DofMethod::smallest_nu_in_group:
      return "correlated_groups_smallest_nu";
  }
  return "welch_satterthwaite";
}

void PropagationOptions::validate() const {
  if (coverage_factor) {
    check::positive(*coverage_factor, "coverage_factor");
  } else if (!(coverage_probability > 0.0 && coverage_probability <= kHighestCoverage)) {
    throw Error("coverage probability must lie in (0, " + format_number(kHighestCoverage) +
                "], got " + format_number(coverage_probability));
  }
  if (order != 1 && order != 2) {
    throw Error("order must be 1 or 2, got " + std::to_string(order));
  }
  check::non_negative(second_order_warning, "second_order_warning");
}

Eigen::MatrixXd correlation_matrix(const std::vector<Input>& inputs,
                                   const std::vector<Correlation>& correlations) {
  const auto n = static_cast<Eigen::Index>(inputs.size());
  Eigen::MatrixXd r = Eigen::MatrixXd::Identity(n, n);
  Eigen::MatrixXi given = Eigen::MatrixXi::Zero(n, n);
  auto index = [&](const std::string& name) {
    for (Eigen::Index i = 0; i < n; ++i) {
      if (inputs[static_cast<std::size_t>(i)].name == name) return i;
    }
    throw Error("correlation names '" + name + "', which is not an input");
  };
  for (const auto& c : correlations) {
    const Eigen::Index i = index(c.a);
    const Eigen::Index j = index(c.b);
    if (i == j) throw Error("correlation of '" + c.a + "' with itself: give two different inputs");
    if (!(std::abs(c.coefficient) <= 1.0)) {
      throw Error("correlation between '" + c.a + "' and '" + c.b + "' must lie in [-1, 1], got " +
                  format_number(c.coefficient));
    }
    if (given(i, j) != 0) {
      throw Error("the correlation between '" + c.a + "' and '" + c.b + "' is given twice");
    }
    given(i, j) = given(j, i) = 1;
    r(i, j) = r(j, i) = c.coefficient;
  }
  if (!correlations.empty()) {
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(r);
    const double smallest = eig.eigenvalues()(0);
    if (smallest < -1e-12) {
      // The inputs that carry the offending direction.
      const Eigen::VectorXd v = eig.eigenvectors().col(0);
      const double top = v.cwiseAbs().maxCoeff();
      std::string names;
      for (Eigen::Index i = 0; i < n; ++i) {
        if (std::abs(v(i)) >= 0.1 * top) {
          names += (names.empty() ? "" : ", ") + inputs[static_cast<std::size_t>(i)].name;
        }
      }
      throw Error(fmt::format(
          "the correlation matrix is not positive semi-definite (smallest eigenvalue {:.3g}): the "
          "correlations among {} contradict each other",
          smallest, names));
    }
  }
  return r;
}

namespace {

using Index = Eigen::Index;

// The model's value and sensitivities must be finite at the estimates.
void check_finite(const ModelDerivatives& d, const std::vector<Input>& inputs,
                  const std::vector<std::string>& output_names) {
  for (std::size_t k = 0; k < d.value.size(); ++k) {
    if (!std::isfinite(d.value[k])) {
      throw Error("output '" + output_names[k] + "' is not finite at the input estimates (got " +
                  format_number(d.value[k]) + ")");
    }
    for (std::size_t i = 0; i < inputs.size(); ++i) {
      if (!std::isfinite(d.jacobian(static_cast<Index>(k), static_cast<Index>(i)))) {
        throw Error("the sensitivity of output '" + output_names[k] + "' to input '" +
                    inputs[i].name + "' is not finite at the estimates");
      }
    }
  }
}

// [JCGM102] 6.2.1: covariance of the outputs U_y = C U_x C^T (first order), and its correlation.
void output_covariance(const Eigen::MatrixXd& jacobian, const Eigen::MatrixXd& ux,
                       PropagationResult& result) {
  result.covariance = jacobian * ux * jacobian.transpose();
  result.correlation = result.covariance;
  for (Index a = 0; a < result.covariance.rows(); ++a) {
    for (Index b = 0; b < result.covariance.cols(); ++b) {
      const double s = std::sqrt(result.covariance(a, a) * result.covariance(b, b));
      result.correlation(a, b) = s > 0.0 ? result.covariance(a, b) / s : (a == b ? 1.0 : 0.0);
    }
  }
}

// The degrees of freedom of a product of independent variance estimates u_i^2 u_j^2 (or of u_i^4
// when i = j): its relative variance is, to first order, the sum of 2 p^2 / nu over the factors
// u^2 raised to the power p, and a variance estimate with nu degrees of freedom has relative
// variance 2 / nu ([Satterthwaite1946]).
double product_dof(double nu_i, double nu_j, bool same) {
  const double inverse = same ? 4.0 / nu_i : 1.0 / nu_i + 1.0 / nu_j;
  return inverse > 0.0 ? 1.0 / inverse : kInfiniteDof;
}

// [JCGM100] 5.1.2 NOTE, eq. (14): sum_i sum_j [1/2 (d2f/dxi dxj)^2 + df/dxi d3f/dxi dxj^2]
// u^2(x_i) u^2(x_j), for independent inputs. One term per pair {i, j} (its (i, j) and (j, i)
// parts are one estimate), with the degrees of freedom of the inputs it involves.
std::vector<VarianceTerm> higher_order_terms(const ModelDerivatives& d, std::size_t k,
                                             const Eigen::VectorXd& c, const Eigen::VectorXd& u,
                                             const std::vector<double>& input_dof) {
  auto part = [&](Index i, Index j) {
    const double f_ij = d.second[k](i, j);
    const double f_ijj = d.third[k](i, j);
    return (0.5 * f_ij * f_ij + c(i) * f_ijj) * u(i) * u(i) * u(j) * u(j);
  };
  std::vector<VarianceTerm> terms;
  for (Index i = 0; i < u.size(); ++i) {
    for (Index j = i; j < u.size(); ++j) {
      const double v = i == j ? part(i, i) : part(i, j) + part(j, i);
      if (v == 0.0) continue;
      terms.push_back({v, product_dof(input_dof[static_cast<std::size_t>(i)],
                                      input_dof[static_cast<std::size_t>(j)], i == j)});
    }
  }
  return terms;
}

double sum_of(const std::vector<VarianceTerm>& terms) {
  double s = 0.0;
  for (const auto& t : terms) s += t.variance;
  return s;
}

// One budget row per input component (an input without components: one row).
void component_rows(const std::vector<Input>& inputs, const Eigen::VectorXd& c, double var,
                    OutputResult& out) {
  for (std::size_t i = 0; i < inputs.size(); ++i) {
    const auto ii = static_cast<Index>(i);
    const Input& in = inputs[i];
    auto row_for = [&](const Component* comp) {
      BudgetRow row;
      row.output = out.name;
      row.input = in.name;
      row.unit = in.unit;
      row.value = in.value;
      row.sensitivity = c(ii);
      if (comp != nullptr) {
        row.component = comp->name;
        row.distribution = comp->distribution;
        row.std_uncertainty = comp->std_uncertainty;
        row.dof = comp->dof;
        row.contribution = c(ii) * comp->std_uncertainty;
        row.percent = var > 0.0 ? 100.0 * row.contribution * row.contribution / var : 0.0;
      }
      out.budget.push_back(row);
    };
    if (in.components.empty()) row_for(nullptr);
    for (const auto& comp : in.components) row_for(&comp);
  }
}

// [JCGM100] eq. (13)'s cross terms 2 c_i c_j u(x_i, x_j), one row per correlated pair.
void correlation_rows(const std::vector<Input>& inputs, const Eigen::MatrixXd& r,
                      const Eigen::MatrixXd& ux, const Eigen::VectorXd& c, double var,
                      OutputResult& out) {
  for (std::size_t i = 0; i < inputs.size(); ++i) {
    for (std::size_t j = i + 1; j < inputs.size(); ++j) {
      const auto ii = static_cast<Index>(i);
      const auto jj = static_cast<Index>(j);
      if (r(ii, jj) == 0.0) continue;
      BudgetRow row;
      row.kind = BudgetRow::Kind::correlation;
      row.output = out.name;
      row.input = inputs[i].name;
      row.input_b = inputs[j].name;
      row.std_uncertainty = r(ii, jj);
      row.dof = kInfiniteDof;
      row.sensitivity = c(ii) * c(jj);
      row.contribution = 2.0 * c(ii) * c(jj) * ux(ii, jj);
      row.percent = var > 0.0 ? 100.0 * row.contribution / var : 0.0;
      out.budget.push_back(row);
    }
  }
}

// Inputs linked by non-zero correlations, directly or through others: one group each, in
// input order.
std::vector<std::vector<std::size_t>> correlation_groups(const Eigen::MatrixXd& r) {
  const auto n = static_cast<std::size_t>(r.rows());
  std::vector<int> group(n, -1);
  std::vector<std::vector<std::size_t>> groups;
  for (std::size_t start = 0; start < n; ++start) {
    if (group[start] >= 0) continue;
    groups.emplace_back();
    std::vector<std::size_t> stack{start};
    group[start] = static_cast<int>(groups.size() - 1);
    while (!stack.empty()) {
      const std::size_t i = stack.back();
      stack.pop_back();
      groups.back().push_back(i);
      for (std::size_t j = 0; j < n; ++j) {
        if (group[j] < 0 && r(static_cast<Index>(i), static_cast<Index>(j)) != 0.0) {
          group[j] = group[start];
          stack.push_back(j);
        }
      }
    }
    std::sort(groups.back().begin(), groups.back().end());
  }
  return groups;
}

struct DofTerms {
  std::vector<VarianceTerm> terms;
  DofMethod method = DofMethod::welch_satterthwaite;
  std::string note;
};

std::string names_of(const std::vector<Input>& inputs, const std::vector<std::size_t>& group) {
  std::string s;
  for (std::size_t i : group) s += (s.empty() ? "" : ", ") + inputs[i].name;
  return s;
}

// What the correlations of a group say of its origin: false when any says its inputs were
// evaluated apart, true when any says one joint sample (and none says apart), else unset.
std::optional<bool> stated_joint(const std::vector<Input>& inputs,
                                 const std::vector<std::size_t>& group,
                                 const std::vector<Correlation>& correlations) {
  auto in_group = [&](const std::string& name) {
    return std::any_of(group.begin(), group.end(),
                       [&](std::size_t i) { return inputs[i].name == name; });
  };
  std::optional<bool> joint;
  for (const auto& c : correlations) {
    if (!c.joint_sample || !in_group(c.a) || !in_group(c.b)) continue;
    if (!*c.joint_sample) return false;
    joint = true;
  }
  return joint;
}

// The common nu of a group's inputs when each is one component with the same nu.
std::optional<double> common_dof(const std::vector<Input>& inputs,
                                 const std::vector<std::size_t>& group) {
  const auto& first = inputs[group.front()].components;
  for (std::size_t i : group) {
    const auto& comps = inputs[i].components;
    if (comps.size() != 1 || comps.front().dof != first.front().dof) return std::nullopt;
  }
  return first.front().dof;
}

double smallest_dof(const std::vector<Input>& inputs, const std::vector<std::size_t>& group) {
  double nu = kInfiniteDof;
  for (std::size_t i : group) {
    for (const auto& comp : inputs[i].components) nu = std::min(nu, comp.dof);
  }
  return nu;
}

// The nu a correlated group counts with, and how it was found, in words:
// - infinite when every component is (Type B inputs);
// - the common nu of one joint sample (exact: [Anderson2003] ch. 7), stated or assumed where
//   the inputs' nu agree and no correlation says otherwise;
// - else the smallest nu of its components (conservative: no exact formula, [Willink2007]).
struct GroupDof {
  double nu = kInfiniteDof;
  bool smallest = false;
  std::string note;
};

GroupDof group_dof(const std::vector<Input>& inputs, const std::vector<std::size_t>& group,
                   const std::vector<Correlation>& correlations) {
  const std::string names = "the correlated inputs " + names_of(inputs, group);
  const double least = smallest_dof(inputs, group);
  if (std::isinf(least)) return {kInfiniteDof, false, names + " count as one group of infinite nu"};
  const std::optional<bool> joint = stated_joint(inputs, group, correlations);
  const std::optional<double> common = common_dof(inputs, group);
  if (joint.value_or(true) && common) {
    return {*common, false,
            fmt::format("{} count as one group with nu = {:g}, {} one set of simultaneous "
                        "observations",
                        names, *common, joint ? "as stated, from" : "assumed to be from")};
  }
  if (joint && *joint) {
    throw Error(names + " are said to come from one joint sample (joint_sample = true), but " +
                "their uncertainties do not share one nu: one sample gives every input the same " +
                "nu = n - 1 and a single component");
  }
  return {least, true,
          fmt::format("{} count as one group with the smallest nu of its components, {:g} ({}): "
                      "a conservative rule, as no exact formula holds",
                      names, least,
                      joint ? "evaluated apart, joint_sample = false"
                            : "their nu differ or they have several components")};
}

// The variance terms whose estimates are independent, for Satterthwaite's formula: each
// component of an uncorrelated input, c^T U c of each correlated group with its nu.
DofTerms first_order_terms(const std::vector<Input>& inputs, const Eigen::MatrixXd& r,
                           const Eigen::MatrixXd& ux, const Eigen::VectorXd& c,
                           const std::vector<Correlation>& correlations) {
  DofTerms out;
  for (const auto& group : correlation_groups(r)) {
    if (group.size() == 1) {
      const std::size_t i = group.front();
      for (const auto& comp : inputs[i].components) {
        const double cu = c(static_cast<Index>(i)) * comp.std_uncertainty;
        out.terms.push_back({cu * cu, comp.dof});
      }
      continue;
    }
    const GroupDof g = group_dof(inputs, group, correlations);
    double v = 0.0;
    for (std::size_t i : group) {
      for (std::size_t j : group) {
        const auto ii = static_cast<Index>(i);
        const auto jj = static_cast<Index>(j);
        v += c(ii) * c(jj) * ux(ii, jj);
      }
    }
    out.terms.push_back({v, g.nu});
    if (g.smallest) {
      out.method = DofMethod::smallest_nu_in_group;
    } else if (out.method != DofMethod::smallest_nu_in_group) {
      out.method = DofMethod::correlated_groups;
    }
    out.note += (out.note.empty() ? "" : "; ") + g.note;
  }
  return out;
}

// nu_eff, the coverage factor, U and the interval. Without a nu_eff, k is the normal
// distribution's, and a warning says so.
void add_coverage(const DofTerms& dof, const PropagationOptions& options, OutputResult& out) {
  out.dof_method = dof.method;
  out.dof_note = dof.note;
  out.dof_eff = satterthwaite(dof.terms);
  if (options.coverage_factor) {
    out.coverage_factor = *options.coverage_factor;
  } else {
    out.coverage_probability = options.coverage_probability;
    double nu_used = out.dof_eff;
    out.coverage_factor =
        coverage_factor(options.coverage_probability, out.dof_eff, options.truncate_dof, &nu_used);
    if (nu_used > out.dof_eff) {
      out.warnings.push_back(
          fmt::format("nu_eff of {} is {:.3g}, below 1: k = {:.3f} is taken from Student t with "
                      "nu = 1",
                      out.name, out.dof_eff, out.coverage_factor));
    }
  }
  out.expanded_uncertainty = out.coverage_factor * out.std_uncertainty;
  out.interval_low = out.value - out.expanded_uncertainty;
  out.interval_high = out.value + out.expanded_uncertainty;
}

// What a reader of the result should know: a first-order u_c of zero while inputs are
// uncertain, and second-order terms that change u_c noticeably.
void add_warnings(const std::vector<Input>& inputs, const PropagationOptions& options,
                  OutputResult& out) {
  bool uncertain = false;
  for (const auto& in : inputs) uncertain = uncertain || in.std_uncertainty() > 0.0;
  if (uncertain && out.first_order_std_uncertainty == 0.0) {
    out.warnings.push_back(
        "the first-order u_c of " + out.name +
        " is 0: the model is stationary in every uncertain input at the estimates, where the "
        "law of propagation to first order fails ([JCGM100] 5.1.2); " +
        (options.order == 2 ? std::string("u_c here is from the second-order terms alone")
                            : std::string("use order = 2 (--order 2) or Monte Carlo (--mc)")));
  }
  if (out.higher_order_std_uncertainty && out.first_order_std_uncertainty > 0.0) {
    const double change = *out.higher_order_std_uncertainty / out.first_order_std_uncertainty - 1.0;
    if (std::abs(change) > options.second_order_warning) {
      out.warnings.push_back(fmt::format(
          "second-order terms change u_c of {} by {} ({:.3g} -> {:.3g} {}){}", out.name,
          percent_text(change), out.first_order_std_uncertainty, *out.higher_order_std_uncertainty,
          out.unit,
          options.order == 2 ? "" : "; they are not included: use order = 2, or Monte Carlo"));
    }
  }
}

// What every output's evaluation shares: the inputs, their correlation and covariance
// matrices, standard uncertainties and degrees of freedom, and the model's derivatives.
struct Evaluation {
  const std::vector<Input>& inputs;
  const Eigen::MatrixXd& r;
  const Eigen::MatrixXd& ux;
  const Eigen::VectorXd& u;
  const std::vector<double>& input_dof;
  const ModelDerivatives& d;
  bool higher;  ///< second-order derivatives computed
  const std::vector<Correlation>& correlations;
};

// A u_c^2 that double cannot hold: the squares of the contributions c_i u(x_i) overflow to
// infinity or underflow to zero. Reported as u_c = inf or 0 it would be wrong, so it is
// refused with the scale that would fit.
void refuse_out_of_range(const Eigen::VectorXd& c, const Eigen::VectorXd& u, double var,
                         const std::string& name, const std::string& unit) {
  double largest = 0.0;
  for (Index i = 0; i < c.size(); ++i) largest = std::max(largest, std::abs(c(i) * u(i)));
  const double low = std::sqrt(std::numeric_limits<double>::min());
  const double high = std::sqrt(std::numeric_limits<double>::max());
  const bool overflow = !std::isfinite(var) || !(largest < high);
  const bool underflow = largest > 0.0 && largest < low;
  if (!overflow && !underflow) return;
  const std::string in_unit = unit.empty() ? "" : " " + unit;
  throw Error(fmt::format(
      "u_c^2 of output '{}' is beyond the range of double precision: the largest contribution "
      "c*u(x) is {:.3g}{}, whose square {}; state the model's quantities in units nearer to "
      "their values (e.g. um instead of m) so that every c*u(x) lies between 1e-150 and 1e150",
      name, largest, in_unit, overflow ? "overflows" : "underflows"));
}

// Output k: u_c (first order, and with the second-order terms), its budget, nu_eff, k, U.
OutputResult propagate_output(const Evaluation& e, std::size_t k, const std::string& name,
                              const std::string& unit, const PropagationOptions& options) {
  const Eigen::VectorXd c = e.d.jacobian.row(static_cast<Index>(k)).transpose();
  OutputResult out;
  out.name = name;
  out.unit = unit;
  out.value = e.d.value[k];
  // [JCGM100] eq. (13): u_c^2 = sum_i sum_j c_i c_j u(x_i, x_j).
  const double var1 = std::max(0.0, c.dot(e.ux * c));
  refuse_out_of_range(c, e.u, var1, name, unit);
  out.first_order_std_uncertainty = std::sqrt(var1);
  const std::vector<VarianceTerm> second =
      e.higher ? higher_order_terms(e.d, k, c, e.u, e.input_dof) : std::vector<VarianceTerm>{};
  const double var_higher = sum_of(second);
  if (e.higher && var1 + var_higher >= 0.0)
    out.higher_order_std_uncertainty = std::sqrt(var1 + var_higher);
  double var = var1;
  if (options.order == 2) {
    if (!out.higher_order_std_uncertainty) {
      throw Error("the second-order terms make u_c^2 of output '" + out.name +
                  "' negative: the model is too non-linear for the law of propagation here");
    }
    var = var1 + var_higher;
  }
  out.std_uncertainty = std::sqrt(var);

  component_rows(e.inputs, c, var, out);
  correlation_rows(e.inputs, e.r, e.ux, c, var, out);
  if (options.order == 2 && var_higher != 0.0) {
    BudgetRow row;
    row.kind = BudgetRow::Kind::higher_order;
    row.output = out.name;
    row.input = "(second-order terms)";
    row.contribution = var_higher;
    row.percent = var > 0.0 ? 100.0 * var_higher / var : 0.0;
    out.budget.push_back(row);
  }
  if (options.sort == PropagationOptions::Sort::share) {
    std::stable_sort(out.budget.begin(), out.budget.end(),
                     [](const BudgetRow& a, const BudgetRow& b) {
                       return std::abs(a.percent) > std::abs(b.percent);
                     });
  }
  DofTerms dof = first_order_terms(e.inputs, e.r, e.ux, c, e.correlations);
  if (options.order == 2 && !second.empty()) {
    dof.terms.insert(dof.terms.end(), second.begin(), second.end());
    dof.note += (dof.note.empty() ? "" : "; ") +
                std::string(
                    "each second-order term u_i^2 u_j^2 has nu = 1 / (1/nu_i + "
                    "1/nu_j), and u_i^4 nu_i / 4");
  }
  add_coverage(dof, options, out);
  add_warnings(e.inputs, options, out);
  return out;
}

}  // namespace

PropagationResult propagate(const std::vector<Input>& inputs,
                            const std::vector<Correlation>& correlations, const ModelFunction& f,
                            const std::vector<std::string>& output_names,
                            const std::vector<std::string>& output_units,
                            const PropagationOptions& options) {
  options.validate();
  const std::size_t n = inputs.size();
  const std::size_t m = f.outputs();
  if (output_names.size() != m || output_units.size() != m) {
    throw Error("propagate: output names and units must be given for every output");
  }
  const Eigen::MatrixXd r = correlation_matrix(inputs, correlations);
  bool correlated = false;
  for (const auto& c : correlations) correlated = correlated || c.coefficient != 0.0;
  if (options.order == 2 && correlated) {
    throw Error(
        "second-order terms (order = 2) need uncorrelated inputs ([JCGM100] 5.1.2 NOTE); remove "
        "the correlations or use the first order");
  }
  const bool higher = !correlated && (options.order == 2 || n <= options.higher_order_auto_limit);

  std::vector<double> x(n);
  std::vector<double> input_dof(n);
  Eigen::VectorXd u(static_cast<Index>(n));
  for (std::size_t i = 0; i < n; ++i) {
    check::finite(inputs[i].value, "value of input '" + inputs[i].name + "'");
    x[i] = inputs[i].value;
    u(static_cast<Index>(i)) = inputs[i].std_uncertainty();
    input_dof[i] = inputs[i].dof();
  }
  const ModelDerivatives d = differentiate(f, x, higher);
  check_finite(d, inputs, output_names);
  const Eigen::MatrixXd ux = u.asDiagonal() * r * u.asDiagonal();

  PropagationResult result;
  output_covariance(d.jacobian, ux, result);
  const Evaluation e{inputs, r, ux, u, input_dof, d, higher, correlations};
  for (std::size_t k = 0; k < m; ++k) {
    result.outputs.push_back(propagate_output(e, k, output_names[k], output_units[k], options));
  }
  return result;
}

OutputResult expressed_in(const OutputResult& o, const std::string& unit) {
  double f = 1.0;
  try {
    f = units::Unit::parse(o.unit).factor_to(units::Unit::parse(unit));
  } catch (const Error& e) {
    throw Error("output '" + o.name + "' in " + o.unit + " cannot be expressed in " + unit + ": " +
                e.message());
  }
  OutputResult r = o;
  r.unit = unit;
  for (double* v : {&r.value, &r.std_uncertainty, &r.first_order_std_uncertainty,
                    &r.expanded_uncertainty, &r.interval_low, &r.interval_high}) {
    *v *= f;
  }
  if (r.higher_order_std_uncertainty) *r.higher_order_std_uncertainty *= f;
  for (auto& row : r.budget) {
    // A component row holds c_i and c_i u_i; a correlation row c_i c_j and a variance; the
    // second-order row a variance.
    const double g = row.kind == BudgetRow::Kind::component ? f : f * f;
    row.sensitivity *= g;
    row.contribution *= g;
  }
  return r;
}

}  // namespace accelcal::uncertainty
