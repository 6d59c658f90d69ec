#include "accelcal/core/utc.hpp"

#include <cstdio>
#include <ctime>

namespace accelcal::utc {

namespace {

using namespace std::chrono;

// Reads exactly `n` digits at `at`, advancing it.
std::optional<int> digits(std::string_view s, std::size_t& at, int n) {
  if (at + static_cast<std::size_t>(n) > s.size()) return std::nullopt;
  int v = 0;
  for (int i = 0; i < n; ++i) {
    const char c = s[at + static_cast<std::size_t>(i)];
    if (c < '0' || c > '9') return std::nullopt;
    v = v * 10 + (c - '0');
  }
  at += static_cast<std::size_t>(n);
  return v;
}

bool take(std::string_view s, std::size_t& at, char c) {
  if (at < s.size() && s[at] == c) {
    ++at;
    return true;
  }
  return false;
}

std::optional<seconds> offset_of(std::string_view s, std::size_t& at) {
  if (at == s.size() || take(s, at, 'Z')) return seconds(0);
  const bool minus = at < s.size() && s[at] == '-';
  if (!take(s, at, '+') && !take(s, at, '-')) return std::nullopt;
  const auto h = digits(s, at, 2);
  if (!h || !take(s, at, ':')) return std::nullopt;
  const auto m = digits(s, at, 2);
  if (!m || *h > 23 || *m > 59) return std::nullopt;
  const seconds off = hours(*h) + minutes(*m);
  return minus ? -off : off;
}

}  // namespace

std::string format(Instant t) {
  const auto ms = floor<milliseconds>(t);
  const auto day = floor<days>(ms);
  const year_month_day ymd(day);
  const hh_mm_ss hms(ms - day);
  char buf[64];
  std::snprintf(buf, sizeof buf, "%04d-%02u-%02uT%02d:%02d:%02d.%03dZ",
                static_cast<int>(ymd.year()), static_cast<unsigned>(ymd.month()),
                static_cast<unsigned>(ymd.day()), static_cast<int>(hms.hours().count()),
                static_cast<int>(hms.minutes().count()), static_cast<int>(hms.seconds().count()),
                static_cast<int>(hms.subseconds().count()));
  return buf;
}

std::string date(Instant t) {
  return format(t).substr(0, 10);
}

std::optional<Instant> parse(std::string_view s) {
  std::size_t at = 0;
  const auto y = digits(s, at, 4);
  if (!y || !take(s, at, '-')) return std::nullopt;
  const auto mo = digits(s, at, 2);
  if (!mo || !take(s, at, '-')) return std::nullopt;
  const auto d = digits(s, at, 2);
  if (!d || *y < kFirstYear || *y > kLastYear) return std::nullopt;
  const year_month_day ymd{year(*y), month(static_cast<unsigned>(*mo)),
                           day(static_cast<unsigned>(*d))};
  if (!ymd.ok()) return std::nullopt;
  Instant t = sys_days(ymd);
  if (at == s.size()) return t;
  if (!take(s, at, 'T') && !take(s, at, ' ')) return std::nullopt;
  const auto h = digits(s, at, 2);
  if (!h || !take(s, at, ':')) return std::nullopt;
  const auto mi = digits(s, at, 2);
  if (!mi || *h > 23 || *mi > 59) return std::nullopt;
  t += hours(*h) + minutes(*mi);
  if (take(s, at, ':')) {
    const auto sec = digits(s, at, 2);
    if (!sec || *sec > 60) return std::nullopt;
    t += seconds(*sec);
    if (take(s, at, '.')) {
      double scale = 0.1, fraction = 0.0;
      const std::size_t start = at;
      while (at < s.size() && s[at] >= '0' && s[at] <= '9') {
        fraction += (s[at] - '0') * scale;
        scale /= 10.0;
        ++at;
      }
      if (at == start) return std::nullopt;
      t += round<microseconds>(duration<double>(fraction));
    }
  }
  const auto off = offset_of(s, at);
  if (!off || at != s.size()) return std::nullopt;
  return t - *off;
}

double years_between(Instant a, Instant b) {
  return duration<double>(b - a).count() / kSecondsPerYear;
}

Instant add_years(Instant a, double years) {
  return a + round<microseconds>(duration<double>(years * kSecondsPerYear));
}

}  // namespace accelcal::utc
