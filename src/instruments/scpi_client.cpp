#include "accelcal/instruments/scpi_client.hpp"

#include <thread>

#include "accelcal/instruments/instrument_error.hpp"

namespace accelcal::instruments {

void LinkOptions::validate() const {
  if (timeout.count() <= 0) throw Error("the reply timeout must be positive");
  if (retries < 0 || retries > 20) {
    throw Error("retries must lie in 0..20, got " + std::to_string(retries));
  }
}

ScpiClient::ScpiClient(Transport& link, std::string name, LinkOptions options)
    : link_(link), name_(std::move(name)), options_(options) {
  options_.validate();
}

void ScpiClient::recover(const InstrumentError& e) {
  ++recovered_;
  if (observer_) observer_(e);
  // Reopen the link; if the instrument is not back yet, the next attempt reports it.
  for (int i = 0; i < 3; ++i) {
    try {
      link_.reconnect();
      return;
    } catch (const InstrumentError&) {
      std::this_thread::sleep_for(std::chrono::milliseconds(100 * (i + 1)));
    }
  }
}

void ScpiClient::command(std::string_view text) {
  for (int attempt = 0;; ++attempt) {
    try {
      link_.write_line(text);
      return;
    } catch (const InstrumentError& e) {
      if (!is_transient(e.kind()) || attempt >= options_.retries) throw;
      recover(e);
    }
  }
}

std::string ScpiClient::query(std::string_view text, std::chrono::milliseconds timeout) {
  return query_parsed<std::string>(text, timeout, [](const std::string& s) { return s; });
}

Identification ScpiClient::identify() {
  return query_parsed<Identification>("*IDN?", options_.timeout, [this](const std::string& s) {
    return parse_identification(s, name_);
  });
}

void ScpiClient::check_errors(const std::string& context) {
  std::string errors;
  // A real queue holds at most a few dozen entries; more means the replies are not errors.
  for (int i = 0; i < 32; ++i) {
    const ScpiError e = query_parsed<ScpiError>(
        "SYST:ERR?", options_.timeout,
        [this](const std::string& s) { return parse_scpi_error(s, name_); });
    if (e.code == 0) break;
    errors += (errors.empty() ? "" : "; ") + std::to_string(e.code) + " \"" + e.message + "\"";
  }
  if (!errors.empty()) {
    throw InstrumentError(FaultKind::instrument, name_, "error queue " + context + ": " + errors);
  }
}

}  // namespace accelcal::instruments
