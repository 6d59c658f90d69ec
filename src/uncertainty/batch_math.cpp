#include "batch_math.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>

#include "accelcal/uncertainty/random.hpp"

#include "clones.hpp"

namespace accelcal::uncertainty {

namespace {

// One step of the eight lanes; r gets their outputs.
[[gnu::always_inline]] inline void step(std::uint64_t (&s)[4][Xoshiro256ppX8::kLanes],
                                        std::uint64_t (&r)[Xoshiro256ppX8::kLanes]) {
  for (std::size_t l = 0; l < Xoshiro256ppX8::kLanes; ++l) {
    r[l] = rotl(s[0][l] + s[3][l], 23) + s[0][l];
    const std::uint64_t t = s[1][l] << 17;
    s[2][l] ^= s[0][l];
    s[3][l] ^= s[1][l];
    s[1][l] ^= s[2][l];
    s[0][l] ^= s[3][l];
    s[2][l] ^= t;
    s[3][l] = rotl(s[3][l], 45);
  }
}

// The top 53 bits as an integer, exactly representable, times 2^-53.
inline double unit_interval(std::uint64_t r) {
  return static_cast<double>(r >> 11) * 0x1.0p-53;
}

}  // namespace

ACCELCAL_CLONES
void Xoshiro256ppX8::fill_uniform(double* out, std::size_t n) {
  for (std::size_t i = 0; i < n; i += kLanes) {
    std::uint64_t r[kLanes];
    step(s_, r);
    const std::size_t m = n - i < kLanes ? n - i : kLanes;
    for (std::size_t l = 0; l < m; ++l) out[i + l] = unit_interval(r[l]);
  }
}

ACCELCAL_CLONES
void Xoshiro256ppX8::add_uniform(double* x, std::size_t n, double w, double c) {
  for (std::size_t i = 0; i < n; i += kLanes) {
    std::uint64_t r[kLanes];
    step(s_, r);
    const std::size_t m = n - i < kLanes ? n - i : kLanes;
    for (std::size_t l = 0; l < m; ++l) x[i + l] += w * unit_interval(r[l]) + c;
  }
}

namespace batch {

namespace {

// pi/2 split so that q * kPio2a and q * kPio2b are exact for |q| < 2^26 ([Moshier1989], the
// DP1..DP3 of sin.c, doubled).
constexpr double kTwoOverPi = 0.63661977236758134308;
constexpr double kPio2a = 1.57079625129699707031e0;
constexpr double kPio2b = 7.54978941586159635336e-8;
constexpr double kPio2c = 5.39030285815811905290e-15;
constexpr double kRoundMagic = 6755399441055744.0;  // 1.5 * 2^52: adding it rounds to integer
constexpr double kLargest = 1e6;

// Cephes sin.c coefficients: sin r = r + r^3 S(r^2), cos r = 1 - r^2/2 + r^4 C(r^2).
constexpr double kS0 = 1.58962301576546568060e-10;
constexpr double kS1 = -2.50507477628578072866e-8;
constexpr double kS2 = 2.75573136213857245213e-6;
constexpr double kS3 = -1.98412698295895385996e-4;
constexpr double kS4 = 8.33333333332211858878e-3;
constexpr double kS5 = -1.66666666666666307295e-1;
constexpr double kC0 = -1.13585365213876817300e-11;
constexpr double kC1 = 2.08757008419747316778e-9;
constexpr double kC2 = -2.75573141792967388112e-7;
constexpr double kC3 = 2.48015872888517045348e-5;
constexpr double kC4 = -1.38888888888730564116e-3;
constexpr double kC5 = 4.16666666666665929218e-2;

// x 2/pi + 1.5 2^52: its low bits are the quadrant, round(x 2/pi), as an integer.
inline double shifted_of(double x) {
  return x * kTwoOverPi + kRoundMagic;
}

// r = x - q pi/2 in three parts (exact products), |r| <= pi/4.
inline double reduced(double x, double q) {
  return ((x - q * kPio2a) - q * kPio2b) - q * kPio2c;
}

// sin r and cos r on [-pi/4, pi/4], z = r^2.
inline double sin_poly(double r, double z) {
  return r + r * z * (((((kS0 * z + kS1) * z + kS2) * z + kS3) * z + kS4) * z + kS5);
}
inline double cos_poly(double z) {
  return 1.0 - 0.5 * z + z * z * (((((kC0 * z + kC1) * z + kC2) * z + kC3) * z + kC4) * z + kC5);
}

// One element; `phase` 0 for sin, 1 for cos (cos x = sin(x + pi/2): one more quadrant).
inline double sincos_one(double x, std::uint64_t phase) {
  const double shifted = shifted_of(x);
  const double q = shifted - kRoundMagic;
  const std::uint64_t quadrant = std::bit_cast<std::uint64_t>(shifted) + phase;
  const double r = reduced(x, q);
  const double z = r * r;
  const double s = sin_poly(r, z);
  const double c = cos_poly(z);
  // Select and sign by bit masks, not branches, so that the loop vectorises.
  const std::uint64_t odd = 0 - (quadrant & 1);
  const std::uint64_t bits =
      (std::bit_cast<std::uint64_t>(c) & odd) | (std::bit_cast<std::uint64_t>(s) & ~odd);
  return std::bit_cast<double>(bits ^ ((quadrant & 2) << 62));
}

// Elements all in quadrant q: one polynomial and one sign for all, the bits sincos_one gives. For q
// = 0 the reduction is the identity (x - 0 = x exactly) and is skipped. Measurement models mostly
// take sines of small angles or of one nominal angle plus small ones, so that a chunk is nearly
// always in one quadrant.
template <bool kCos, bool kReduce>
[[gnu::always_inline]] inline void one_quadrant(const double* x, double* y, std::size_t n, double q,
                                                bool negate) {
  const std::uint64_t sign = negate ? 0x8000000000000000ULL : 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double r = kReduce ? reduced(x[i], q) : x[i];
    const double z = r * r;
    const double v = kCos ? cos_poly(z) : sin_poly(r, z);
    y[i] = std::bit_cast<double>(std::bit_cast<std::uint64_t>(v) ^ sign);
  }
}

template <bool kCos>
[[gnu::always_inline]] inline void in_quadrant(const double* x, double* y, std::size_t n, double q,
                                               bool negate) {
  if (q == 0.0) {
    one_quadrant<kCos, false>(x, y, n, q, negate);
  } else {
    one_quadrant<kCos, true>(x, y, n, q, negate);
  }
}

// Returns whether some |x| > kLargest (or NaN): those elements are the C library's to redo.
ACCELCAL_CLONES
bool kernel(const double* x, double* y, std::size_t n, std::uint64_t phase) {
  if (n == 0) return false;
  // Whether every element is in the first one's quadrant, by integer bits (no branch).
  const auto first = std::bit_cast<std::uint64_t>(shifted_of(x[0]));
  std::uint64_t large = 0, other = 0;
  for (std::size_t i = 0; i < n; ++i) {
    large |= static_cast<std::uint64_t>(!(std::fabs(x[i]) <= kLargest));
    other |= std::bit_cast<std::uint64_t>(shifted_of(x[i])) ^ first;
  }
  if (large == 0 && other == 0) {
    const double shifted = std::bit_cast<double>(first);
    const std::uint64_t quadrant = std::bit_cast<std::uint64_t>(shifted) + phase;
    const double q = shifted - kRoundMagic;
    const bool negate = (quadrant & 2) != 0;
    // An odd quadrant (phase included) takes the other function's polynomial.
    if ((quadrant & 1) != 0) {
      in_quadrant<true>(x, y, n, q, negate);
    } else {
      in_quadrant<false>(x, y, n, q, negate);
    }
    return false;
  }
  for (std::size_t i = 0; i < n; ++i) y[i] = sincos_one(x[i], phase);
  return large != 0;
}

}  // namespace

void sin(const double* x, double* y, std::size_t n) {
  if (kernel(x, y, n, 0)) {
    for (std::size_t i = 0; i < n; ++i) {
      if (!(std::fabs(x[i]) <= kLargest)) y[i] = std::sin(x[i]);
    }
  }
}

void cos(const double* x, double* y, std::size_t n) {
  if (kernel(x, y, n, 1)) {
    for (std::size_t i = 0; i < n; ++i) {
      if (!(std::fabs(x[i]) <= kLargest)) y[i] = std::cos(x[i]);
    }
  }
}

}  // namespace batch

}  // namespace accelcal::uncertainty
