// Evaluation of an expression tree over arrays of trials: the tree is flattened once into a
// list of instructions, each run as one tight loop over a chunk of trials, so there is no
// per-trial dispatch and no allocation while evaluating.
#pragma once

#include <cstddef>
#include <span>
#include <vector>

#include "accelcal/uncertainty/expression.hpp"

namespace accelcal::uncertainty {

class BatchEvaluator {
 public:
  /// Trials per evaluate() call at most.
  static constexpr std::size_t kChunk = 1024;

  explicit BatchEvaluator(const Expression& e);

  /// out[t] = f(inputs[0][t], inputs[1][t], ...) for t < n <= kChunk. `inputs` holds one array
  /// per variable slot of the expression. Uses this object's registers: one evaluator per thread.
  void evaluate(std::span<const double* const> inputs, double* out, std::size_t n);

 private:
  struct Instruction {
    Op op;
    int dst;
    int a;  ///< register, or -1
    int b;
    double value;
  };
  std::vector<Instruction> code_;
  std::vector<int> variable_of_register_;  ///< -1 unless the register is an input array
  std::vector<double> storage_;            ///< kChunk doubles per computed register
  std::vector<const double*> reg_;         ///< where each register's values are
  int result_ = -1;
};

}  // namespace accelcal::uncertainty
