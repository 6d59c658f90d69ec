#include "batch_eval.hpp"

#include <bit>
#include <cmath>
#include <cstdint>
#include <map>
#include <tuple>

#include "batch_math.hpp"

#include "clones.hpp"

namespace accelcal::uncertainty {

namespace {

ACCELCAL_CLONES
void run(Op op, const double* __restrict a, const double* __restrict b, double c,
         double* __restrict y, std::size_t n) {
  switch (op) {
    case Op::add:
      for (std::size_t i = 0; i < n; ++i) y[i] = a[i] + b[i];
      return;
    case Op::sub:
      for (std::size_t i = 0; i < n; ++i) y[i] = a[i] - b[i];
      return;
    case Op::mul:
      for (std::size_t i = 0; i < n; ++i) y[i] = a[i] * b[i];
      return;
    case Op::div:
      for (std::size_t i = 0; i < n; ++i) y[i] = a[i] / b[i];
      return;
    case Op::neg:
      for (std::size_t i = 0; i < n; ++i) y[i] = -a[i];
      return;
    case Op::sqrt:
      for (std::size_t i = 0; i < n; ++i) y[i] = std::sqrt(a[i]);
      return;
    case Op::abs:
      for (std::size_t i = 0; i < n; ++i) y[i] = std::fabs(a[i]);
      return;
    case Op::min:
      // Same selection as the scalar tree: the right operand only when strictly smaller.
      for (std::size_t i = 0; i < n; ++i) y[i] = b[i] < a[i] ? b[i] : a[i];
      return;
    case Op::max:
      for (std::size_t i = 0; i < n; ++i) y[i] = a[i] < b[i] ? b[i] : a[i];
      return;
    case Op::pow_constant:
      if (c == 2.0) {
        for (std::size_t i = 0; i < n; ++i) y[i] = a[i] * a[i];
      } else {
        for (std::size_t i = 0; i < n; ++i) y[i] = std::pow(a[i], c);
      }
      return;
    default:
      break;
  }
  // Library functions without a vector form here: scalar calls, still one loop per chunk.
  for (std::size_t i = 0; i < n; ++i) {
    switch (op) {
      case Op::pow:
        y[i] = std::pow(a[i], b[i]);
        break;
      case Op::tan:
        y[i] = std::tan(a[i]);
        break;
      case Op::asin:
        y[i] = std::asin(a[i]);
        break;
      case Op::acos:
        y[i] = std::acos(a[i]);
        break;
      case Op::atan:
        y[i] = std::atan(a[i]);
        break;
      case Op::atan2:
        y[i] = std::atan2(a[i], b[i]);
        break;
      case Op::exp:
        y[i] = std::exp(a[i]);
        break;
      case Op::log:
        y[i] = std::log(a[i]);
        break;
      case Op::log10:
        y[i] = std::log10(a[i]);
        break;
      default:
        break;
    }
  }
}

}  // namespace

BatchEvaluator::BatchEvaluator(const Expression& e) {
  const auto& nodes = e.nodes();
  // Identical subtrees (cos(t0) written twice, say) share one register: each node is mapped to
  // the first node with the same operation, constant and (already mapped) operands.
  std::vector<int> same(nodes.size());
  std::map<std::tuple<int, std::uint64_t, int, int, int>, int> seen;
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    const ExprNode& n = nodes[i];
    const int a = n.a >= 0 ? same[static_cast<std::size_t>(n.a)] : -1;
    const int b = n.b >= 0 ? same[static_cast<std::size_t>(n.b)] : -1;
    const auto key =
        std::make_tuple(static_cast<int>(n.op), std::bit_cast<std::uint64_t>(n.value), n.var, a, b);
    same[i] = seen.emplace(key, static_cast<int>(i)).first->second;
  }
  variable_of_register_.assign(nodes.size(), -1);
  std::vector<int> storage_index(nodes.size(), -1);
  int computed = 0;
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    if (same[i] != static_cast<int>(i)) continue;
    const ExprNode& n = nodes[i];
    if (n.op == Op::variable) {
      variable_of_register_[i] = n.var;
      continue;
    }
    storage_index[i] = computed++;
    if (n.op != Op::constant) {
      const int a = n.a >= 0 ? same[static_cast<std::size_t>(n.a)] : -1;
      const int b = n.b >= 0 ? same[static_cast<std::size_t>(n.b)] : -1;
      code_.push_back({n.op, static_cast<int>(i), a, b, n.value});
    }
  }
  storage_.assign(static_cast<std::size_t>(computed) * kChunk, 0.0);
  reg_.assign(nodes.size(), nullptr);
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    if (storage_index[i] < 0) continue;
    double* p = storage_.data() + static_cast<std::size_t>(storage_index[i]) * kChunk;
    reg_[i] = p;
    if (nodes[i].op == Op::constant) {
      for (std::size_t t = 0; t < kChunk; ++t) p[t] = nodes[i].value;
    }
  }
  result_ = same[static_cast<std::size_t>(e.root())];
}

void BatchEvaluator::evaluate(std::span<const double* const> inputs, double* out, std::size_t n) {
  for (std::size_t i = 0; i < variable_of_register_.size(); ++i) {
    if (variable_of_register_[i] >= 0) {
      reg_[i] = inputs[static_cast<std::size_t>(variable_of_register_[i])];
    }
  }
  for (const Instruction& ins : code_) {
    double* y = const_cast<double*>(reg_[static_cast<std::size_t>(ins.dst)]);
    const double* a = ins.a >= 0 ? reg_[static_cast<std::size_t>(ins.a)] : nullptr;
    const double* b = ins.b >= 0 ? reg_[static_cast<std::size_t>(ins.b)] : nullptr;
    if (ins.op == Op::sin) {
      batch::sin(a, y, n);
    } else if (ins.op == Op::cos) {
      batch::cos(a, y, n);
    } else {
      run(ins.op, a, b, ins.value, y, n);
    }
  }
  const double* r = reg_[static_cast<std::size_t>(result_)];
  for (std::size_t t = 0; t < n; ++t) out[t] = r[t];
}

}  // namespace accelcal::uncertainty
