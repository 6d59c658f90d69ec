#include "accelcal/certificate/inventory.hpp"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <string>
#include <vector>

#include "accelcal/certificate/dcc.hpp"
#include "accelcal/core/error.hpp"
#include "accelcal/core/file.hpp"
#include "toml_reader.hpp"

namespace accelcal::certificate {

namespace {

std::string normalised(std::string s) {
  const auto first = s.find_first_not_of(" \t");
  const auto last = s.find_last_not_of(" \t");
  s = first == std::string::npos ? std::string() : s.substr(first, last - first + 1);
  std::transform(s.begin(), s.end(), s.begin(),
                 [](unsigned char c) { return static_cast<char>(std::toupper(c)); });
  return s;
}

// Manufacturer, model and serial of an *IDN? reply (IEEE 488.2 §10.14): its first three fields.
std::vector<std::string> idn_fields(const std::string& idn) {
  std::vector<std::string> f;
  std::size_t start = 0;
  while (f.size() < 3) {
    const auto comma = idn.find(',', start);
    f.push_back(normalised(idn.substr(start, comma - start)));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return f;
}

// A date as YYYY-MM-DD: a TOML date, or a string in that form.
std::string date_of(const detail::TomlReader& rd, const toml::table& t, const std::string& path) {
  const toml::node& n = rd.required(t, "due", path);
  if (const auto d = n.value<toml::date>()) {
    char buf[16];
    std::snprintf(buf, sizeof buf, "%04d-%02d-%02d", static_cast<int>(d->year),
                  static_cast<int>(d->month), static_cast<int>(d->day));
    return buf;
  }
  rd.fail(n, path + ".due", "'due' must be a date, written as 2027-03-01 (no quotes)");
}

// Whether a DCC is of the instrument an entry names by its *IDN? reply: one of its items has
// the reply's serial among its identifications. An identity in words (not a reply) cannot be
// compared and is taken as it is.
bool dcc_of_instrument(const Dcc& d, const std::string& identity) {
  const std::vector<std::string> f = idn_fields(identity);
  if (identity.find(',') == std::string::npos || f.size() < 3) return true;
  for (const auto& item : d.items) {
    for (const auto& id : item.identifications) {
      if (normalised(id.second) == f[2]) return true;
    }
  }
  return false;
}

std::string items_of(const Dcc& d) {
  std::string out;
  for (const auto& item : d.items) {
    out += (out.empty() ? "" : "; ") + item.manufacturer + " " + item.model;
    for (const auto& id : item.identifications) out += ", " + id.first + " " + id.second;
  }
  return out;
}

// The calibration of an entry that names its certificate's DCC (`dcc`, relative to the
// inventory): the certificate's number and issuer and the recalibration date it states, or
// the entry's own `due` where the lab sets the interval itself.
void from_dcc(const detail::TomlReader& rd, const toml::table& t, const std::string& file,
              InventoryEntry& e) {
  for (const char* key : {"certificate", "calibrated_by"}) {
    if (t.contains(key)) {
      rd.fail(*t.get(key), std::string("instrument.") + key,
              std::string("'") + key +
                  "' is read from the instrument's DCC (dcc): give one or the other");
    }
  }
  const std::filesystem::path named(rd.string(t, "dcc", "instrument"));
  e.dcc = named.is_absolute() ? named.string()
                              : (std::filesystem::path(file).parent_path() / named).string();
  std::string text;
  Dcc d;
  try {
    text = file::read_text(e.dcc);
    d = read_dcc(text, e.dcc);
  } catch (const Error& err) {
    rd.fail(*t.get("dcc"), "instrument.dcc", std::string("its DCC cannot be used: ") + err.what());
  }
  if (!dcc_of_instrument(d, e.identity)) {
    rd.fail(*t.get("dcc"), "instrument.dcc",
            "its DCC (" + e.dcc + ", certificate " + d.number + ") is of " + items_of(d) +
                ", not of '" + e.identity + "' (the serial differs)");
  }
  e.certificate = d.number;
  e.calibrated_by = d.laboratory;
  e.dcc_sha256 = file::sha256_hex(text);
  if (t.contains("due")) {
    e.due = date_of(rd, t, "instrument");
  } else if (!d.recalibration_date.empty()) {
    e.due = d.recalibration_date;
  } else {
    rd.fail(*t.get("dcc"), "instrument.dcc",
            "its DCC (" + e.dcc + ") states no recalibration date: give 'due' as well");
  }
}

}  // namespace

bool same_instrument(const std::string& idn_a, const std::string& idn_b) {
  return idn_fields(idn_a) == idn_fields(idn_b);
}

const InventoryEntry* Inventory::find(const std::string& role, const std::string& identity) const {
  for (const auto& e : instruments) {
    if (e.role != role) continue;
    if (identity.empty() || same_instrument(e.identity, identity)) return &e;
  }
  return nullptr;
}

Inventory parse_inventory(const std::string& text, const std::string& file) {
  detail::TomlReader rd(file);
  const toml::table root = rd.parse(text);
  rd.allow_only(root, "the inventory", {"instrument"});
  Inventory inv;
  inv.file = file;
  const toml::node& list = rd.required(root, "instrument", "");
  const toml::array* a = list.as_array();
  if (a == nullptr || a->empty()) {
    rd.fail(list, "instrument", "give each instrument as an [[instrument]] table");
  }
  for (const toml::node& n : *a) {
    const toml::table& t = rd.table(n, "instrument");
    rd.allow_only(t, "instrument",
                  {"role", "identity", "certificate", "calibrated_by", "due", "dcc"});
    InventoryEntry e;
    e.line = static_cast<std::size_t>(t.source().begin.line);
    e.role = rd.string(t, "role", "instrument");
    e.identity = rd.string(t, "identity", "instrument");
    if (t.contains("dcc")) {
      from_dcc(rd, t, file, e);
    } else {
      e.certificate = rd.string(t, "certificate", "instrument");
      e.calibrated_by = rd.string(t, "calibrated_by", "instrument");
      e.due = date_of(rd, t, "instrument");
    }
    for (const auto& other : inv.instruments) {
      if (other.role == e.role && same_instrument(other.identity, e.identity)) {
        rd.fail_table(t, "instrument",
                      "instrument '" + e.identity + "' (" + e.role +
                          ") is listed twice, also at "
                          "line " +
                          std::to_string(other.line) + ": keep its current calibration only");
      }
    }
    inv.instruments.push_back(std::move(e));
  }
  return inv;
}

Inventory read_inventory(const std::string& path) {
  return parse_inventory(file::read_text(path), path);
}

}  // namespace accelcal::certificate
