#include "accelcal/io/text_table.hpp"

#include <algorithm>
#include <sstream>

#include "accelcal/core/error.hpp"

namespace accelcal::io {

namespace {

// Display width of UTF-8 text: counts code points, not bytes (the tables use µ, θ, δ, ²).
std::size_t display_width(const std::string& s) {
  return static_cast<std::size_t>(
      std::count_if(s.begin(), s.end(), [](char c) { return (c & 0xC0) != 0x80; }));
}

void pad(std::ostream& out, const std::string& text, std::size_t width, TextTable::Align align) {
  const std::size_t fill = width - std::min(width, display_width(text));
  if (align == TextTable::Align::right) out << std::string(fill, ' ');
  out << text;
  if (align == TextTable::Align::left) out << std::string(fill, ' ');
}

}  // namespace

TextTable& TextTable::column(std::string header, Align align) {
  headers_.push_back(std::move(header));
  aligns_.push_back(align);
  return *this;
}

TextTable& TextTable::row(std::vector<std::string> cells) {
  if (cells.size() != headers_.size()) {
    throw Error("text table: a row of " + std::to_string(cells.size()) + " cells for " +
                std::to_string(headers_.size()) + " columns");
  }
  rows_.push_back(std::move(cells));
  return *this;
}

void TextTable::print(std::ostream& out, const std::string& indent) const {
  std::vector<std::size_t> width(headers_.size());
  for (std::size_t c = 0; c < headers_.size(); ++c) {
    width[c] = display_width(headers_[c]);
    for (const auto& r : rows_) width[c] = std::max(width[c], display_width(r[c]));
  }
  // Cells padded to their column; the line's trailing blanks dropped.
  auto line = [&](const std::vector<std::string>& cells) {
    std::ostringstream s;
    s << indent;
    for (std::size_t c = 0; c < cells.size(); ++c) {
      if (c > 0) s << "  ";
      pad(s, cells[c], width[c], aligns_[c]);
    }
    std::string text = s.str();
    text.erase(text.find_last_not_of(' ') + 1);
    out << text << '\n';
  };
  line(headers_);
  std::size_t total = 0;
  for (std::size_t c = 0; c < width.size(); ++c) total += width[c] + (c > 0 ? 2 : 0);
  out << indent << std::string(total, '-') << '\n';
  for (const auto& r : rows_) line(r);
}

}  // namespace accelcal::io
