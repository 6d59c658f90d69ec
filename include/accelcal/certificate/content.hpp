// What a calibration certificate states ([ISO17025] §7.8.2, §7.8.4), gathered once from a
// stored run, its analysis and the issuing lab: the document embedded in the certificate, from
// which its HTML is rendered and against which `certificate verify` checks a file.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "accelcal/analysis/calibration.hpp"
#include "accelcal/certificate/conformity.hpp"
#include "accelcal/certificate/inventory.hpp"
#include "accelcal/certificate/lab_profile.hpp"
#include "accelcal/core/gravity.hpp"
#include "accelcal/model/static_model.hpp"
#include "accelcal/store/store.hpp"

namespace accelcal::certificate {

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
  std::optional<Conformity> conformity;  ///< where the plan gives the coefficient's limits
};

/// An instrument of the run with its calibration, as the traceability statement names it.
struct TracedInstrument {
  std::string role;
  std::string identity;  ///< as it answered *IDN?, else as the inventory names it
  std::string certificate;
  std::string calibrated_by;
  std::string due;       ///< YYYY-MM-DD
  bool overdue = false;  ///< its calibration was due before the last reading
  /// The SHA-256 of its certificate's DCC, where the inventory read the calibration from one.
  std::string certificate_sha256;
};

/// What `certificate issue` is told beside the run and the lab.
struct GatherOptions {
  const Inventory* inventory = nullptr;  ///< required: the lab's instruments
  /// Issue although an instrument was past its due date (the certificate says so).
  bool allow_overdue = false;
  /// Issue results per local g (a plan whose site gravity is assumed, not measured or computed):
  /// the certificate then says that they are not per g_n.
  bool allow_local_g = false;
  std::optional<DecisionRule> decision_rule;  ///< else the lab's default
  std::string language;                       ///< en or zh; empty: the lab's
  /// Fields that replace the plan's [item] and [customer] where they are not empty (the command
  /// line's --serial, --customer, ...).
  calibration::Item item;
  calibration::Customer customer;
  /// Why the item's serial differs from the unit measured (item.serial over the run's): without
  /// it such a serial is refused; with it the certificate states the correction as a deviation.
  std::string serial_correction;
  /// Why readings whose times go backwards (the station's clock moved back) or lie in the future
  /// may still be certified: without it they are refused; with it the certificate states it.
  std::string clock_deviation;
  /// issue(): write the certificate's DCC too (dcc.hpp), registered with it by its SHA-256.
  bool with_dcc = false;
};

/// The measured environment during the readings: the unit's temperature where the station
/// measured it, else a statement that it was not measured.
struct Environment {
  std::optional<double> min_C, max_C, mean_C;
  std::size_t readings_with_temperature = 0;
};

struct Content {
  std::string number;
  std::string replaces;         ///< the number it amends, or empty
  std::string replaces_sha256;  ///< the SHA-256 of the page it amends, where it amends one
  std::string issued_utc;       ///< as stored
  std::string calibrated_from_utc, calibrated_to_utc;  ///< the first and last reading's time
  LabProfile lab;
  calibration::Item item;
  std::optional<calibration::Customer> customer;
  std::string method;     ///< the plan's title
  std::string plan_name;  ///< the plan's file name, without its directory
  /// The software that evaluated the results: "accelcal 0.1.0 (commit ...)" ([ISO17025] §7.11).
  std::string software;
  long run_id = 0;
  Environment environment;
  /// What the results are per: the site's gravity of the plan, and the mounting whose axes the
  /// misalignments' signs refer to.
  gravity::SiteGravity gravity;
  model::Mounting mounting = model::Mounting::output_axis_along_head;
  std::vector<ResultLine> results;
  DecisionRule decision_rule = DecisionRule::simple_acceptance;
  std::string language = "en";
  /// From the unit's history up to this calibration (history::unit_history), when it gives one.
  std::string next_calibration_utc;
  std::string next_calibration_basis;
  std::vector<TracedInstrument> instruments;
  /// Departures from the record the certificate states ([ISO17025] §7.8.2.1 (m)): a serial
  /// corrected at issue, with its reason.
  std::vector<std::string> deviations;
};

/// Everything but the number, the replaced number and the time of issue, which the store gives
/// when it issues (Store::issue_certificate). The item is the plan's [item] (else the run's
/// unit as its serial) with the options' fields over it; the customer likewise. Throws
/// accelcal::Error when the analysis has no result with an uncertainty to state (a run without a
/// plan), when an instrument of the run is not in the inventory, and when one was past its due date
/// at the last reading without `allow_overdue` (naming the instrument and the date), and when
/// the plan's site gravity is assumed (results per local g) without `allow_local_g`.
Content gather(const store::Store& db, const store::RunRecord& run, const calibration::Plan& plan,
               const analysis::CalibrationResult& analysis, const LabProfile& lab,
               const GatherOptions& options);

}  // namespace accelcal::certificate
