#include "accelcal/analysis/allan_text.hpp"

#include <fmt/format.h>

#include <string>

#include "accelcal/io/table.hpp"

namespace accelcal::analysis {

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

void print_allan(std::ostream& out, const AllanFileOptions& a, const AllanFileResult& result) {
  out << fmt::format("accelcal allan: {} ({} samples at {} Hz), {}\n\n", a.file, result.samples,
                     a.rate_hz, a.kind);
  io::Table t;
  t.column("tau (s)")
      .column(a.kind)
      .column("68 % low")
      .column("68 % high")
      .column("edf")
      .column("noise (alpha)", io::Align::left)
      .column("terms");
  for (const auto& p : result.points) {
    t.row({fmt::format("{:.6g}", p.tau_s), fmt::format("{:.4g}", p.deviation),
           p.ci_low ? fmt::format("{:.4g}", *p.ci_low) : "—",
           p.ci_high ? fmt::format("{:.4g}", *p.ci_high) : "—", fmt::format("{:.3g}", p.edf),
           fmt::format("{} ({:+d}, {})", noise_name(p.noise_alpha), p.noise_alpha, p.noise_source),
           std::to_string(p.n)});
  }
  io::print_text(out, t);
  if (!result.terms.empty()) {
    out << "\nNoise terms (from the overlapping ADEV)\n";
    for (const auto& nt : result.terms) {
      out << fmt::format("  {}: {:.4g} ± {:.2g} {} (read at tau = {:.4g} s, slope {:+.2f})\n",
                         nt.name, nt.value, nt.std_uncertainty, nt.unit_note, nt.tau_s, nt.slope);
    }
  }
}

}  // namespace accelcal::analysis
