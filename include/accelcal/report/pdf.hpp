// Printing a page to PDF with headless Chromium (Debian's chromium): the paged-media rules of
// the page (A4, margin boxes, repeated table headers) are Chromium's to lay out.
#pragma once

#include <optional>
#include <string>

namespace accelcal::report {

struct PdfOptions {
  /// The browser to run; empty: $ACCELCAL_CHROMIUM, else chromium, chromium-browser or
  /// google-chrome on PATH.
  std::string chromium;
  double timeout_s = 120.0;  ///< the browser is killed after this long
};

struct PdfResult {
  bool written = false;
  bool chromium_found = false;
  std::string reason;  ///< why not written
};

/// The browser PdfOptions names, if there is one.
std::optional<std::string> find_chromium(const PdfOptions& options);

/// Prints the HTML file `html_file` to `pdf_file` (replaced). Never throws for a browser that
/// is absent, fails or hangs: the result says why no PDF was written.
PdfResult print_pdf(const std::string& html_file, const std::string& pdf_file,
                    const PdfOptions& options);

}  // namespace accelcal::report
