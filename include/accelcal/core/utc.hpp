// Instants and dates in UTC as the database and the certificates write them (ISO 8601:
// 2026-12-18T14:21:36.044Z, 2026-12-18), and the time between two of them in years.
#pragma once

#include <chrono>
#include <optional>
#include <string>
#include <string_view>

namespace accelcal::utc {

using Instant = std::chrono::system_clock::time_point;

/// "YYYY-MM-DDTHH:MM:SS.mmmZ", milliseconds truncated.
std::string format(Instant t);
/// "YYYY-MM-DD".
std::string date(Instant t);

/// The years an Instant holds here: a signed 64-bit count of nanoseconds reaches 1677 to 2262,
/// and a date beyond it would wrap around silently. Dates outside these years are refused.
inline constexpr int kFirstYear = 1900;
inline constexpr int kLastYear = 2199;
/// For messages: "dates from 1900-01-01 to 2199-12-31".
inline constexpr const char* kRangeText = "dates from 1900-01-01 to 2199-12-31";

/// Reads "YYYY-MM-DD", "YYYY-MM-DDTHH:MM[:SS[.fff]]" followed by "Z" or nothing (UTC), or by
/// an offset "+HH:MM"/"-HH:MM"; a space may stand for the "T". Nothing else: no local times,
/// no week dates. Empty for text that is not such a date, names a day that does not exist, or
/// lies outside kFirstYear to kLastYear.
std::optional<Instant> parse(std::string_view text);

/// The mean Julian year, 365.25 days: the unit of drift rates per year.
inline constexpr double kSecondsPerYear = 365.25 * 86400.0;

/// (b - a) in Julian years.
double years_between(Instant a, Instant b);
/// a + `years` Julian years.
Instant add_years(Instant a, double years);

}  // namespace accelcal::utc
