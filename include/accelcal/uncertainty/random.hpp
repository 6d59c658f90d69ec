// Random number generation for Monte Carlo: xoshiro256++ [BlackmanVigna2021], seeded through
// SplitMix64, in a scalar form (a UniformRandomBitGenerator for Boost.Random's distributions)
// and an 8-lane form whose lanes advance in lockstep so that the compiler vectorises them.
//
// Streams: every block of trials gets its own generator, seeded from (seed, block index) alone,
// so a run's numbers do not depend on how blocks are spread over threads.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <limits>

namespace accelcal::uncertainty {

/// SplitMix64 [Steele2014]: seeds the state of xoshiro generators.
class SplitMix64 {
 public:
  explicit SplitMix64(std::uint64_t seed) : state_(seed) {}
  std::uint64_t next() {
    std::uint64_t z = (state_ += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
  }

 private:
  std::uint64_t state_;
};

/// A seed for stream `stream` of a run seeded with `seed` (a hash of both).
inline std::uint64_t stream_seed(std::uint64_t seed, std::uint64_t stream) {
  SplitMix64 a(seed);
  SplitMix64 b(a.next() ^ (stream * 0xd1b54a32d192ed03ULL));
  return b.next();
}

inline constexpr std::uint64_t rotl(std::uint64_t x, int k) {
  return (x << k) | (x >> (64 - k));
}

/// xoshiro256++, scalar [BlackmanVigna2021].
class Xoshiro256pp {
 public:
  using result_type = std::uint64_t;
  explicit Xoshiro256pp(std::uint64_t seed) {
    SplitMix64 sm(seed);
    for (auto& w : s_) w = sm.next();
  }
  /// A generator with the given state (not all zero), for reference tests.
  static Xoshiro256pp from_state(const std::array<std::uint64_t, 4>& state) {
    Xoshiro256pp g(0);
    g.s_ = state;
    return g;
  }
  static constexpr result_type min() { return 0; }
  static constexpr result_type max() { return std::numeric_limits<result_type>::max(); }
  result_type operator()() {
    const std::uint64_t result = rotl(s_[0] + s_[3], 23) + s_[0];
    const std::uint64_t t = s_[1] << 17;
    s_[2] ^= s_[0];
    s_[3] ^= s_[1];
    s_[1] ^= s_[2];
    s_[0] ^= s_[3];
    s_[2] ^= t;
    s_[3] = rotl(s_[3], 45);
    return result;
  }

 private:
  std::array<std::uint64_t, 4> s_{};
};

/// Eight independent xoshiro256++ lanes stepped together.
class Xoshiro256ppX8 {
 public:
  static constexpr std::size_t kLanes = 8;

  explicit Xoshiro256ppX8(std::uint64_t seed) {
    for (std::size_t lane = 0; lane < kLanes; ++lane) {
      SplitMix64 sm(stream_seed(seed, lane));
      for (std::size_t w = 0; w < 4; ++w) s_[w][lane] = sm.next();
    }
  }

  /// Writes n uniform doubles in [0, 1) (53 random bits each). n is rounded up to the lanes.
  void fill_uniform(double* out, std::size_t n);

  /// x[t] += w U_t + c for the n uniforms U_t fill_uniform would write, without storing them:
  /// a rectangular draw added to an input in one pass.
  void add_uniform(double* x, std::size_t n, double w, double c);

 private:
  alignas(64) std::uint64_t s_[4][kLanes];
};

}  // namespace accelcal::uncertainty
