// Coverage intervals of [JCGM101] 7.7 from M model values without sorting them all.
#include <bit>
#include <cmath>

#include <fmt/format.h>

#include "mc_internal.hpp"

namespace accelcal::uncertainty {

namespace detail {

namespace {

// Order-preserving map of doubles (no NaN) to unsigned integers, and back.
std::uint64_t key(double d) {
  const auto u = std::bit_cast<std::uint64_t>(d);
  return (u >> 63) != 0 ? ~u : u | 0x8000000000000000ULL;
}
double value(std::uint64_t k) {
  return std::bit_cast<double>((k >> 63) != 0 ? k & 0x7fffffffffffffffULL : ~k);
}

// LSD radix sort of n keys on 11-bit digits, skipping digits all keys share (the high digits,
// for values of one magnitude). `tmp` has room for n; returns where the sorted keys are.
std::uint64_t* radix_sort(std::uint64_t* a, std::uint64_t* tmp, std::size_t n) {
  constexpr int kBits = 11;
  constexpr int kDigits = 6;  // 66 bits >= 64
  constexpr std::size_t kBuckets = std::size_t{1} << kBits;
  std::vector<std::size_t> count(kDigits * kBuckets, 0);
  for (std::size_t i = 0; i < n; ++i) {
    for (int d = 0; d < kDigits; ++d) {
      count[static_cast<std::size_t>(d) * kBuckets + ((a[i] >> (d * kBits)) & (kBuckets - 1))]++;
    }
  }
  for (int d = 0; d < kDigits; ++d) {
    std::size_t* c = &count[static_cast<std::size_t>(d) * kBuckets];
    if (*std::max_element(c, c + kBuckets) == n) continue;  // every key has this digit
    std::size_t sum = 0;
    for (std::size_t k = 0; k < kBuckets; ++k) {
      const std::size_t t = c[k];
      c[k] = sum;
      sum += t;
    }
    for (std::size_t i = 0; i < n; ++i) tmp[c[(a[i] >> (d * kBits)) & (kBuckets - 1)]++] = a[i];
    std::swap(a, tmp);
  }
  return a;
}

// Both intervals from the sorted keys of the L smallest values (low, ranks 1..) and of the L
// largest (high, ranks ..M). Among intervals of equal width the symmetric one is kept.
CoverageIntervals from_tails(const std::uint64_t* low, const std::uint64_t* high,
                             std::size_t high_size, std::size_t m, std::size_t q) {
  const std::size_t l = m - q;
  const std::size_t r_sym = (l + 1) / 2;  // 1-based
  auto lower = [&](std::size_t r) { return value(low[r - 1]); };
  auto upper = [&](std::size_t r) { return value(high[high_size - (m - (r + q)) - 1]); };
  CoverageIntervals out;
  out.symmetric = {lower(r_sym), upper(r_sym)};
  out.shortest = out.symmetric;
  double width = out.shortest.high - out.shortest.low;
  for (std::size_t r = 1; r <= l; ++r) {
    const double w = upper(r) - lower(r);
    if (w < width) {
      width = w;
      out.shortest = {lower(r), upper(r)};
    }
  }
  return out;
}

}  // namespace

// [JCGM101] 7.7: q = pM (integer part of pM + 1/2); the probabilistically symmetric interval is
// [y_(r), y_(r+q)] with r = (M - q)/2, or (M - q + 1)/2 when M - q is odd; the shortest is the
// narrowest [y_(r), y_(r+q)], r = 1 .. M - q. Only the L = M - q smallest and L largest values
// take part: a fine histogram finds them, they are copied out as sort keys, and only they are
// sorted.
CoverageIntervals intervals_of(std::span<const double> y, double p, double lo, double hi,
                               unsigned threads, std::vector<std::uint32_t> fine) {
  const std::size_t m = y.size();
  const auto q = static_cast<std::size_t>(std::floor(p * static_cast<double>(m) + 0.5));
  if (q >= m) {
    throw Error(
        fmt::format("{} trials are too few for a {} coverage interval: M - pM must be at "
                    "least 1 (JCGM 101 7.2.1 asks for M >= 1e4 / (1 - p))",
                    m, p));
  }
  const std::size_t l = m - q;
  CoverageIntervals out;
  if (!(hi > lo)) {
    out.symmetric = out.shortest = {lo, hi};
    return out;
  }
  const std::uint64_t segments = (m + kBlock - 1) / kBlock;
  std::size_t below = 0, b_lo = 0, above = 0, b_hi = kFineBins - 1;
  const double scale = static_cast<double>(kFineBins) / (hi - lo);
  if (m >= kMinFineValues) {
    std::vector<std::vector<std::uint32_t>> hist;
    if (fine.empty()) {
      hist.assign(threads, std::vector<std::uint32_t>(kFineBins, 0));
      parallel_for(segments, threads, [&](std::uint64_t s, unsigned id) {
        const std::size_t a = s * kBlock;
        const std::size_t b = std::min<std::size_t>(m, a + kBlock);
        auto& h = hist[id];
        for (std::size_t i = a; i < b; ++i) h[fine_bin(y[i], lo, scale)]++;
      });
      for (std::size_t t = 1; t < hist.size(); ++t) {
        for (std::size_t b = 0; b < kFineBins; ++b) hist[0][b] += hist[t][b];
      }
      fine = std::move(hist[0]);
    }
    const std::span<const std::uint32_t> counts = fine;
    for (; b_lo < kFineBins; ++b_lo) {
      below += counts[b_lo];
      if (below >= l) break;
    }
    for (;; --b_hi) {
      above += counts[b_hi];
      if (above >= l || b_hi == 0) break;
    }
    std::vector<std::uint32_t>().swap(fine);  // its memory back before the tails take theirs
  } else {
    b_lo = kFineBins;  // small: no histogram, sort everything
  }
  if (b_lo >= b_hi) {  // the tails meet (p near or below 1/2, or few values)
    HugeArray<std::uint64_t> keys(2 * m);
    for (std::size_t i = 0; i < m; ++i) keys.data()[i] = key(y[i]);
    const std::uint64_t* sorted = radix_sort(keys.data(), keys.data() + m, m);
    return from_tails(sorted, sorted, m, m, q);
  }
  // The histogram gave the tails' exact sizes; segments claim slots in them as they go (the
  // order within a tail does not matter: it is sorted next).
  HugeArray<std::uint64_t> arena(2 * (below + above));
  std::uint64_t* low = arena.data();
  std::uint64_t* high = low + below;
  std::uint64_t* low_tmp = high + above;
  std::uint64_t* high_tmp = low_tmp + below;
  std::atomic<std::size_t> low_used{0}, high_used{0};
  // fine_bin(v) = min(floor(at), kFineBins - 1) for at = (v - lo) scale >= 0: at most b_lo when
  // at < b_lo + 1 (any at for the last bin), at least b_hi when at >= b_hi.
  const double low_edge = b_lo + 1 >= kFineBins ? HUGE_VAL : static_cast<double>(b_lo + 1);
  const double high_edge = static_cast<double>(b_hi);
  // Each thread gathers keys a chunk of a segment at a time, written without a branch: every
  // key is stored at the next free place, and the place taken only if the value belongs (the
  // tails' members come in random order, and a branch on them would be mispredicted about once
  // in ten). A value is in one tail at most (b_lo < b_hi): low keys fill the chunk's buffer from
  // the front, high keys from the back, and the two never meet.
  constexpr std::size_t kChunk = 2048;
  std::vector<std::vector<std::uint64_t>> chunk_of(threads, std::vector<std::uint64_t>(kChunk));
  parallel_for(segments, threads, [&](std::uint64_t s, unsigned id) {
    std::uint64_t* buffer = chunk_of[id].data();
    const double* v = y.data();
    const std::size_t end = std::min<std::size_t>(m, (s + 1) * kBlock);
    for (std::size_t a = s * kBlock; a < end; a += kChunk) {
      const std::size_t b = std::min(end, a + kChunk);
      std::size_t n_low = 0, n_high = 0;
      for (std::size_t i = a; i < b; ++i) {
        const double at = (v[i] - lo) * scale;
        const std::uint64_t k = key(v[i]);
        buffer[n_low] = k;
        n_low += at < low_edge ? 1 : 0;
        buffer[kChunk - 1 - n_high] = k;
        n_high += at >= high_edge ? 1 : 0;
      }
      std::copy(buffer, buffer + n_low, low + low_used.fetch_add(n_low));
      std::copy(buffer + kChunk - n_high, buffer + kChunk, high + high_used.fetch_add(n_high));
    }
  });
  const std::uint64_t* sorted[2] = {nullptr, nullptr};
  parallel_for(2, threads, [&](std::uint64_t which, unsigned) {
    sorted[which] =
        which == 0 ? radix_sort(low, low_tmp, below) : radix_sort(high, high_tmp, above);
  });
  return from_tails(sorted[0], sorted[1], above, m, q);
}

}  // namespace detail

CoverageIntervals coverage_intervals(std::span<const double> values, double p, double lo,
                                     double hi) {
  for (double v : values) {
    if (!std::isfinite(v)) throw Error("coverage_intervals: a value is not finite");
  }
  return detail::intervals_of(values, p, lo, hi, 1);
}

}  // namespace accelcal::uncertainty
