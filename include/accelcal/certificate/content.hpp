// What a calibration certificate states ([ISO17025] §7.8.2, §7.8.4), gathered once from a
// stored run, its analysis and the issuing lab: the document embedded in the certificate, from
// which its HTML is rendered and against which `certificate verify` checks a file.
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "accelcal/analysis/calibration.hpp"
#include "accelcal/certificate/lab_profile.hpp"
#include "accelcal/store/store.hpp"

namespace accelcal::certificate {

using Json = nlohmann::ordered_json;

/// One result as stated: a coefficient at a set point, its value and U rounded together
/// ([JCGM100] 7.2.6), with k and the coverage probability.
struct ResultLine {
  std::string quantity;  ///< K1, K0, delta_o, ...
  std::string symbol;    ///< as people write it: K1, K0, δo, ...
  std::string unit;      ///< mA/g, µg, ...
  std::optional<double> temperature_C;
  std::size_t runs = 0;
  double value = 0.0;  ///< unrounded, as computed
  double expanded_uncertainty = 0.0;
  double coverage_factor = 0.0;
  double coverage_probability = 0.95;
  std::string stated_value;  ///< rounded to U's last digit
  std::string stated_uncertainty;
};

/// The measured environment during the readings: the unit's temperature where the station
/// measured it, else a statement that it was not measured.
struct Environment {
  std::optional<double> min_C, max_C, mean_C;
  std::size_t readings_with_temperature = 0;
};

struct Content {
  std::string number;
  std::string replaces;                                ///< the number it amends, or empty
  std::string issued_utc;                              ///< as stored
  std::string calibrated_from_utc, calibrated_to_utc;  ///< the first and last reading's time
  LabProfile lab;
  calibration::Item item;
  std::optional<calibration::Customer> customer;
  std::string method;     ///< the plan's title
  std::string plan_name;  ///< the plan's file name, without its directory
  long run_id = 0;
  Environment environment;
  std::vector<ResultLine> results;
  std::vector<std::pair<std::string, std::string>> instruments;  ///< role, *IDN? identity
};

/// Everything but the number, the replaced number and the time of issue, which the store gives
/// when it issues (Store::issue_certificate). The item is the plan's [item], else the run's unit
/// as its serial. Throws accelcal::Error when the analysis has no result with an uncertainty to
/// state (a run without a plan).
Content gather(const store::Store& db, const store::RunRecord& run, const calibration::Plan& plan,
               const analysis::CalibrationAnalysis& analysis, const LabProfile& lab);

/// The document embedded in the certificate (docs/certificate.md).
Json document(const Content& c);

/// The certificate as a self-contained HTML page for A4: the number and "Page x of y" on every
/// printed page, the document embedded (script type application/json) with its SHA-256 shown.
std::string render_html(const Json& document);

/// SHA-256 of the document as embedded (its compact JSON text).
std::string document_sha256(const Json& document);

/// What `certificate verify` finds in a certificate file.
struct Verification {
  bool intact = false;
  std::string number;
  std::string document_sha256;
  std::string reason;  ///< why not intact
};

/// The embedded document read back from `html`, the page rendered again from it and compared
/// with the file byte for byte: any change to a shown number or to the document breaks it.
Verification verify_html(const std::string& html);

}  // namespace accelcal::certificate
