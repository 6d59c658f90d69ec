#include "batch_math.hpp"

#include <bit>
#include <cmath>
#include <cstdint>

#include "accelcal/uncertainty/random.hpp"

#include "clones.hpp"

namespace accelcal::uncertainty {

ACCELCAL_CLONES
void Xoshiro256ppX8::fill_uniform(double* out, std::size_t n) {
  for (std::size_t i = 0; i < n; i += kLanes) {
    std::uint64_t r[kLanes];
    for (std::size_t l = 0; l < kLanes; ++l) {
      r[l] = rotl(s_[0][l] + s_[3][l], 23) + s_[0][l];
      const std::uint64_t t = s_[1][l] << 17;
      s_[2][l] ^= s_[0][l];
      s_[3][l] ^= s_[1][l];
      s_[1][l] ^= s_[2][l];
      s_[0][l] ^= s_[3][l];
      s_[2][l] ^= t;
      s_[3][l] = rotl(s_[3][l], 45);
    }
    const std::size_t m = n - i < kLanes ? n - i : kLanes;
    for (std::size_t l = 0; l < m; ++l) {
      // The top 53 bits as an integer, exactly representable, times 2^-53.
      out[i + l] = static_cast<double>(r[l] >> 11) * 0x1.0p-53;
    }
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

// One element; `phase` 0 for sin, 1 for cos (cos x = sin(x + pi/2): one more quadrant).
inline double sincos_one(double x, std::uint64_t phase) {
  const double shifted = x * kTwoOverPi + kRoundMagic;
  const double q = shifted - kRoundMagic;
  const std::uint64_t quadrant = std::bit_cast<std::uint64_t>(shifted) + phase;
  const double r = ((x - q * kPio2a) - q * kPio2b) - q * kPio2c;
  const double z = r * r;
  const double s = r + r * z * (((((kS0 * z + kS1) * z + kS2) * z + kS3) * z + kS4) * z + kS5);
  const double c =
      1.0 - 0.5 * z + z * z * (((((kC0 * z + kC1) * z + kC2) * z + kC3) * z + kC4) * z + kC5);
  // Select and sign by bit masks, not branches, so that the loop vectorises.
  const std::uint64_t odd = 0 - (quadrant & 1);
  const std::uint64_t bits =
      (std::bit_cast<std::uint64_t>(c) & odd) | (std::bit_cast<std::uint64_t>(s) & ~odd);
  return std::bit_cast<double>(bits ^ ((quadrant & 2) << 62));
}

ACCELCAL_CLONES
bool kernel(const double* x, double* y, std::size_t n, std::uint64_t phase) {
  std::uint64_t large = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double xi = x[i];
    large |= static_cast<std::uint64_t>(!(std::fabs(xi) <= kLargest));
    y[i] = sincos_one(xi, phase);
  }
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
