// `accelcal allan FILE --rate-hz F`: the Allan family of a static record and its noise terms.
#include <fmt/format.h>

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>
#include <bit>

#include <cmath>
#include <cstring>
#include <fstream>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "accelcal/io/csv.hpp"
#include "accelcal/stats/allan.hpp"
#include "allan_analysis.hpp"
#include "commands.hpp"
#include "text_table.hpp"

namespace accelcal::cli {

namespace {

using Json = nlohmann::ordered_json;

struct AllanArgs : AllanRequest {
  bool json = false;
};

const char* noise_name(int alpha) {
  switch (alpha) {
    case 2:
      return "white phase";
    case 1:
      return "flicker phase";
    case 0:
      return "white rate";
    case -1:
      return "flicker rate";
    default:
      return "random-walk rate";
  }
}

// Raw little-endian float64, as long records are kept: mapped, not copied.
class MappedRecord {
 public:
  explicit MappedRecord(const std::string& path) {
    fd_ = ::open(path.c_str(), O_RDONLY);
    if (fd_ < 0) throw Error("cannot open file for reading", SourceLocation{path, 0, 0, ""});
    struct stat st {};
    ::fstat(fd_, &st);
    if (!S_ISREG(st.st_mode)) {
      ::close(fd_);
      throw Error(S_ISDIR(st.st_mode) ? "is a directory, not a file" : "is not a regular file",
                  SourceLocation{path, 0, 0, ""});
    }
    bytes_ = static_cast<std::size_t>(st.st_size);
    if (bytes_ == 0 || bytes_ % 8 != 0) {
      ::close(fd_);
      throw Error("a binary record is float64 samples, 8 bytes each, but the file has " +
                      std::to_string(bytes_) + " bytes",
                  SourceLocation{path, 0, 0, ""});
    }
    map_ = ::mmap(nullptr, bytes_, PROT_READ, MAP_PRIVATE | MAP_POPULATE, fd_, 0);
    if (map_ == MAP_FAILED) {
      ::close(fd_);
      throw Error("cannot map the file", SourceLocation{path, 0, 0, ""});
    }
    ::madvise(map_, bytes_, MADV_SEQUENTIAL);
    static_assert(std::endian::native == std::endian::little, "binary records are little-endian");
  }
  MappedRecord(const MappedRecord&) = delete;
  MappedRecord& operator=(const MappedRecord&) = delete;
  ~MappedRecord() {
    if (map_ != nullptr && map_ != MAP_FAILED) ::munmap(map_, bytes_);
    if (fd_ >= 0) ::close(fd_);
  }
  std::span<const double> samples() const { return {static_cast<const double*>(map_), bytes_ / 8}; }

 private:
  int fd_ = -1;
  void* map_ = nullptr;
  std::size_t bytes_ = 0;
};

std::vector<double> read_csv_column(const std::string& path, const std::string& column) {
  const io::CsvTable t = io::read_csv_file(path);
  int c = column.empty() ? 0 : t.column_index(column);
  if (c < 0) {
    throw Error("no column '" + column + "'", SourceLocation{path, t.header.line, 1, column});
  }
  std::vector<double> y;
  y.reserve(t.rows.size());
  for (const auto& row : t.rows) y.push_back(io::parse_number(t, row, static_cast<std::size_t>(c)));
  return y;
}

std::vector<std::size_t> factors(const AllanRequest& a, std::size_t n, stats::AllanKind kind) {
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
      throw Error("--taus: '" + item +
                  "' is not a tau in seconds that is a whole number of samples at " +
                  format_number(a.rate_hz) + " Hz");
    }
    out.push_back(static_cast<std::size_t>(std::round(m)));
  }
  return out;
}

}  // namespace

AllanAnalysis analyse_allan(const AllanRequest& a) {
  const bool binary =
      a.format == "binary" ||
      (a.format == "auto" && (a.file.ends_with(".bin") || a.file.ends_with(".f64")));
  std::unique_ptr<MappedRecord> mapped;
  std::vector<double> from_csv;
  if (binary) {
    mapped = std::make_unique<MappedRecord>(a.file);
  } else {
    from_csv = read_csv_column(a.file, a.column);
  }
  const std::span<const double> y = mapped ? mapped->samples() : std::span<const double>(from_csv);
  const auto kind = a.kind == "mdev"     ? stats::AllanKind::mdev
                    : a.kind == "totdev" ? stats::AllanKind::totdev
                                         : stats::AllanKind::oadev;
  const auto m = about_file(a.file, [&] { return factors(a, y.size(), kind); });
  std::vector<stats::AllanPoint> points;
  stats::AllanOptions options;
  options.noise_alpha = a.noise_alpha;
  try {
    points = stats::allan_deviation(y, a.rate_hz, kind, m, options);
  } catch (const Error& e) {
    if (e.where()) throw;
    throw Error(e.message(), SourceLocation{a.file, 0, 0, ""});
  }
  // Noise terms are read from the overlapping ADEV (IEEE 952 style).
  const auto adev =
      kind == stats::AllanKind::oadev
          ? points
          : stats::allan_deviation(
                y, a.rate_hz, stats::AllanKind::oadev,
                stats::allan_factors("octave", y.size(), stats::AllanKind::oadev), options);
  const auto terms = stats::noise_terms(adev);
  return AllanAnalysis{y.size(), std::move(points), std::move(terms)};
}

Json allan_json(const AllanRequest& a, const AllanAnalysis& analysis) {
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
  return Json{{"file", a.file}, {"samples", analysis.samples}, {"rate_hz", a.rate_hz},
              {"kind", a.kind}, {"points", std::move(pts)},    {"noise_terms", std::move(nt)}};
}

namespace {

int run_allan(const AllanArgs& a) {
  const AllanAnalysis analysis = analyse_allan(a);
  const auto& points = analysis.points;
  const auto& terms = analysis.terms;
  if (a.json) {
    std::cout << allan_json(a, analysis).dump(2) << '\n';
    return 0;
  }
  std::cout << fmt::format("accelcal allan: {} ({} samples at {} Hz), {}\n\n", a.file,
                           analysis.samples, a.rate_hz, a.kind);
  TextTable t;
  t.column("tau (s)")
      .column(a.kind)
      .column("68 % low")
      .column("68 % high")
      .column("edf")
      .column("noise (alpha)", TextTable::Align::left)
      .column("terms");
  for (const auto& p : points) {
    t.row({fmt::format("{:.6g}", p.tau_s), fmt::format("{:.4g}", p.deviation),
           p.ci_low ? fmt::format("{:.4g}", *p.ci_low) : "—",
           p.ci_high ? fmt::format("{:.4g}", *p.ci_high) : "—", fmt::format("{:.3g}", p.edf),
           fmt::format("{} ({:+d}, {})", noise_name(p.noise_alpha), p.noise_alpha, p.noise_source),
           std::to_string(p.n)});
  }
  t.print(std::cout);
  if (!terms.empty()) {
    std::cout << "\nNoise terms (from the overlapping ADEV)\n";
    for (const auto& nt : terms) {
      std::cout << fmt::format("  {}: {:.4g} ± {:.2g} {} (read at tau = {:.4g} s, slope {:+.2f})\n",
                               nt.name, nt.value, nt.std_uncertainty, nt.unit_note, nt.tau_s,
                               nt.slope);
    }
  }
  return 0;
}

}  // namespace

void add_allan_command(CLI::App& app, Action& action) {
  auto args = std::make_shared<AllanArgs>();
  CLI::App* cmd =
      app.add_subcommand("allan", "Allan, modified Allan and total deviation of a static record");
  cmd->add_option("FILE", args->file, "CSV (a column) or raw little-endian float64 (.bin, .f64)")
      ->required();
  cmd->add_option("--rate-hz", args->rate_hz, "Sampling rate, Hz")->required();
  cmd->add_option("--column", args->column, "CSV column (default: the first)");
  cmd->add_option("--kind", args->kind, "oadev (default), mdev or totdev")
      ->check(CLI::IsMember({"oadev", "mdev", "totdev"}));
  cmd->add_option("--taus", args->taus, "octave (default), decade, all, or a list of tau in s");
  cmd->add_option("--format", args->format, "auto (by extension), csv or binary")
      ->check(CLI::IsMember({"auto", "csv", "binary"}));
  cmd->add_option("--noise-alpha", args->noise_alpha,
                  "Noise type for the confidence intervals at every tau, as alpha of S_y ~ f^alpha "
                  "(2 white phase, 1 flicker phase, 0 white rate, -1 flicker rate, -2 random-walk "
                  "rate); default: identified at each tau from the data")
      ->check(CLI::Range(-2, 2));
  cmd->add_flag("--json", args->json, "Write JSON instead of tables");
  cmd->footer(
      "Example:\n"
      "  accelcal allan static.csv --rate-hz 10 --column output_V\n"
      "  accelcal allan record.f64 --rate-hz 100 --kind totdev --taus decade --json");
  cmd->callback([args, &action] { action = [args] { return run_allan(*args); }; });
}

}  // namespace accelcal::cli
