#include "allan_sums.hpp"

#include <algorithm>
#include <atomic>
#include <cstring>
#include <thread>

#include "clones.hpp"

namespace accelcal::stats::detail {

namespace {

// The sum of (x[i + 2m] - 2 x[i + m] + x[i])^2 over i < n in 8 lanes of double, the lanes added
// pairwise at the end: the same operations in the same order on every instruction set.
ACCELCAL_CLONES
double block_sum_of_squares(const double* x, std::size_t m, std::size_t n) {
  const double* x1 = x + m;
  const double* x2 = x + 2 * m;
  double lane[8] = {0, 0, 0, 0, 0, 0, 0, 0};
  std::size_t i = 0;
  for (; i + 8 <= n; i += 8) {
    for (std::size_t l = 0; l < 8; ++l) {
      const double d = x2[i + l] - 2.0 * x1[i + l] + x[i + l];
      lane[l] += d * d;
    }
  }
  double tail = 0.0;
  for (; i < n; ++i) {
    const double d = x2[i] - 2.0 * x1[i] + x[i];
    tail += d * d;
  }
  return ((lane[0] + lane[1]) + (lane[2] + lane[3])) + ((lane[4] + lane[5]) + (lane[6] + lane[7])) +
         tail;
}

// Four doubles as one value (GCC and Clang vector extension): each operation is the same
// operation on each of the four. Two of them hold the eight lanes of block_sum_of_squares (one
// of eight doubles would do, but GCC 12 lowers it badly for AVX2: slower than the plain loop).
typedef double Quad __attribute__((vector_size(32)));

// block_sum_of_squares for the C factors m, 2m, ..., 2^(C-1) m over the same n terms (n a
// multiple of 8) in one sweep: the streams x[i + 2^k m] they share are loaded once for all of
// them. Each factor's sum is exactly block_sum_of_squares's: the same lanes in the same order.
template <std::size_t C>
ACCELCAL_CLONES void chain_sums_of_squares(const double* x, std::size_t m, std::size_t n,
                                           double* out) {
  Quad low[C] = {}, high[C] = {};  // lanes 0-3 and 4-7
  for (std::size_t i = 0; i < n; i += 8) {
    Quad x0_low, x0_high, x1_low, x1_high, x2_low, x2_high;  // unaligned loads
    std::memcpy(&x0_low, x + i, sizeof(Quad));
    std::memcpy(&x0_high, x + i + 4, sizeof(Quad));
    std::memcpy(&x1_low, x + i + m, sizeof(Quad));
    std::memcpy(&x1_high, x + i + m + 4, sizeof(Quad));
    for (std::size_t k = 0; k < C; ++k) {
      const double* x2 = x + i + (m << (k + 1));
      std::memcpy(&x2_low, x2, sizeof(Quad));
      std::memcpy(&x2_high, x2 + 4, sizeof(Quad));
      const Quad d_low = x2_low - 2.0 * x1_low + x0_low;
      const Quad d_high = x2_high - 2.0 * x1_high + x0_high;
      low[k] += d_low * d_low;
      high[k] += d_high * d_high;
      x1_low = x2_low;  // factor 2^(k+1) m's x1 is this one's x2
      x1_high = x2_high;
    }
  }
  for (std::size_t k = 0; k < C; ++k) {
    const Quad& a = low[k];
    const Quad& b = high[k];
    out[k] = ((a[0] + a[1]) + (a[2] + a[3])) + ((b[0] + b[1]) + (b[2] + b[3])) + 0.0;
  }
}

constexpr std::size_t kChain = 8;  // factors summed in one sweep at most

void chain_sums(std::size_t c, const double* x, std::size_t m, std::size_t n, double* out) {
  switch (c) {
    case 2:
      return chain_sums_of_squares<2>(x, m, n, out);
    case 3:
      return chain_sums_of_squares<3>(x, m, n, out);
    case 4:
      return chain_sums_of_squares<4>(x, m, n, out);
    case 5:
      return chain_sums_of_squares<5>(x, m, n, out);
    case 6:
      return chain_sums_of_squares<6>(x, m, n, out);
    case 7:
      return chain_sums_of_squares<7>(x, m, n, out);
    default:
      return chain_sums_of_squares<kChain>(x, m, n, out);
  }
}

// Every tau's sum of block b's terms into part[k] (left 0 for a tau with no terms there).
void block_sums(std::span<const SecondDifferenceSeries> ts, std::size_t b, std::size_t block_terms,
                double* part) {
  const std::size_t start = b * block_terms;
  for (std::size_t k = 0; k < ts.size();) {
    const SecondDifferenceSeries& t = ts[k];
    if (start >= t.terms) {
      ++k;
      continue;
    }
    // Octave factors over the same phase, each with a whole block here, go in one sweep.
    std::size_t c = 1;
    while (c < kChain && k + c < ts.size() && ts[k + c].base == t.base &&
           ts[k + c].m == (t.m << c) && start + block_terms <= ts[k + c].terms) {
      ++c;
    }
    if (c >= 2) {
      chain_sums(c, t.base + start, t.m, block_terms, part + k);
      k += c;
      continue;
    }
    const std::size_t end = std::min(t.terms, start + block_terms);
    part[k] = block_sum_of_squares(t.base + start, t.m, end - start);
    ++k;
  }
}

// Those of gathers that lie in x[lo, hi).
void gather(const double* x, std::size_t lo, std::size_t hi, std::span<PhaseSamples> gathers) {
  for (PhaseSamples& g : gathers) {
    const std::size_t last = std::min(g.at.size(), (hi + g.m - 1) / g.m);
    for (std::size_t j = (lo + g.m - 1) / g.m; j < last; ++j) g.at[j] = x[j * g.m];
  }
}

}  // namespace

std::vector<long double> fused_second_difference_sums(std::span<const SecondDifferenceSeries> ts,
                                                      std::span<PhaseSamples> gathers,
                                                      const double* x, std::size_t nx) {
  constexpr std::size_t kBlockTerms = 65536;
  std::size_t longest = 0;
  for (const auto& t : ts) longest = std::max(longest, t.terms);
  const std::size_t blocks = (longest + kBlockTerms - 1) / kBlockTerms;
  const std::size_t n_tau = ts.size();
  std::vector<double> part(blocks * n_tau, 0.0);
  // The blocks taken one at a time by two threads from a shared count: the later blocks have
  // fewer taus' terms, and a core the machine slows does fewer of them.
  std::atomic<std::size_t> next{0};
  auto work = [&] {
    for (std::size_t b = next++; b < blocks; b = next++) {
      block_sums(ts, b, kBlockTerms, part.data() + b * n_tau);
      if (!gathers.empty()) {
        gather(x, b * kBlockTerms, b + 1 == blocks ? nx : (b + 1) * kBlockTerms, gathers);
      }
    }
  };
  if (longest < 400000) {
    work();
  } else {
    std::thread worker(work);
    work();
    worker.join();
  }
  // The totals in a fixed order whatever thread made which block: the blocks of each half in
  // order, in long double, then the halves (one run of blocks for short records).
  auto total = [&](std::size_t b0, std::size_t b1) {
    std::vector<long double> acc(n_tau, 0.0L);
    for (std::size_t b = b0; b < b1; ++b) {
      for (std::size_t k = 0; k < n_tau; ++k) acc[k] += part[b * n_tau + k];
    }
    return acc;
  };
  if (longest < 400000) return total(0, blocks);
  std::vector<long double> first = total(0, blocks / 2);
  const std::vector<long double> second = total(blocks / 2, blocks);
  for (std::size_t k = 0; k < n_tau; ++k) first[k] += second[k];
  return first;
}

}  // namespace accelcal::stats::detail
