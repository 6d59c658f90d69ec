#include "accelcal/certificate/dcc_text.hpp"

#include <fmt/format.h>

#include <optional>
#include <string>

#include "accelcal/io/table.hpp"

namespace accelcal::certificate {

namespace {

std::string or_dash(const std::optional<double>& v) {
  return v ? fmt::format("{}", *v) : "—";
}

void print_header(std::ostream& out, const Dcc& d) {
  out << fmt::format("{}: DCC {} (schema {})\n", d.file, d.number, d.schema_version);
  out << fmt::format("  laboratory  {} ({})\n", d.laboratory, d.country);
  if (!d.customer.empty()) out << fmt::format("  customer    {}\n", d.customer);
  for (const auto& i : d.items) {
    std::string ids;
    for (const auto& [name, value] : i.identifications) ids += fmt::format(", {} {}", name, value);
    out << fmt::format("  item        {}, {} {}{}\n", i.name, i.manufacturer, i.model, ids);
  }
  out << fmt::format("  performed   {} to {}\n", d.begin_date, d.end_date);
  if (!d.replaces.empty()) out << fmt::format("  replaces    {}\n", d.replaces);
  if (!d.recalibration_date.empty()) {
    out << fmt::format("  recalibrate {}\n", d.recalibration_date);
  }
  if (!d.software.empty()) out << fmt::format("  software    {}\n", d.software);
}

}  // namespace

void print_dcc(std::ostream& out, const Dcc& d) {
  print_header(out, d);
  io::Table t;
  t.column("result", io::Align::left)
      .column("value")
      .column("unit", io::Align::left)
      .column("U")
      .column("k")
      .column("p");
  for (const auto& q : d.quantities) {
    const std::string name = q.name.empty() ? q.result : q.result + ": " + q.name;
    if (q.values.empty()) t.row({name, q.text, "", "", "", ""});
    for (const auto& v : q.values) {
      t.row({name, fmt::format("{}", v.value), v.unit, or_dash(v.expanded_uncertainty),
             or_dash(v.coverage_factor), or_dash(v.coverage_probability)});
    }
  }
  io::print_text(out, t);
}

}  // namespace accelcal::certificate
