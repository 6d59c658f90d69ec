#include "accelcal/analysis/tables.hpp"

#include <fmt/format.h>

#include <optional>
#include <string>
#include <vector>

namespace accelcal::analysis {

namespace {

// [RFC4180] §2: a field with a comma, a quote or a line end is quoted, its quotes doubled.
std::string field(const std::string& s) {
  if (s.find_first_of(",\"\r\n") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

// Every digit a double has (the JSON's numbers, read back equal).
std::string number(double v) {
  return fmt::format("{}", v);
}

std::string number(const std::optional<double>& v) {
  return v ? number(*v) : std::string();
}

std::string row(const std::vector<std::string>& cells) {
  std::string s;
  for (std::size_t i = 0; i < cells.size(); ++i) s += (i ? "," : "") + field(cells[i]);
  return s + "\n";
}

// "K1 (mA/g)" as its name and its unit.
std::pair<std::string, std::string> name_and_unit(const std::string& key) {
  const std::string label = key_label(key);
  const auto open = label.find(" (");
  if (open == std::string::npos || label.back() != ')') return {label, ""};
  return {label.substr(0, open), label.substr(open + 2, label.size() - open - 3)};
}

}  // namespace

std::string fit_csv(const FitReport& report) {
  std::string out =
      row({"unit", "run", "coefficient", "key", "value", "value_unit", "std_uncertainty",
           "expanded_uncertainty", "coverage_factor", "uncertainty_basis"});
  for (const auto& f : report.fits) {
    if (!f.usable) {
      out += row(
          {f.unit, std::to_string(f.run), "", "", "", "", "", "", "", "not usable: " + f.reason});
      continue;
    }
    for (const auto& v : f.values) {
      const auto [name, unit] = name_and_unit(v.key);
      out += row({f.unit, std::to_string(f.run), name, v.key, number(v.value), unit,
                  number(v.std_uncertainty), number(v.expanded_uncertainty),
                  number(v.coverage_factor), f.uncertainty_basis});
    }
  }
  return out;
}

std::string allan_csv(const AllanAnalysis& a) {
  std::string out = row({"tau_s", "deviation", "ci_low", "ci_high", "edf", "noise_alpha", "n"});
  for (const auto& p : a.points) {
    out +=
        row({number(p.tau_s), number(p.deviation), number(p.ci_low), number(p.ci_high),
             p.edf > 0.0 ? number(p.edf) : "", std::to_string(p.noise_alpha), std::to_string(p.n)});
  }
  return out;
}

std::string curvefit_csv(const ColumnFit& r) {
  std::string out = row({"coefficient", "power", "value", "std_uncertainty"});
  for (std::size_t j = 0; j < r.fit.coefficients.size(); ++j) {
    out += row({"B" + std::to_string(j), std::to_string(j), number(r.fit.coefficients[j]),
                number(r.fit.std_uncertainty.at(j))});
  }
  return out;
}

std::string tempco_csv(const std::vector<UnitCurves>& units) {
  std::string out = row({"unit", "coefficient", "reference_C", "value", "std_uncertainty",
                         "value_unit", "slope_per_C", "slope_std_uncertainty", "slope_unit"});
  for (const auto& u : units) {
    const struct {
      const char* name;
      const fit::TemperatureCurve& c;
      const char* unit;
      const char* slope_unit;
      bool relative;  ///< the slope in ppm of the value at the reference (as the JSON's)
    } curves[] = {
        {"scale factor K1", u.k1, "mA/g", "ppm/degC", true},
        {"bias K0", u.k0, "µg", "µg/degC", false},
    };
    for (const auto& c : curves) {
      if (!c.c.usable) {
        out += row({u.unit, c.name, number(c.c.reference_C), "", "", "not usable: " + c.c.reason,
                    "", "", ""});
        continue;
      }
      const double slope = c.relative ? c.c.slope_per_C / c.c.value * 1e6 : c.c.slope_per_C;
      const double u_slope = c.relative ? c.c.u_slope_per_C / c.c.value * 1e6 : c.c.u_slope_per_C;
      out += row({u.unit, c.name, number(c.c.reference_C), number(c.c.value), number(c.c.u_value),
                  c.unit, number(slope), number(u_slope), c.slope_unit});
    }
  }
  return out;
}

}  // namespace accelcal::analysis
