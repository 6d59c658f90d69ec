// Draws the inputs of a measurement model for Monte Carlo trials ([JCGM101] 6.4).
//
// Each input is its estimate plus one draw of every component. Components of uncorrelated inputs
// are drawn independently. Correlated inputs (each with a single component) are drawn through a
// Gaussian copula: correlated standard normals z = L n (L a square root of the correlation
// matrix), then each normal input as u z and each other input by its inverse distribution
// function at Phi(z). For normal inputs this is exactly the multivariate normal of
// [JCGM101] 6.4.8; for others the rank correlation is kept and the linear correlation comes out
// slightly weaker than the coefficient given (documented in docs/monte-carlo.md).
#pragma once

#include <Eigen/Dense>
#include <cstddef>
#include <span>
#include <vector>

#include "accelcal/uncertainty/input.hpp"
#include "accelcal/uncertainty/random.hpp"

namespace accelcal::uncertainty {

/// The random streams of one block of trials.
struct TrialStreams {
  explicit TrialStreams(std::uint64_t seed, std::uint64_t block)
      : uniform(stream_seed(seed, 2 * block)), scalar(stream_seed(seed, 2 * block + 1)) {}
  Xoshiro256ppX8 uniform;
  Xoshiro256pp scalar;
};

class InputSampler {
 public:
  /// Throws accelcal::Error if a correlated input has more than one component.
  InputSampler(const std::vector<Input>& inputs, const Eigen::MatrixXd& correlation);

  std::size_t inputs() const { return values_.size(); }

  /// Writes n <= kChunk trials of every input: x[i][t]. `scratch` is per thread.
  void sample(TrialStreams& streams, std::span<double* const> x, std::size_t n,
              std::vector<double>& scratch) const;

  static constexpr std::size_t kChunk = 1024;

 private:
  struct Draw {
    std::size_t input;
    Component component;
  };
  std::vector<double> values_;
  std::vector<Draw> independent_;
  std::vector<Draw> correlated_;  ///< one per correlated input, in the order of the factor
  Eigen::MatrixXd factor_;        ///< L with L L^T = R of the correlated inputs
};

}  // namespace accelcal::uncertainty
