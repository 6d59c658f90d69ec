#include "accelcal/stats/power_law_noise.hpp"

#include <boost/random/mersenne_twister.hpp>
#include <boost/random/normal_distribution.hpp>
#include <complex>
#include <unsupported/Eigen/FFT>

#include "accelcal/core/check.hpp"
#include "accelcal/core/error.hpp"

namespace accelcal::stats {

std::vector<double> power_law_noise(std::size_t n, double beta, double sigma_w,
                                    std::uint64_t seed) {
  if (!(beta >= 0.0 && beta <= 2.0)) {
    throw Error("power-law noise: beta must lie in [0, 2], got " + format_number(beta));
  }
  check::non_negative(sigma_w, "sigma_w");
  if (n == 0) return {};
  boost::random::mt19937_64 rng(seed);
  boost::random::normal_distribution<double> normal(0.0, sigma_w);
  std::vector<double> w(n);
  for (auto& v : w) v = normal(rng);
  if (beta == 0.0) return w;
  // [KasdinWalter1992] eq. (115)-(116): h_0 = 1, h_k = h_{k-1} (k - 1 + beta/2) / k; the
  // linear convolution of w with h (both of length n) by FFT over a power of two >= 2n (FFTs of
  // other lengths can be far slower).
  std::size_t len = 1;
  while (len < 2 * n) len *= 2;
  std::vector<double> h(len, 0.0), wp(len, 0.0);
  h[0] = 1.0;
  for (std::size_t k = 1; k < n; ++k) {
    h[k] = h[k - 1] * (static_cast<double>(k) - 1.0 + beta / 2.0) / static_cast<double>(k);
  }
  std::copy(w.begin(), w.end(), wp.begin());
  Eigen::FFT<double> fft;
  std::vector<std::complex<double>> hf, wf;
  fft.fwd(hf, h);
  fft.fwd(wf, wp);
  for (std::size_t k = 0; k < hf.size(); ++k) wf[k] *= hf[k];
  std::vector<double> out;
  fft.inv(out, wf);
  out.resize(n);
  return out;
}

}  // namespace accelcal::stats
