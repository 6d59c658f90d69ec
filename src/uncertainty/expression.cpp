#include "accelcal/uncertainty/expression.hpp"

#include <array>
#include <cctype>
#include <charconv>
#include <utility>

namespace accelcal::uncertainty {

namespace {

constexpr std::size_t kMaxDepth = 200;     // nesting: bounds the recursion of parse and eval
constexpr std::size_t kMaxNodes = 100000;  // bounds memory on hostile input

struct FunctionInfo {
  std::string_view name;
  Op op;
  int arity;
};

constexpr std::array<FunctionInfo, 15> kFunctions{{
    {"sin", Op::sin, 1},
    {"cos", Op::cos, 1},
    {"tan", Op::tan, 1},
    {"asin", Op::asin, 1},
    {"acos", Op::acos, 1},
    {"atan", Op::atan, 1},
    {"exp", Op::exp, 1},
    {"log", Op::log, 1},
    {"log10", Op::log10, 1},
    {"sqrt", Op::sqrt, 1},
    {"abs", Op::abs, 1},
    {"atan2", Op::atan2, 2},
    {"pow", Op::pow, 2},
    {"min", Op::min, 2},
    {"max", Op::max, 2},
}};

bool is_name_start(char c) {
  return std::isalpha(static_cast<unsigned char>(c)) || c == '_';
}
bool is_name_char(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) || c == '_';
}

}  // namespace

class ExpressionParser {
 public:
  ExpressionParser(std::string_view text, const SourceLocation& where)
      : text_(text), where_(where) {}

  Expression run() {
    skip_space();
    if (pos_ >= text_.size()) fail("the equation is empty: expected an expression");
    const int root = expression(0);
    skip_space();
    if (pos_ < text_.size()) {
      fail("unexpected '" + std::string(1, text_[pos_]) + "': expected an operator or the end");
    }
    e_.root_ = root;
    return std::move(e_);
  }

 private:
  [[noreturn]] void fail(const std::string& message) const { fail_at(pos_, message); }

  [[noreturn]] void fail_at(std::size_t offset, const std::string& message) const {
    SourceLocation loc = where_;
    if (loc.column > 0) loc.column += offset;
    throw Error(message + " (column " + std::to_string(offset + 1) + " of the equation)", loc);
  }

  void skip_space() {
    while (pos_ < text_.size() && std::isspace(static_cast<unsigned char>(text_[pos_]))) ++pos_;
  }

  bool accept(char c) {
    skip_space();
    if (pos_ < text_.size() && text_[pos_] == c) {
      ++pos_;
      return true;
    }
    return false;
  }

  int add(ExprNode n) {
    if (e_.nodes_.size() >= kMaxNodes) fail("the equation is too long");
    e_.nodes_.push_back(n);
    return static_cast<int>(e_.nodes_.size()) - 1;
  }

  int binary(Op op, int a, int b, std::size_t column) {
    ExprNode n;
    n.op = op;
    n.a = a;
    n.b = b;
    n.column = column;
    return add(n);
  }

  void enter(std::size_t depth) const {
    if (depth > kMaxDepth) fail("the equation nests deeper than " + std::to_string(kMaxDepth));
  }

  int expression(std::size_t depth) {
    enter(depth);
    int left = term(depth);
    while (true) {
      skip_space();
      const std::size_t at = pos_;
      if (accept('+')) {
        left = binary(Op::add, left, term(depth), at + 1);
      } else if (accept('-')) {
        left = binary(Op::sub, left, term(depth), at + 1);
      } else {
        return left;
      }
    }
  }

  int term(std::size_t depth) {
    int left = unary(depth + 1);
    while (true) {
      skip_space();
      const std::size_t at = pos_;
      if (accept('*')) {
        left = binary(Op::mul, left, unary(depth + 1), at + 1);
      } else if (accept('/')) {
        left = binary(Op::div, left, unary(depth + 1), at + 1);
      } else {
        return left;
      }
    }
  }

  int unary(std::size_t depth) {
    enter(depth);
    skip_space();
    const std::size_t at = pos_;
    if (accept('-')) {
      ExprNode n;
      n.op = Op::neg;
      n.a = unary(depth + 1);
      n.column = at + 1;
      return add(n);
    }
    if (accept('+')) return unary(depth + 1);
    return power(depth);
  }

  int power(std::size_t depth) {
    const int base = primary(depth);
    skip_space();
    const std::size_t at = pos_;
    if (!accept('^')) return base;
    const int exponent = unary(depth + 1);
    return make_pow(base, exponent, at + 1);
  }

  // A constant exponent is folded, so x^2 is defined for negative x.
  int make_pow(int base, int exponent, std::size_t column) {
    if (!uses_variable(exponent)) {
      ExprNode n;
      n.op = Op::pow_constant;
      n.a = base;
      n.value = fold(exponent);
      n.column = column;
      return add(n);
    }
    return binary(Op::pow, base, exponent, column);
  }

  bool uses_variable(int i) const {
    const ExprNode& n = e_.nodes_[static_cast<std::size_t>(i)];
    if (n.op == Op::variable) return true;
    return (n.a >= 0 && uses_variable(n.a)) || (n.b >= 0 && uses_variable(n.b));
  }

  double fold(int i) const { return e_.eval<double>(i, std::span<const double>()); }

  int primary(std::size_t depth) {
    enter(depth);
    skip_space();
    if (pos_ >= text_.size()) fail("the equation ends where an operand was expected");
    const char c = text_[pos_];
    const std::size_t start = pos_;
    if (c == '(') {
      ++pos_;
      const int inner = expression(depth + 1);
      if (!accept(')')) fail("missing ')' to close the '(' at column " + std::to_string(start + 1));
      return inner;
    }
    if (std::isdigit(static_cast<unsigned char>(c)) || c == '.') return number();
    if (is_name_start(c)) {
      while (pos_ < text_.size() && is_name_char(text_[pos_])) ++pos_;
      const std::string name(text_.substr(start, pos_ - start));
      skip_space();
      if (pos_ < text_.size() && text_[pos_] == '(') return call(name, start, depth);
      if (name == "pi") {
        ExprNode n;
        n.op = Op::constant;
        n.value = std::numbers::pi;
        n.column = start + 1;
        return add(n);
      }
      return variable(name, start);
    }
    fail("unexpected '" + std::string(1, c) + "': expected a number, a name or '('");
  }

  int number() {
    const std::size_t start = pos_;
    double value = 0.0;
    const char* first = text_.data() + pos_;
    const char* last = text_.data() + text_.size();
    const auto [ptr, ec] = std::from_chars(first, last, value);
    if (ec != std::errc() || !std::isfinite(value)) {
      fail("malformed or out-of-range number");
    }
    pos_ += static_cast<std::size_t>(ptr - first);
    if (pos_ < text_.size() && is_name_char(text_[pos_])) {
      fail_at(pos_, "unexpected '" + std::string(1, text_[pos_]) + "' after the number '" +
                        std::string(text_.substr(start, pos_ - start)) + "'");
    }
    ExprNode n;
    n.op = Op::constant;
    n.value = value;
    n.column = start + 1;
    return add(n);
  }

  int variable(const std::string& name, std::size_t start) {
    int slot = -1;
    for (std::size_t i = 0; i < e_.names_.size(); ++i) {
      if (e_.names_[i] == name) slot = static_cast<int>(i);
    }
    if (slot < 0) {
      slot = static_cast<int>(e_.names_.size());
      e_.names_.push_back(name);
      e_.name_columns_.push_back(start + 1);
    }
    ExprNode n;
    n.op = Op::variable;
    n.var = slot;
    n.column = start + 1;
    return add(n);
  }

  int call(const std::string& name, std::size_t start, std::size_t depth) {
    const FunctionInfo* f = nullptr;
    for (const auto& info : kFunctions) {
      if (info.name == name) f = &info;
    }
    if (f == nullptr) {
      fail_at(start, "unknown function '" + name +
                         "': expected one of sin cos tan asin acos atan atan2 exp log log10 sqrt "
                         "abs pow min max");
    }
    accept('(');
    std::vector<int> args;
    skip_space();
    if (!(pos_ < text_.size() && text_[pos_] == ')')) {
      args.push_back(expression(depth + 1));
      while (accept(',')) args.push_back(expression(depth + 1));
    }
    if (!accept(')')) fail("missing ')' to close the call of " + name + "()");
    if (static_cast<int>(args.size()) != f->arity) {
      fail_at(start, name + "() takes " + std::to_string(f->arity) + " argument" +
                         (f->arity == 1 ? "" : "s") + ", got " + std::to_string(args.size()));
    }
    if (f->op == Op::pow) return make_pow(args[0], args[1], start + 1);
    ExprNode n;
    n.op = f->op;
    n.a = args[0];
    n.b = f->arity == 2 ? args[1] : -1;
    n.column = start + 1;
    return add(n);
  }

  std::string_view text_;
  SourceLocation where_;
  std::size_t pos_ = 0;
  Expression e_;
};

Expression Expression::parse(std::string_view text, const SourceLocation& where) {
  return ExpressionParser(text, where).run();
}

Expression Expression::substitute(const std::vector<int>& slots,
                                  const std::vector<const Expression*>& replace,
                                  const std::vector<std::string>& new_names) const {
  Expression out;
  out.names_ = new_names;
  out.name_columns_.assign(new_names.size(), 0);
  // Copies node i of `from` (whose variables are already in the new list when from != this).
  std::function<int(const Expression&, int, bool)> copy = [&](const Expression& from, int i,
                                                              bool top) -> int {
    ExprNode n = from.nodes_[static_cast<std::size_t>(i)];
    if (n.op == Op::variable && top) {
      const auto s = static_cast<std::size_t>(n.var);
      if (replace[s] != nullptr) return copy(*replace[s], replace[s]->root_, false);
      n.var = slots[s];
    }
    if (n.a >= 0) n.a = copy(from, n.a, top);
    if (n.b >= 0) n.b = copy(from, n.b, top);
    out.nodes_.push_back(n);
    return static_cast<int>(out.nodes_.size()) - 1;
  };
  out.root_ = copy(*this, root_, true);
  return out;
}

Expression Expression::scaled(const std::vector<double>& factors) const {
  if (factors.size() != nodes_.size()) throw Error("Expression::scaled: one factor per node");
  Expression out = *this;
  out.nodes_.clear();
  std::function<int(int)> copy = [&](int i) -> int {
    ExprNode n = nodes_[static_cast<std::size_t>(i)];
    if (n.a >= 0) n.a = copy(n.a);
    if (n.b >= 0) n.b = copy(n.b);
    out.nodes_.push_back(n);
    const int at = static_cast<int>(out.nodes_.size()) - 1;
    const double f = factors[static_cast<std::size_t>(i)];
    if (f == 1.0) return at;
    ExprNode c;
    c.op = Op::constant;
    c.value = f;
    c.column = n.column;
    out.nodes_.push_back(c);
    ExprNode m;
    m.op = Op::mul;
    m.a = at;
    m.b = static_cast<int>(out.nodes_.size()) - 1;
    m.column = n.column;
    out.nodes_.push_back(m);
    return static_cast<int>(out.nodes_.size()) - 1;
  };
  out.root_ = copy(root_);
  return out;
}

namespace {

// Binding strength for printing: sums 1, products 2, unary minus 3, powers 4, atoms 5.
int binding(Op op) {
  switch (op) {
    case Op::add:
    case Op::sub:
      return 1;
    case Op::mul:
    case Op::div:
      return 2;
    case Op::neg:
      return 3;
    case Op::pow:
    case Op::pow_constant:
      return 4;
    default:
      return 5;
  }
}

std::string_view function_name(Op op) {
  for (const auto& info : kFunctions) {
    if (info.op == op) return info.name;
  }
  return "?";
}

}  // namespace

std::string Expression::text(int node) const {
  const ExprNode& n = nodes_.at(static_cast<std::size_t>(node));
  auto operand = [&](int i, int min_binding) {
    const std::string t = text(i);
    return binding(nodes_[static_cast<std::size_t>(i)].op) < min_binding ? "(" + t + ")" : t;
  };
  switch (n.op) {
    case Op::constant:
      return format_number(n.value);
    case Op::variable:
      return names_.at(static_cast<std::size_t>(n.var));
    case Op::add:
      return operand(n.a, 1) + " + " + operand(n.b, 1);
    case Op::sub:
      return operand(n.a, 1) + " - " + operand(n.b, 2);
    case Op::mul:
      return operand(n.a, 2) + " * " + operand(n.b, 2);
    case Op::div:
      return operand(n.a, 2) + " / " + operand(n.b, 3);
    case Op::neg:
      return "-" + operand(n.a, 3);
    case Op::pow:
      return operand(n.a, 5) + "^" + operand(n.b, 5);
    case Op::pow_constant:
      return operand(n.a, 5) + "^" + format_number(n.value);
    default:
      break;
  }
  std::string s = std::string(function_name(n.op)) + "(" + text(n.a);
  if (n.b >= 0) s += ", " + text(n.b);
  return s + ")";
}

}  // namespace accelcal::uncertainty
