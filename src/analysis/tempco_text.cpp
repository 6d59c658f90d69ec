#include "accelcal/analysis/tempco_text.hpp"

#include <fmt/format.h>

#include <optional>

#include "accelcal/core/units.hpp"
#include "accelcal/io/table.hpp"

namespace accelcal::analysis {

void print_tempco(std::ostream& out, const std::string& file, const TempcoOptions& o,
                  const std::vector<UnitCurves>& units) {
  out << "accelcal tempco: " << file << ", degree " << o.degree << " in T, reference "
      << o.reference_C << " degC\n\n";
  io::Table t;
  t.column("unit", io::Align::left)
      .column("runs")
      .column("K1 at ref (mA/g)")
      .column("SF TC (ppm/°C)")
      .column("K0 at ref (µg)")
      .column("bias TC (µg/°C)")
      .column("K1 hysteresis (ppm)")
      .column("K0 hysteresis (µg)");
  for (const auto& u : units) {
    auto pm = [](double v, double s, const char* f) {
      return fmt::format(fmt::runtime(std::string(f) + " ± {:.2g}"), v, s);
    };
    const std::optional<RelativeSlope> tc = relative_slope(u.k1);
    const std::optional<double> k1_hysteresis = k1_relative_hysteresis(u);
    t.row({u.unit, std::to_string(u.temperature_C.size()),
           u.k1.usable ? pm(u.k1.value, u.k1.u_value, "{:.8f}") : u.k1.reason,
           tc ? pm(units::relative_to_ppm(tc->per_C), units::relative_to_ppm(tc->u_per_C), "{:.3f}")
              : "—",
           u.k0.usable ? pm(u.k0.value, u.k0.u_value, "{:.2f}") : u.k0.reason,
           u.k0.usable ? pm(u.k0.slope_per_C, u.k0.u_slope_per_C, "{:.3f}") : "—",
           k1_hysteresis ? fmt::format("{:.3g} at {:g} °C", units::relative_to_ppm(*k1_hysteresis),
                                       u.k1_hysteresis->temperature_C)
                         : "—",
           u.k0_hysteresis ? fmt::format("{:.3g} at {:g} °C", u.k0_hysteresis->difference,
                                         u.k0_hysteresis->temperature_C)
                           : "—"});
  }
  io::print_text(out, t);
}

}  // namespace accelcal::analysis
