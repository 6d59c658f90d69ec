// Reading TOML files with messages that name the file, line, column and key: shared by the
// model-file, catalogue and plan readers. Internal to the library (not installed).
#pragma once

#include <toml++/toml.h>
#include <algorithm>
#include <cmath>
#include <fstream>
#include <initializer_list>
#include <optional>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include "accelcal/core/error.hpp"
#include "accelcal/core/file.hpp"
#include "accelcal/core/text.hpp"
#include "accelcal/units/unit.hpp"
#include "toml_depth.hpp"

namespace accelcal::detail {

inline SourceLocation toml_location(const std::string& file, const toml::source_region& r,
                                    std::string field) {
  return SourceLocation{file, r.begin.line, r.begin.column, std::move(field)};
}

class TomlReader {
 public:
  explicit TomlReader(std::string file) : file_(std::move(file)) {}

  const std::string& file() const { return file_; }

  /// Parses text; TOML syntax errors become accelcal::Error at their line and column, and a
  /// text nested deeper than kMaxTomlNesting is refused before the library sees it.
  toml::table parse(std::string_view text) const {
    const TomlDepth d = toml_depth(text);
    if (d.line != 0) {
      throw Error("TOML nested deeper than " + std::to_string(kMaxTomlNesting) +
                      " levels (keys, tables, arrays): no accelcal file needs that many",
                  SourceLocation{file_, d.line, d.column, ""});
    }
    try {
      return toml::parse(text, file_);
    } catch (const toml::parse_error& e) {
      throw Error("TOML syntax: " + std::string(e.description()),
                  toml_location(file_, e.source(), ""));
    }
  }

  toml::table parse_file() const { return parse(file::read_text(file_)); }

  [[noreturn]] void fail(const toml::node& n, const std::string& field,
                         const std::string& message) const {
    throw Error(message, toml_location(file_, n.source(), field));
  }

  [[noreturn]] void fail_table(const toml::table& t, const std::string& field,
                               const std::string& message) const {
    throw Error(message, toml_location(file_, t.source(), field));
  }

  void allow_only(const toml::table& t, const std::string& path,
                  std::initializer_list<std::string_view> keys) const {
    allow_only(t, path, std::vector<std::string_view>(keys));
  }

  void allow_only(const toml::table& t, const std::string& path,
                  const std::vector<std::string_view>& keys) const {
    for (auto&& [k, v] : t) {
      if (std::find(keys.begin(), keys.end(), k.str()) == keys.end()) {
        std::string list;
        for (auto key : keys) list += (list.empty() ? "" : ", ") + std::string(key);
        throw Error(
            "unknown key '" + std::string(k.str()) + "' in " + path + ": expected one of " + list,
            toml_location(file_, k.source(), join(path, k.str())));
      }
    }
  }

  const toml::node& required(const toml::table& t, std::string_view key,
                             const std::string& path) const {
    const toml::node* n = t.get(key);
    if (n == nullptr) {
      fail_table(t, join(path, key),
                 "missing '" + std::string(key) + "' in " +
                     (path.empty() ? std::string("the file") : path));
    }
    return *n;
  }

  double number(const toml::table& t, std::string_view key, const std::string& path) const {
    const toml::node& n = required(t, key, path);
    if (!n.is_number()) fail(n, join(path, key), "'" + std::string(key) + "' must be a number");
    const double v = *n.value<double>();
    if (!std::isfinite(v))
      fail(n, join(path, key), "'" + std::string(key) + "' must be a finite number");
    return v;
  }

  std::optional<double> optional_number(const toml::table& t, std::string_view key,
                                        const std::string& path) const {
    if (!t.contains(key)) return std::nullopt;
    return number(t, key, path);
  }

  /// A number in `unit`, or a value with its unit as people write it ("0.5 kOhm" for a key in
  /// ohm, "20 urad" for one in rad), converted by the units library; a value of another
  /// quantity is refused at its line, naming both units.
  double quantity(const toml::table& t, std::string_view key, const std::string& path,
                  const std::string& unit) const {
    const toml::node& n = required(t, key, path);
    if (!n.is_string()) return number(t, key, path);
    double v = 0.0;
    try {
      v = units::value_in(*n.value<std::string>(), unit, join(path, key));
    } catch (const Error& e) {
      fail(n, join(path, key), e.message());
    }
    if (!std::isfinite(v)) fail(n, join(path, key), "'" + std::string(key) + "' must be finite");
    return v;
  }

  double positive_quantity(const toml::table& t, std::string_view key, const std::string& path,
                           const std::string& unit) const {
    const double v = quantity(t, key, path, unit);
    if (!(v > 0.0)) fail(*t.get(key), join(path, key), "'" + std::string(key) + "' must be > 0");
    return v;
  }

  double positive(const toml::table& t, std::string_view key, const std::string& path) const {
    const double v = number(t, key, path);
    if (!(v > 0.0)) fail(*t.get(key), join(path, key), "'" + std::string(key) + "' must be > 0");
    return v;
  }

  double non_negative(const toml::table& t, std::string_view key, const std::string& path) const {
    const double v = number(t, key, path);
    if (!(v >= 0.0)) fail(*t.get(key), join(path, key), "'" + std::string(key) + "' must be >= 0");
    return v;
  }

  std::string string(const toml::table& t, std::string_view key, const std::string& path) const {
    const toml::node& n = required(t, key, path);
    if (!n.is_string()) fail(n, join(path, key), "'" + std::string(key) + "' must be a string");
    return *n.value<std::string>();
  }

  /// A serial number or unit name, as text::normalise_name keeps it (NFC, trimmed), or a
  /// failure at the key saying what character it may not hold.
  std::string name(const toml::table& t, std::string_view key, const std::string& path) const {
    const std::string s = string(t, key, path);
    const text::Name n = text::normalise_name(s);
    if (!n.problem.empty()) {
      fail(*t.get(key), join(path, key),
           "'" + std::string(key) + "' \"" + text::printable(s) +
               "\" is not a usable name: " + n.problem + " (write it as printable text)");
    }
    return n.value;
  }

  std::string optional_string(const toml::table& t, std::string_view key,
                              const std::string& path) const {
    return t.contains(key) ? string(t, key, path) : std::string();
  }

  const toml::table& table(const toml::node& n, const std::string& path) const {
    if (!n.is_table()) fail(n, path, path + " must be a table");
    return *n.as_table();
  }

  std::vector<const toml::table*> array_of_tables(const toml::table& t,
                                                  std::string_view key) const {
    const toml::node& n = required(t, key, "");
    const toml::array* a = n.as_array();
    if (a == nullptr || !a->is_array_of_tables() || a->empty()) {
      fail(n, std::string(key),
           "write '" + std::string(key) + "' as [[" + std::string(key) + "]] tables");
    }
    std::vector<const toml::table*> out;
    for (const toml::node& e : *a) out.push_back(e.as_table());
    return out;
  }

 private:
  static std::string join(const std::string& path, std::string_view key) {
    return path.empty() ? std::string(key) : path + "." + std::string(key);
  }
  std::string file_;
};

}  // namespace accelcal::detail
