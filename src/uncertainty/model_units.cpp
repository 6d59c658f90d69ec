#include "model_units.hpp"

#include <cmath>
#include <optional>

namespace accelcal::uncertainty::detail {

namespace {

using units::Unit;

struct Walker {
  const Expression& e;
  const std::vector<Unit>& variable_units;
  const std::string& output;
  const SourceLocation& where;
  std::vector<double> factors;

  const ExprNode& node(int i) const { return e.nodes()[static_cast<std::size_t>(i)]; }

  [[noreturn]] void fail(int i, const std::string& what) const {
    SourceLocation loc = where;
    const std::size_t column = node(i).column;
    if (column > 0 && loc.column > 0) loc.column += column - 1;
    throw Error("the equation of output '" + output + "' is not dimensionally consistent" +
                    (column > 0 ? " (column " + std::to_string(column) + ")" : "") + ": " + what,
                loc);
  }

  bool uses_variable(int i) const {
    const ExprNode& n = node(i);
    if (n.op == Op::variable) return true;
    return (n.a >= 0 && uses_variable(n.a)) || (n.b >= 0 && uses_variable(n.b));
  }

  std::string term(int i, const Unit& u) const {
    return "'" + e.text(i) + "' (" + units::describe(u) + ")";
  }

  // The unit of node i; nullopt for the literal 0, which fits any unit in a sum.
  std::optional<Unit> walk(int i) {
    const ExprNode& n = node(i);
    switch (n.op) {
      case Op::constant:
        if (n.value == 0.0) return std::nullopt;
        return Unit();
      case Op::variable:
        return variable_units.at(static_cast<std::size_t>(n.var));
      case Op::add:
      case Op::sub:
      case Op::min:
      case Op::max:
        return same_units(i, n.op == Op::add ? "adds" : n.op == Op::sub ? "subtracts" : "compares");
      case Op::mul:
        return or_one(walk(n.a)) * or_one(walk(n.b));
      case Op::div:
        return or_one(walk(n.a)) / or_one(walk(n.b));
      case Op::neg:
      case Op::abs:
        return walk(n.a);
      case Op::pow_constant:
        return power(i, n.a, n.value);
      case Op::pow:
        if (!uses_variable(n.b)) return power(i, n.a, e.constant_value(n.b));
        to_number(n.b, i, "the exponent of");
        to_number(n.a, i, "a variable power's base in");
        return Unit();
      case Op::sqrt: {
        const Unit u = or_one(walk(n.a));
        if (auto r = u.root(2)) return *r;
        fail(i, "sqrt of " + term(n.a, u) + ": that unit has no square root");
      }
      case Op::asin:
      case Op::acos:
      case Op::atan:
        to_number(n.a, i, "the argument of");
        return Unit::parse("rad");
      case Op::atan2: {
        same_units(i, "compares");
        return Unit::parse("rad");
      }
      default:  // sin cos tan exp log log10
        to_number(n.a, i, "the argument of");
        return Unit();
    }
  }

  static Unit or_one(const std::optional<Unit>& u) { return u ? *u : Unit(); }

  // The two operands of a sum, min, max or atan2 in one unit: the second converted to the first's.
  std::optional<Unit> same_units(int i, const char* verb) {
    const ExprNode& n = node(i);
    const std::optional<Unit> a = walk(n.a);
    const std::optional<Unit> b = walk(n.b);
    if (!a) return b;
    if (!b) return a;
    if (!a->commensurable(*b)) {
      fail(i, "'" + e.text(i) + "' " + verb + " " + term(n.a, *a) + " and " + term(n.b, *b) +
                  ", which measure different quantities" + units::gram_hint(*a, *b));
    }
    if (a->has_offset() || b->has_offset()) return with_offset(i, verb, *a, *b);
    const double f = b->factor_to(*a);
    if (f != 1.0) factors[static_cast<std::size_t>(n.b)] *= f;
    return a;
  }

  // Temperatures on a scale with an origin (degC) in a sum: a temperature minus a temperature in
  // the same unit is a difference (kelvin-sized, as UDUNITS-2 types a product of degC: GUM
  // H.3's t - t0); a temperature plus or minus a difference is a temperature in its unit, the
  // difference scaled to it (mK to degC by 0.001); two temperatures in one unit may be added or
  // compared (min, max). Anything else would need the origins, which a sum cannot know.
  std::optional<Unit> with_offset(int i, const char* verb, const Unit& a, const Unit& b) {
    const ExprNode& n = node(i);
    const bool sum = n.op == Op::add || n.op == Op::sub;
    if (a.has_offset() && b.has_offset()) {
      if (a.text() != b.text()) {
        fail(i, "'" + e.text(i) + "' " + verb + " " + term(n.a, a) + " and " + term(n.b, b) +
                    ": temperatures on scales with different origins; give both in one unit");
      }
      return n.op == Op::sub ? a.without_offset() : a;
    }
    if (!sum || (n.op == Op::sub && b.has_offset())) {
      fail(i, "'" + e.text(i) + "' " + verb + " " + term(n.a, a) + " and " + term(n.b, b) +
                  ": a temperature on a scale with an origin (degC) and a temperature "
                  "difference; a difference may be added to a temperature or taken from it");
    }
    const Unit& temperature = a.has_offset() ? a : b;
    const int difference = a.has_offset() ? n.b : n.a;
    const double f = (a.has_offset() ? b : a).factor_to(temperature.without_offset());
    if (f != 1.0) factors[static_cast<std::size_t>(difference)] *= f;
    return temperature;
  }

  // Node `arg` must be a pure number: converted to one (degrees, %, ppm scale to 1).
  void to_number(int arg, int at, const char* role) {
    const std::optional<Unit> u = walk(arg);
    if (!u) return;
    if (!u->dimensionless()) {
      fail(at, std::string(role) + " '" + e.text(at) + "' is " + term(arg, *u) +
                   ", but must be a pure number (an angle, a ratio)");
    }
    const double f = u->factor_to(Unit());
    if (f != 1.0) factors[static_cast<std::size_t>(arg)] *= f;
  }

  // base^c: a number to any power; a unit to a rational power p/q with q <= 6 that it has.
  Unit power(int i, int base, double c) {
    const std::optional<Unit> u = walk(base);
    if (!u) return Unit();
    if (u->dimensionless()) {
      const double f = u->factor_to(Unit());
      if (f != 1.0) factors[static_cast<std::size_t>(base)] *= f;
      return Unit();
    }
    // Powers beyond these are no unit's (and would not fit the library's integer exponents).
    constexpr double kMaxPower = 64.0;
    for (int q = 1; q <= 6 && std::abs(c) <= kMaxPower; ++q) {
      const double p = c * q;
      if (std::abs(p - std::round(p)) > 1e-9 * std::max(1.0, std::abs(p))) continue;
      const Unit raised = u->pow(static_cast<int>(std::round(p)));
      if (q == 1) return raised;
      if (auto r = raised.root(q)) return *r;
      break;
    }
    fail(i, "'" + e.text(i) + "' raises " + term(base, *u) + " to the power " + format_number(c) +
                ", which that unit does not have");
  }
};

}  // namespace

UnitChecked check_units(const Expression& e, const std::vector<units::Unit>& variable_units,
                        const std::string& output, const SourceLocation& where) {
  Walker w{e, variable_units, output, where, std::vector<double>(e.size(), 1.0)};
  const std::optional<Unit> u = w.walk(e.root());
  return {e.scaled(w.factors), u ? *u : Unit()};
}

}  // namespace accelcal::uncertainty::detail
