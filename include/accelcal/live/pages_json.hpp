// The web view's pages (`accelcal serve`): the list of runs and one run as it goes, each one
// self-contained HTML (inline style and script, nothing loaded from elsewhere) that shows the
// document it was made from and then polls its JSON endpoint to follow the run without a reload.
// Every string of the database reaches the page as data (a JSON island whose <, > and & are
// escaped) and the DOM as text (textContent), never as markup.
#pragma once

#include <string>

#include "accelcal/live/run_view_json.hpp"

namespace accelcal::live {

struct PageOptions {
  /// Appended to every link and request the page makes (the access token: "?token=..."), as
  /// given; empty without one.
  std::string query;
  int poll_ms = 2000;  ///< how often the page asks for the latest document
};

/// The runs (run_list_json), polling /api/runs.
std::string run_list_page(const Json& runs, const PageOptions& options);

/// One run (run_state_json with "results": run_results_json), polling /api/runs/N.
std::string run_page(const Json& run, const PageOptions& options);

/// A page that says what went wrong (an unknown run, a refused request), with the status line.
std::string message_page(int status, const std::string& title, const std::string& message);

}  // namespace accelcal::live
