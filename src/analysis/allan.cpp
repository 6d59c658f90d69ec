// A static record's Allan family and noise terms: the analysis behind `accelcal allan` and the
// report's Allan section.
#include "accelcal/analysis/allan.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <bit>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <span>
#include <sstream>
#include <thread>

#include "accelcal/analysis/allan_json.hpp"
#include "accelcal/core/error.hpp"
#include "accelcal/core/huge_array.hpp"
#include "accelcal/core/units.hpp"
#include "accelcal/io/csv.hpp"

namespace accelcal::analysis {

namespace {

using Json = nlohmann::ordered_json;

// Raw little-endian float64, as long records are kept: read once into huge pages, one place in,
// so that the phase is made where the samples lie (stats::Phase::in_place). A mapped file would
// cost a page fault for every 4 KiB of it on the virtual machines accelcal runs on (25 ms for
// 10^7 samples), where reading into huge pages costs 14 ms.
HugeArray<double> read_binary_record(const std::string& path) {
  const int fd = ::open(path.c_str(), O_RDONLY);
  if (fd < 0) throw Error("cannot open file for reading", SourceLocation{path, 0, 0, ""});
  struct Closer {
    int fd;
    ~Closer() { ::close(fd); }
  } closer{fd};
  struct stat st {};
  ::fstat(fd, &st);
  if (!S_ISREG(st.st_mode)) {
    throw Error(S_ISDIR(st.st_mode) ? "is a directory, not a file" : "is not a regular file",
                SourceLocation{path, 0, 0, ""});
  }
  const auto bytes = static_cast<std::size_t>(st.st_size);
  if (bytes == 0 || bytes % 8 != 0) {
    throw Error("a binary record is float64 samples, 8 bytes each, but the file has " +
                    std::to_string(bytes) + " bytes",
                SourceLocation{path, 0, 0, ""});
  }
  static_assert(std::endian::native == std::endian::little, "binary records are little-endian");
  HugeArray<double> buffer(bytes / 8 + 1);
  auto* to = reinterpret_cast<char*>(buffer.data() + 1);
  // Bytes [a, b) of the file; 0 when read, else the errno or -1 for a file that ended early.
  auto read_range = [&](std::size_t a, std::size_t b) -> int {
    for (std::size_t done = a; done < b;) {
      const ssize_t got = ::pread(fd, to + done, b - done, static_cast<off_t>(done));
      if (got <= 0) return got == 0 ? -1 : errno;
      done += static_cast<std::size_t>(got);
    }
    return 0;
  };
  // A long record in two halves at once: the copy and the first touch of the huge pages are
  // most of the time, and each half's are its own.
  int status[2] = {0, 0};
  if (bytes < (std::size_t{16} << 20)) {
    status[0] = read_range(0, bytes);
  } else {
    std::jthread second([&] { status[1] = read_range(bytes / 2, bytes); });
    status[0] = read_range(0, bytes / 2);
  }
  for (int failed : status) {
    if (failed != 0) {
      throw Error(failed < 0 ? "the file ended before its size (it changed while being read)"
                             : std::string("cannot read the file: ") + std::strerror(failed),
                  SourceLocation{path, 0, 0, ""});
    }
  }
  return buffer;
}

// A logger's time column, by its name: its step in seconds per unit of the column, or nothing.
std::optional<double> time_column_scale(std::string name) {
  for (auto& c : name) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (name == "t" || name == "time" || name == "time_s" || name == "timestamp" || name == "t_s") {
    return 1.0;
  }
  if (name == "time_ms" || name == "t_ms") return 1e-3;
  return std::nullopt;
}

// The time column's steps must be those of the given rate (to 1 %), and strictly positive.
void check_time_column(const io::CsvTable& t, std::size_t c, double scale, double rate_hz) {
  const std::string& name = t.header.fields[c].text;
  std::vector<double> steps;
  for (std::size_t r = 1; r < t.rows.size(); ++r) {
    const double step =
        (io::parse_number(t, t.rows[r], c) - io::parse_number(t, t.rows[r - 1], c)) * scale;
    if (!(step > 0.0)) {
      throw Error("the time column '" + name + "' does not increase here (step " +
                      format_number(step) + " s): a record's samples are in time order",
                  t.where(t.rows[r], c));
    }
    steps.push_back(step);
  }
  if (steps.empty() || !(rate_hz > 0.0)) return;
  std::nth_element(steps.begin(), steps.begin() + static_cast<long>(steps.size() / 2), steps.end());
  const double median = steps[steps.size() / 2];
  if (std::abs(median * rate_hz - 1.0) > 0.01) {
    throw Error("--rate-hz " + format_number(rate_hz) + " does not match the time column '" + name +
                    "', whose median step is " + fmt::format("{:.6g}", median) + " s (" +
                    fmt::format("{:.6g}", 1.0 / median) +
                    " Hz): give the rate the record was taken at",
                SourceLocation{t.file, t.header.line, t.header.fields[c].column, name});
  }
}

struct CsvRecord {
  std::vector<double> samples;
  std::string column;
  std::vector<std::string> notes;
};

// The samples of a CSV record: `column`, or the first column that is not time (a logger's
// first column usually is: it is then used to check the rate, and a note says so).
CsvRecord read_csv_column(const std::string& path, const std::string& column, double rate_hz) {
  const io::CsvTable t = io::read_csv_file(path);
  CsvRecord out;
  int c = column.empty() ? 0 : t.column_index(column);
  if (c < 0) {
    std::string have;
    for (const auto& f : t.header.fields) have += (have.empty() ? "" : ", ") + f.text;
    throw Error("no column '" + column + "': the header has " + have,
                SourceLocation{path, t.header.line, 1, column});
  }
  for (std::size_t i = 0; i < t.header.fields.size(); ++i) {
    const auto scale = time_column_scale(t.header.fields[i].text);
    if (!scale) continue;
    check_time_column(t, i, *scale, rate_hz);
    if (column.empty() && static_cast<int>(i) == c) {
      if (t.header.fields.size() < 2) {
        throw Error("the only column, '" + t.header.fields[i].text +
                        "', is time: the record needs a column of samples",
                    SourceLocation{path, t.header.line, 1, t.header.fields[i].text});
      }
      c = i == 0 ? 1 : 0;
      out.notes.push_back(
          "column '" + t.header.fields[i].text + "' is time (it matches --rate-hz " +
          format_number(rate_hz) + "); the samples are column '" +
          t.header.fields[static_cast<std::size_t>(c)].text + "' (--column chooses another)");
    }
  }
  out.column = t.header.fields[static_cast<std::size_t>(c)].text;
  out.samples.reserve(t.rows.size());
  for (const auto& row : t.rows) {
    out.samples.push_back(io::parse_number(t, row, static_cast<std::size_t>(c)));
  }
  return out;
}

std::vector<std::size_t> factors(const AllanFileOptions& a, std::size_t n, stats::AllanKind kind) {
  if (a.taus == "octave" || a.taus == "decade" || a.taus == "all")
    return stats::allan_factors(a.taus, n, kind);
  // A list of tau in seconds, each a whole number of samples.
  std::vector<std::size_t> out;
  std::stringstream ss(a.taus);
  std::string item;
  while (std::getline(ss, item, ',')) {
    char* end = nullptr;
    const double tau = std::strtod(item.c_str(), &end);
    const double m = tau * a.rate_hz;
    if (end == item.c_str() || *end != '\0' || !(tau > 0.0) ||
        std::abs(m - std::round(m)) > 1e-9 * m) {
      throw Error("taus: '" + item +
                  "' is not a tau in seconds that is a whole number of samples at " +
                  format_number(a.rate_hz) + " Hz");
    }
    out.push_back(static_cast<std::size_t>(std::round(m)));
  }
  return out;
}

}  // namespace

AllanFileResult analyse_allan(const AllanFileOptions& a) {
  const bool binary =
      a.format == "binary" ||
      (a.format == "auto" && (a.file.ends_with(".bin") || a.file.ends_with(".f64")));
  const auto kind = a.kind == "mdev"     ? stats::AllanKind::mdev
                    : a.kind == "totdev" ? stats::AllanKind::totdev
                                         : stats::AllanKind::oadev;
  auto at_file = [&](auto&& step) {
    try {
      return step();
    } catch (const Error& e) {
      if (e.where()) throw;
      throw Error(e.message(), SourceLocation{a.file, 0, 0, ""});
    }
  };
  CsvRecord from_csv;
  if (!binary) from_csv = read_csv_column(a.file, a.column, a.rate_hz);
  const stats::Phase phase = at_file([&] {
    return binary ? stats::Phase::in_place(read_binary_record(a.file), a.rate_hz)
                  : stats::Phase(from_csv.samples, a.rate_hz);
  });
  const std::size_t n = phase.samples();
  const std::vector<std::size_t> m = at_file([&] { return factors(a, n, kind); });
  stats::AllanOptions options;
  options.noise_alpha = a.noise_alpha;
  std::vector<stats::AllanPoint> points =
      at_file([&] { return stats::allan_deviation(phase, kind, m, options); });
  // Noise terms are read from the overlapping ADEV (IEEE 952 style), of the same phase.
  const auto adev = kind == stats::AllanKind::oadev
                        ? points
                        : stats::allan_deviation(
                              phase, stats::AllanKind::oadev,
                              stats::allan_factors("octave", n, stats::AllanKind::oadev), options);
  const auto terms = stats::noise_terms(adev, a.unit);
  return AllanFileResult{n, std::move(points), std::move(terms), from_csv.column,
                         std::move(from_csv.notes)};
}

Json allan_json(const AllanFileOptions& a, const AllanFileResult& analysis) {
  const auto& points = analysis.points;
  const auto& terms = analysis.terms;
  Json pts = Json::array();
  for (const auto& p : points) {
    pts.push_back(Json{{"tau_s", p.tau_s},
                       {"deviation", p.deviation},
                       {"ci_low", p.ci_low ? Json(*p.ci_low) : Json(nullptr)},
                       {"ci_high", p.ci_high ? Json(*p.ci_high) : Json(nullptr)},
                       {"n", p.n},
                       {"edf", p.edf > 0 ? Json(p.edf) : Json(nullptr)},
                       {"noise_alpha", p.noise_alpha},
                       {"noise_source", p.noise_source}});
  }
  Json nt = Json::array();
  for (const auto& t : terms) {
    nt.push_back(Json{{"name", t.name},
                      {"value", t.value},
                      {"std_uncertainty", t.std_uncertainty},
                      {"unit", t.unit_note},
                      {"tau_s", t.tau_s},
                      {"slope", t.slope}});
  }
  return Json{{"file", a.file},
              {"column", analysis.column.empty() ? Json(nullptr) : Json(analysis.column)},
              {"notes", analysis.notes},
              {"samples", analysis.samples},
              {"rate_hz", a.rate_hz},
              {"kind", a.kind},
              {"points", std::move(pts)},
              {"noise_terms", std::move(nt)}};
}

}  // namespace accelcal::analysis
