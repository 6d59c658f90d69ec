// Commands and queries to a SCPI instrument over a Transport, with a deadline per reply and
// bounded retries of what may pass (a timeout or garbled reply: the link is reopened first, so
// that a late reply cannot answer the next query).
#pragma once

#include <chrono>
#include <functional>
#include <string>
#include <string_view>

#include "accelcal/instruments/instrument_error.hpp"
#include "accelcal/instruments/scpi.hpp"
#include "accelcal/instruments/transport.hpp"

namespace accelcal::instruments {

struct LinkOptions {
  std::chrono::milliseconds timeout{3000};  ///< per reply; default 3 s
  int retries = 2;                          ///< further attempts after a transient fault
  void validate() const;
};

class ScpiClient {
 public:
  /// `name` names the instrument in messages (e.g. "DMM keysight-34401a").
  ScpiClient(Transport& link, std::string name, LinkOptions options = {});

  void command(std::string_view text);
  /// Sends and reads one reply line, retried within bounds on transient faults.
  std::string query(std::string_view text, std::chrono::milliseconds timeout);
  std::string query(std::string_view text) { return query(text, options_.timeout); }
  /// Runs `parse` on the reply of `text`, retrying when it throws a transient fault.
  template <class T>
  T query_parsed(std::string_view text, std::chrono::milliseconds timeout,
                 const std::function<T(const std::string&)>& parse);

  Identification identify();
  /// Reads the error queue (SYST:ERR?) until it is empty; throws InstrumentError (instrument)
  /// listing every error found, after `context` (e.g. "after configuration").
  void check_errors(const std::string& context);

  const std::string& name() const { return name_; }
  /// The time allowed for a reply (LinkOptions::timeout).
  std::chrono::milliseconds timeout() const { return options_.timeout; }
  /// How often the link was reopened after a transient fault: a change says the instrument at
  /// the other end may have been restarted since.
  int faults_recovered() const { return recovered_; }
  /// Called with each transient fault that is retried (e.g. to log it as an event); may be
  /// empty. It may throw, which ends the operation in hand.
  void on_retry(std::function<void(const InstrumentError&)> observer) {
    observer_ = std::move(observer);
  }

 private:
  /// Reopens the link after the transient fault `e` (counted in faults_recovered()).
  void recover(const InstrumentError& e);

  Transport& link_;
  std::string name_;
  LinkOptions options_;
  int recovered_ = 0;
  std::function<void(const InstrumentError&)> observer_;
};

template <class T>
T ScpiClient::query_parsed(std::string_view text, std::chrono::milliseconds timeout,
                           const std::function<T(const std::string&)>& parse) {
  for (int attempt = 0;; ++attempt) {
    try {
      link_.write_line(text);
      return parse(link_.read_line(timeout));
    } catch (const InstrumentError& e) {
      if (!is_transient(e.kind()) || attempt >= options_.retries) throw;
      recover(e);
    }
  }
}

}  // namespace accelcal::instruments
