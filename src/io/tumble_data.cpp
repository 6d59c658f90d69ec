#include "accelcal/io/tumble_data.hpp"

#include <array>
#include <cmath>
#include <map>
#include <utility>

#include "accelcal/io/csv.hpp"
#include "accelcal/model/static_model.hpp"
#include "accelcal/stats/summary.hpp"

namespace accelcal::io {

namespace {

constexpr long kMaxRun = 1000000000L;

struct ReferenceUnit {
  std::string_view suffix;
  double to_si;
};

struct ReferenceKind {
  std::string_view prefix;
  std::string_view quantity;
  std::array<ReferenceUnit, 2> units;  // longer suffix first, so "_ug" wins over "_g"
};

constexpr std::array<ReferenceKind, 4> kReferenceKinds{{
    {"K1_", "K1", {{{"_mA_per_g", 1e-3}, {"_A_per_g", 1.0}}}},
    {"K0_", "K0", {{{"_ug", 1e-6}, {"_g", 1.0}}}},
    {"K2_", "K2", {{{"_ug_per_g2", 1e-6}, {"_g_per_g2", 1.0}}}},
    {"delta_o_", "delta_o", {{{"_urad", 1e-6}, {"_rad", 1.0}}}},
}};

struct ReferenceColumn {
  std::size_t index;
  std::string quantity;
  std::string label;
  double to_si;
};

bool is_label(std::string_view s) {
  if (s.empty()) return false;
  for (char c : s) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9');
    if (!ok) return false;
  }
  return true;
}

std::optional<ReferenceColumn> parse_reference_column(std::string_view name, std::size_t index) {
  for (const auto& kind : kReferenceKinds) {
    if (!name.starts_with(kind.prefix)) continue;
    std::string_view rest = name.substr(kind.prefix.size());
    for (const auto& u : kind.units) {
      if (rest.size() > u.suffix.size() && rest.ends_with(u.suffix)) {
        std::string_view label = rest.substr(0, rest.size() - u.suffix.size());
        if (is_label(label)) {
          return ReferenceColumn{index, std::string(kind.quantity), std::string(label), u.to_si};
        }
      }
    }
  }
  return std::nullopt;
}

// An output column such as output_mV or E90_mV: its electrical unit, or an error naming it.
units::ElectricalUnit output_unit(const CsvTable& t, std::size_t index, std::string_view prefix) {
  const std::string& name = t.header.fields[index].text;
  const auto u = units::parse_electrical_unit(std::string_view(name).substr(prefix.size()));
  if (!u) {
    throw Error("column '" + name + "' has an unknown unit: expected " + std::string(prefix) +
                    "<unit> with <unit> one of " + std::string(units::electrical_unit_symbols()),
                t.where(t.header, index));
  }
  return *u;
}

void reject_duplicate_columns(const CsvTable& t) {
  for (std::size_t i = 0; i < t.header.fields.size(); ++i) {
    for (std::size_t j = 0; j < i; ++j) {
      if (t.header.fields[i].text == t.header.fields[j].text) {
        throw Error("column '" + t.header.fields[i].text + "' appears twice (also column " +
                        std::to_string(t.header.fields[j].column) + ")",
                    t.where(t.header, i));
      }
    }
  }
}

std::size_t required_column(const CsvTable& t, std::string_view name, std::string_view form) {
  const int i = t.column_index(name);
  if (i < 0) {
    throw Error("missing column '" + std::string(name) + "': the " + std::string(form) +
                    " needs it (see docs/formats.md)",
                SourceLocation{t.file, t.header.line, 1, std::string(name)});
  }
  return static_cast<std::size_t>(i);
}

void require_rows(const CsvTable& t) {
  if (t.rows.empty()) {
    throw Error("no data rows after the header", SourceLocation{t.file, t.header.line + 1, 1, ""});
  }
}

// For a missing column's message: the columns the header had that were not read.
std::string seen_columns(const std::vector<std::string>& ignored) {
  if (ignored.empty()) return "";
  std::string s;
  for (const auto& c : ignored) s += (s.empty() ? "" : ", ") + ("'" + c + "'");
  return "; the header has " + s +
         (ignored.size() == 1 ? ", which is not a column of the form"
                              : ", which are not columns of the form");
}

void note_ignored(TumbleData& data, const std::vector<std::string>& ignored,
                  const std::string& form) {
  if (ignored.empty()) return;
  std::string s;
  for (const auto& c : ignored) s += (s.empty() ? "" : ", ") + ("'" + c + "'");
  data.notes.push_back("ignored column" + std::string(ignored.size() > 1 ? "s " : " ") + s + " (" +
                       form + ")");
}

// Outputs in different units are each converted, but a file that mixes them has often one
// mislabelled column: the odd one out is named.
void note_mixed_units(TumbleData& data, const CsvTable& t,
                      const std::array<std::optional<std::size_t>, 4>& columns,
                      const std::array<units::ElectricalUnit, 4>& unit) {
  std::map<std::string_view, int> count;
  for (const auto& u : unit) ++count[u.symbol];
  if (count.size() < 2) return;
  std::string_view common = unit[0].symbol;
  for (const auto& [symbol, n] : count) {
    if (n > count[common]) common = symbol;
  }
  for (std::size_t k = 0; k < 4; ++k) {
    if (unit[k].symbol == common) continue;
    data.notes.push_back("column '" + t.header.fields[*columns[k]].text + "' is in " +
                         std::string(unit[k].symbol) + " where the other outputs are in " +
                         std::string(common) +
                         ": each is read in its own unit; check that its label is right");
  }
}

double reduced_angle_deg(double angle_deg) {
  double r = std::fmod(angle_deg, 360.0);
  return r < 0.0 ? r + 360.0 : r;
}

struct PositionAccumulator {
  PositionReading reading;
  double reduced_deg = 0.0;  ///< the angle reduced modulo 360, to match rows against
  std::size_t id = 0;        ///< index of the position over the whole file
};

// The rows' values, each with the position it belongs to; grouped by position at the end, so
// that a file of many positions does not cost an allocation per position.
struct Samples {
  std::vector<std::size_t> position;
  std::vector<double> output;
  std::vector<double> temperature;  ///< empty without a temperature column

  /// Fills mean, s and samples (and the mean temperature) of every position, indexed by id.
  void summarise(std::vector<PositionReading*>& by_id) const {
    std::vector<std::size_t> start(by_id.size() + 1, 0);
    for (std::size_t p : position) ++start[p + 1];
    for (std::size_t i = 1; i < start.size(); ++i) start[i] += start[i - 1];
    std::vector<std::size_t> next(start.begin(), start.end() - 1);
    std::vector<double> out(output.size()), temp(temperature.size());
    for (std::size_t r = 0; r < position.size(); ++r) {
      const std::size_t k = next[position[r]]++;
      out[k] = output[r];
      if (!temperature.empty()) temp[k] = temperature[r];
    }
    for (std::size_t id = 0; id < by_id.size(); ++id) {
      const std::span<const double> values(out.data() + start[id], start[id + 1] - start[id]);
      const stats::Summary s = stats::summarize(values);
      by_id[id]->mean_output = s.mean;
      by_id[id]->s_output = s.s;
      by_id[id]->samples = s.n;
      if (!temp.empty()) {
        by_id[id]->temperature_C =
            stats::summarize(std::span<const double>(temp.data() + start[id], values.size())).mean;
      }
    }
  }
};

TumbleData read_long(const CsvTable& t) {
  const std::string_view form = "long form (unit,run,angle_deg,output_<unit>)";
  const std::size_t c_unit = required_column(t, "unit", form);
  const std::size_t c_run = required_column(t, "run", form);
  const std::size_t c_angle = required_column(t, "angle_deg", form);
  std::optional<std::size_t> c_output;
  std::optional<std::size_t> c_temp;
  std::optional<std::size_t> c_direction;
  std::optional<std::size_t> c_mounting;
  std::vector<std::string> ignored;
  units::ElectricalUnit unit{};
  for (std::size_t i = 0; i < t.header.fields.size(); ++i) {
    const std::string& name = t.header.fields[i].text;
    if (i == c_unit || i == c_run || i == c_angle) continue;
    if (name == "temperature_C") {
      c_temp = i;
    } else if (name == "direction") {
      c_direction = i;
    } else if (name == "mounting") {
      c_mounting = i;
    } else if (name == "time_utc") {
      // Each reading's time: stored by db import (a calibration's date), not fitted.
    } else if (name.starts_with("output_")) {
      if (c_output) {
        throw Error("a second output column '" + name + "': the long form has exactly one",
                    t.where(t.header, i));
      }
      unit = output_unit(t, i, "output_");
      c_output = i;
    } else {
      ignored.push_back(name);
    }
  }
  if (!c_output) {
    throw Error("missing column 'output_<unit>' (e.g. output_V, output_mV, output_mA)" +
                    seen_columns(ignored),
                SourceLocation{t.file, t.header.line, 1, "output_<unit>"});
  }
  require_rows(t);

  TumbleData data;
  data.file = t.file;
  data.form = TumbleForm::long_form;
  data.output_kind = unit.kind;
  data.output_unit = std::string(unit.symbol);
  note_ignored(data, ignored,
               "the long form reads unit, run, angle_deg, output_<unit>, temperature_C, "
               "direction, mounting and time_utc");

  std::map<std::pair<std::string, long>, std::size_t> run_index;
  std::vector<std::vector<PositionAccumulator>> accumulators;
  constexpr std::size_t kNone = static_cast<std::size_t>(-1);
  std::size_t last_run = kNone;
  std::size_t position_count = 0;
  Samples samples;
  samples.position.reserve(t.rows.size());
  samples.output.reserve(t.rows.size());
  for (const CsvRow& row : t.rows) {
    std::string unit_id = parse_unit_name(t, row, c_unit);
    const long run = parse_integer(t, row, c_run, 1, kMaxRun);
    const double angle = parse_number(t, row, c_angle);
    const double output = parse_number(t, row, *c_output) * unit.to_si;
    std::optional<model::Direction> direction;
    if (c_direction) {
      const std::string& text = row.fields[*c_direction].text;
      direction = model::parse_direction(text);
      if (!direction) {
        throw Error("'" + text + "' is not a direction: expected forward or reverse",
                    t.where(row, *c_direction));
      }
    }
    std::optional<model::Mounting> mounting;
    if (c_mounting) {
      const std::string& text = row.fields[*c_mounting].text;
      mounting = model::parse_mounting(text);
      if (!mounting) {
        throw Error("'" + text +
                        "' is not a mounting: expected oa (output axis along the head) or pa "
                        "(pendulous axis along the head)",
                    t.where(row, *c_mounting));
      }
    }
    // Rows of one run are usually adjacent: the previous row's run is tried first.
    std::size_t run_at = last_run;
    bool inserted = false;
    if (run_at == kNone || data.runs[run_at].run != run || data.runs[run_at].unit != unit_id) {
      const auto found = run_index.try_emplace({unit_id, run}, data.runs.size());
      run_at = found.first->second;
      inserted = found.second;
    }
    last_run = run_at;
    if (inserted) {
      TumbleRun r;
      r.unit = std::move(unit_id);
      r.run = run;
      r.where = t.where(row, c_unit);
      data.runs.push_back(std::move(r));
      accumulators.emplace_back();
    }
    auto& positions = accumulators[run_at];
    PositionAccumulator* acc = nullptr;
    const double reduced = reduced_angle_deg(angle);
    for (auto& p : positions) {
      if (std::abs(p.reduced_deg - reduced) <= 1e-9 && p.reading.direction == direction &&
          p.reading.mounting == mounting) {
        acc = &p;
      }
    }
    if (acc == nullptr) {
      positions.emplace_back();
      acc = &positions.back();
      acc->reading.angle_deg = angle;
      acc->reduced_deg = reduced;
      acc->id = position_count++;
      acc->reading.direction = direction;
      acc->reading.mounting = mounting;
      acc->reading.where = t.where(row, c_angle);
    }
    samples.position.push_back(acc->id);
    samples.output.push_back(output);
    if (c_temp) samples.temperature.push_back(parse_number(t, row, *c_temp));
  }
  std::vector<PositionReading*> by_id(position_count);
  for (std::size_t i = 0; i < data.runs.size(); ++i) {
    data.runs[i].positions.reserve(accumulators[i].size());
    for (auto& acc : accumulators[i]) {
      data.runs[i].positions.push_back(std::move(acc.reading));
      by_id[acc.id] = &data.runs[i].positions.back();
    }
  }
  samples.summarise(by_id);
  return data;
}

TumbleData read_wide(const CsvTable& t) {
  const std::string_view form = "wide form (unit,run,E0_<unit>,E90_<unit>,E180_<unit>,E270_<unit>)";
  const std::size_t c_unit = required_column(t, "unit", form);
  const std::size_t c_run = required_column(t, "run", form);
  constexpr std::array<std::string_view, 4> prefixes{"E0_", "E90_", "E180_", "E270_"};
  constexpr std::array<double, 4> angles{0.0, 90.0, 180.0, 270.0};
  std::array<std::optional<std::size_t>, 4> c_out;
  std::array<units::ElectricalUnit, 4> out_unit{};
  std::optional<std::size_t> c_temp;
  std::vector<ReferenceColumn> refs;
  std::vector<std::string> ignored;
  for (std::size_t i = 0; i < t.header.fields.size(); ++i) {
    const std::string& name = t.header.fields[i].text;
    if (i == c_unit || i == c_run) continue;
    bool matched = false;
    for (std::size_t k = 0; k < 4; ++k) {
      if (name.starts_with(prefixes[k])) {
        out_unit[k] = output_unit(t, i, prefixes[k]);
        c_out[k] = i;
        matched = true;
      }
    }
    if (matched) continue;
    if (name == "temperature_C") {
      c_temp = i;
    } else if (auto ref = parse_reference_column(name, i)) {
      refs.push_back(*ref);
    } else {
      ignored.push_back(name);
    }
  }
  for (std::size_t k = 0; k < 4; ++k) {
    if (!c_out[k]) {
      throw Error("missing column '" + std::string(prefixes[k]) +
                      "<unit>': a four-point wide-form file needs E0, E90, E180 and E270" +
                      seen_columns(ignored),
                  SourceLocation{t.file, t.header.line, 1, std::string(prefixes[k]) + "<unit>"});
    }
    if (out_unit[k].kind != out_unit[0].kind) {
      throw Error("column '" + t.header.fields[*c_out[k]].text + "' is a " +
                      (out_unit[k].kind == units::OutputKind::voltage ? "voltage" : "current") +
                      " but '" + t.header.fields[*c_out[0]].text +
                      "' is not: all outputs must be voltages or all currents",
                  t.where(t.header, *c_out[k]));
    }
  }
  require_rows(t);

  TumbleData data;
  data.file = t.file;
  data.form = TumbleForm::wide_form;
  data.output_kind = out_unit[0].kind;
  data.output_unit = std::string(out_unit[0].symbol);
  note_ignored(data, ignored,
               "the wide form reads unit, run, E0_<unit>, E90_<unit>, E180_<unit>, E270_<unit>, "
               "temperature_C and reference columns such as K1_paper_mA_per_g");
  note_mixed_units(data, t, c_out, out_unit);
  std::map<std::pair<std::string, long>, std::size_t> seen;
  for (const CsvRow& row : t.rows) {
    TumbleRun r;
    r.unit = parse_unit_name(t, row, c_unit);
    r.run = parse_integer(t, row, c_run, 1, kMaxRun);
    r.where = t.where(row, c_unit);
    auto [it, inserted] = seen.try_emplace({r.unit, r.run}, row.line);
    if (!inserted) {
      throw Error("unit " + r.unit + " run " + std::to_string(r.run) +
                      " appears twice (first on line " + std::to_string(it->second) +
                      "): each run has one row in the wide form",
                  t.where(row, c_run));
    }
    std::optional<double> temperature;
    if (c_temp) temperature = parse_number(t, row, *c_temp);
    for (std::size_t k = 0; k < 4; ++k) {
      PositionReading p;
      p.angle_deg = angles[k];
      p.mean_output = parse_number(t, row, *c_out[k]) * out_unit[k].to_si;
      p.samples = 1;
      p.temperature_C = temperature;
      p.where = t.where(row, *c_out[k]);
      r.positions.push_back(p);
    }
    for (const auto& ref : refs) {
      r.references.push_back({t.header.fields[ref.index].text, ref.quantity, ref.label,
                              parse_number(t, row, ref.index) * ref.to_si,
                              t.where(row, ref.index)});
    }
    data.runs.push_back(std::move(r));
  }
  return data;
}

}  // namespace

namespace {

// The table as tumble data, in the form its header says.
TumbleData tumble_from_table(const CsvTable& t) {
  reject_duplicate_columns(t);
  TumbleData data;
  bool found = false;
  if (t.column_index("angle_deg") >= 0) {
    data = read_long(t);
    found = true;
  }
  for (const auto& f : t.header.fields) {
    if (!found && f.text.starts_with("E0_")) {
      data = read_wide(t);
      found = true;
    }
  }
  if (!found) {
    std::string header;
    for (const auto& f : t.header.fields) header += (header.empty() ? "" : ", ") + f.text;
    throw Error(
        "cannot tell the file's form from its header: expected long form "
        "'unit,run,angle_deg,output_<unit>' or wide form "
        "'unit,run,E0_<unit>,E90_<unit>,E180_<unit>,E270_<unit>' (see docs/formats.md); read " +
            std::to_string(t.header.fields.size()) + " column" +
            (t.header.fields.size() == 1 ? "" : "s") + " separated by " +
            delimiter_name(t.delimiter) + ": " + header +
            (t.header.fields.size() == 1 ? " (give --delimiter if the file uses another)" : ""),
        SourceLocation{t.file, t.header.line, 1, ""});
  }
  if (t.delimiter != ',') {
    data.notes.insert(data.notes.begin(),
                      "fields separated by " + delimiter_name(t.delimiter) +
                          (t.decimal_comma ? ", numbers read with a decimal comma or point" : ""));
  }
  return data;
}

}  // namespace

TumbleData read_tumble_csv(std::istream& in, const std::string& file_name,
                           const CsvDialect& dialect) {
  return tumble_from_table(read_csv(in, file_name, dialect));
}

TumbleData read_tumble_csv_file(const std::string& path, const std::string& encoding) {
  CsvDialect d;
  d.encoding = encoding;
  return read_tumble_csv_file(path, d);
}

TumbleData read_tumble_csv_file(const std::string& path, const CsvDialect& dialect) {
  return tumble_from_table(read_csv_file(path, dialect));
}

}  // namespace accelcal::io
