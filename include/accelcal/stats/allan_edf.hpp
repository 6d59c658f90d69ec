// Confidence of the Allan family under power-law noise: the noise type identified from the
// data, and the equivalent degrees of freedom (EDF) of each estimate for that type.
//
// Noise types are the exponent alpha of the rate's power spectral density, S_y(f) ~ f^alpha
// (rate = the accelerometer's output, the "frequency" of SP 1065): 2 white phase (e.g.
// quantisation of an integrated output), 1 flicker phase, 0 white rate (velocity random walk),
// -1 flicker rate (bias instability), -2 random-walk rate (acceleration random walk).
#pragma once

#include <cstddef>
#include <optional>
#include <span>

namespace accelcal::stats {

/// EDF of the overlapping Allan variance (modified = false) or the modified Allan variance
/// (modified = true) at averaging factor m from n_phase phase points, for noise alpha in
/// [-2, 2] ([GreenhallRiley2003] §5, overlapping estimators; for the unmodified variance with
/// alpha <= 0 the phase is taken as sampled, F = infinity, see the source). Difference order
/// d = 2.
double greenhall_edf(int alpha, std::size_t m, std::size_t n_phase, bool modified);

/// From this averaging factor on, [Riley2008] Table 11 gives the total variance's EDF: below it
/// the table overstates it (at m = 1, 2, 4 by 2.25, 1.31 and 1.08 times for white rate noise in a
/// long record, where the estimator is, or nearly is, the overlapping Allan variance).
inline constexpr std::size_t kTotdevTable11FromM = 32;

/// EDF of the total variance: for m < kTotdevTable11FromM, and for the phase noises (alpha 1, 2)
/// which Table 11 does not cover, the overlapping Allan variance's EDF ([GreenhallRiley2003]);
/// from there on, the larger of that and [Riley2008] Table 11's EDF = b (T / tau) - c for white,
/// flicker and random-walk rate noise (alpha 0, -1, -2).
double totdev_edf(int alpha, std::size_t m, std::size_t n_rate);

/// The dominant noise type at averaging factor m from the lag-1 autocorrelation of the rate
/// averaged over m ([RileyGreenhall2004]), read from the phase x (x_{k+1} - x_k = tau0 y_k):
/// the averages are (x_{(j+1)m} - x_{jm}) / (m tau0). At most the first 2^16 averages are used
/// (the lag-1 autocorrelation is then known to +-0.004). Empty when fewer than 30 averages
/// exist (too few for the method).
std::optional<int> identify_noise_alpha(std::span<const double> phase, std::size_t m);

/// How many averages identify_noise_alpha reads at factor m from a phase of nx values: the
/// phase values x_{jm}, j = 0 .. that count, are all it uses.
std::size_t noise_averages(std::size_t nx, std::size_t m);

/// identify_noise_alpha from those phase values, at[j] = x_{jm} (j = 0 .. noise_averages),
/// gathered by the caller: the same result.
std::optional<int> identify_noise_alpha_at(std::span<const double> at);

namespace detail {
/// The same EDF from the basic sum over all J = 3 m terms with the estimator's own filter
/// factor, without the paper's shortcuts for large J (tables, J_max = 100): slow for large m; for
/// checking the shortcuts.
double greenhall_edf_full_sum(int alpha, std::size_t m, std::size_t n_phase, bool modified);

}  // namespace detail

}  // namespace accelcal::stats
