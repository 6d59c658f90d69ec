// Measurement-model equations as text: parsed into an expression tree and evaluated on any
// scalar type, so that sensitivity coefficients come from automatic differentiation
// (accelcal/core/dual.hpp), exact to rounding, never from finite differences.
//
// Grammar (precedence from low to high; '^' is right-associative and binds tighter than unary
// minus, so -x^2 = -(x^2)):
//   expression := term (('+' | '-') term)*
//   term       := unary (('*' | '/') unary)*
//   unary      := ('+' | '-') unary | power
//   power      := primary ('^' unary)?
//   primary    := number | name | name '(' arguments ')' | '(' expression ')'
// Functions: sin cos tan asin acos atan exp log log10 sqrt abs (one argument), atan2 pow min
// max (two). The constant pi. Names: a letter or '_' followed by letters, digits, '_'.
#pragma once

#include <cmath>
#include <cstddef>
#include <functional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "accelcal/core/dual.hpp"
#include "accelcal/core/error.hpp"

namespace accelcal::uncertainty {

enum class Op {
  constant,
  variable,
  add,
  sub,
  mul,
  div,
  neg,
  pow,           // variable exponent
  pow_constant,  // exponent folded to a number
  sin,
  cos,
  tan,
  asin,
  acos,
  atan,
  exp,
  log,
  log10,
  sqrt,
  abs,
  atan2,
  min,
  max,
};

struct ExprNode {
  Op op = Op::constant;
  double value = 0.0;      ///< constant, or the exponent of pow_constant
  int var = -1;            ///< variable slot
  int a = -1;              ///< first operand (node index)
  int b = -1;              ///< second operand
  std::size_t column = 0;  ///< 1-based column in the equation text
};

class Expression {
 public:
  /// Parses an equation. Errors throw accelcal::Error whose location is `where` with the column
  /// advanced to the offending character (where.column is the column of the text's first
  /// character; 0 if unknown, then the message alone says the column).
  static Expression parse(std::string_view text, const SourceLocation& where = {});

  /// Names used as variables, in order of first use; variable slot i is names()[i].
  const std::vector<std::string>& names() const { return names_; }
  /// Column (1-based, in the text) of the first use of names()[i].
  std::size_t name_column(std::size_t i) const { return name_columns_.at(i); }

  /// A copy in which each variable slot i is replaced: by variable `slots[i]` of a new variable
  /// list (when replace[i] is empty), or by the whole expression *replace[i] (its own variables
  /// already expressed in the new list). `n_new` is the size of the new variable list.
  Expression substitute(const std::vector<int>& slots,
                        const std::vector<const Expression*>& replace,
                        const std::vector<std::string>& new_names) const;

  /// A copy in which node i is multiplied by factors[i] wherever factors[i] != 1 (unit
  /// conversions); factors has one entry per node.
  Expression scaled(const std::vector<double>& factors) const;

  /// The value of the sub-expression at `node`, which uses no variable.
  double constant_value(int node) const { return eval<double>(node, std::span<const double>()); }

  /// The sub-expression at `node` as text, for messages ("d_alpha * theta").
  std::string text(int node) const;

  template <class T>
  T evaluate(std::span<const T> x) const {
    return eval<T>(root_, x);
  }

  std::size_t size() const { return nodes_.size(); }
  const std::vector<ExprNode>& nodes() const { return nodes_; }
  int root() const { return root_; }

 private:
  friend class ExpressionParser;

  template <class T>
  T eval(int i, std::span<const T> x) const {
    using ad::abs, ad::acos, ad::asin, ad::atan, ad::atan2, ad::cos, ad::exp, ad::log, ad::log10,
        ad::pow, ad::sin, ad::sqrt, ad::tan;
    using std::abs, std::acos, std::asin, std::atan, std::atan2, std::cos, std::exp, std::log,
        std::log10, std::pow, std::sin, std::sqrt, std::tan;
    const ExprNode& n = nodes_[static_cast<std::size_t>(i)];
    switch (n.op) {
      case Op::constant:
        return T(n.value);
      case Op::variable:
        return x[static_cast<std::size_t>(n.var)];
      case Op::add:
        return eval<T>(n.a, x) + eval<T>(n.b, x);
      case Op::sub:
        return eval<T>(n.a, x) - eval<T>(n.b, x);
      case Op::mul:
        return eval<T>(n.a, x) * eval<T>(n.b, x);
      case Op::div:
        return eval<T>(n.a, x) / eval<T>(n.b, x);
      case Op::neg:
        return -eval<T>(n.a, x);
      case Op::pow:
        return pow(eval<T>(n.a, x), eval<T>(n.b, x));
      case Op::pow_constant:
        return pow(eval<T>(n.a, x), n.value);
      case Op::sin:
        return sin(eval<T>(n.a, x));
      case Op::cos:
        return cos(eval<T>(n.a, x));
      case Op::tan:
        return tan(eval<T>(n.a, x));
      case Op::asin:
        return asin(eval<T>(n.a, x));
      case Op::acos:
        return acos(eval<T>(n.a, x));
      case Op::atan:
        return atan(eval<T>(n.a, x));
      case Op::exp:
        return exp(eval<T>(n.a, x));
      case Op::log:
        return log(eval<T>(n.a, x));
      case Op::log10:
        return log10(eval<T>(n.a, x));
      case Op::sqrt:
        return sqrt(eval<T>(n.a, x));
      case Op::abs:
        return abs(eval<T>(n.a, x));
      case Op::atan2:
        return atan2(eval<T>(n.a, x), eval<T>(n.b, x));
      case Op::min: {
        T l = eval<T>(n.a, x);
        T r = eval<T>(n.b, x);
        return ad::primal(r) < ad::primal(l) ? r : l;
      }
      case Op::max: {
        T l = eval<T>(n.a, x);
        T r = eval<T>(n.b, x);
        return ad::primal(l) < ad::primal(r) ? r : l;
      }
    }
    return T(0.0);
  }

  std::vector<ExprNode> nodes_;
  std::vector<std::string> names_;
  std::vector<std::size_t> name_columns_;
  int root_ = -1;
};

}  // namespace accelcal::uncertainty
