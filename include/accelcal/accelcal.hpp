// Every public header of the library: `#include <accelcal/accelcal.hpp>` with the CMake target
// accelcal::accelcal, which links every module. A program that needs one module includes its
// headers and links its target alone (examples/find-package). Kept complete by the suite
// (the test umbrella_header).
#pragma once

#include "accelcal/analysis/allan.hpp"
#include "accelcal/analysis/budget.hpp"
#include "accelcal/analysis/calibration.hpp"
#include "accelcal/analysis/curvefit.hpp"
#include "accelcal/analysis/json.hpp"
#include "accelcal/analysis/last_calibration.hpp"
#include "accelcal/analysis/seed_demo.hpp"
#include "accelcal/analysis/static_tests.hpp"
#include "accelcal/analysis/stored_report.hpp"
#include "accelcal/analysis/stored_run.hpp"
#include "accelcal/analysis/tables.hpp"
#include "accelcal/analysis/tempco.hpp"
#include "accelcal/analysis/tumble_fit.hpp"
#include "accelcal/analysis/turn_on.hpp"

#include "accelcal/calibration/catalogue.hpp"
#include "accelcal/calibration/n_position_station.hpp"
#include "accelcal/calibration/plan.hpp"
#include "accelcal/calibration/station_model.hpp"

#include "accelcal/certificate/conformity.hpp"
#include "accelcal/certificate/content.hpp"
#include "accelcal/certificate/dcc.hpp"
#include "accelcal/certificate/inventory.hpp"
#include "accelcal/certificate/issue.hpp"
#include "accelcal/certificate/lab_profile.hpp"
#include "accelcal/certificate/labels.hpp"

#include "accelcal/core/check.hpp"
#include "accelcal/core/constants.hpp"
#include "accelcal/core/dual.hpp"
#include "accelcal/core/error.hpp"
#include "accelcal/core/file.hpp"
#include "accelcal/core/gravity.hpp"
#include "accelcal/core/huge_array.hpp"
#include "accelcal/core/rounding.hpp"
#include "accelcal/core/text.hpp"
#include "accelcal/core/units.hpp"
#include "accelcal/core/utc.hpp"
#include "accelcal/core/version.hpp"

#include "accelcal/design/design.hpp"
#include "accelcal/design/json.hpp"
#include "accelcal/design/spec.hpp"
#include "accelcal/design/verify.hpp"

#include "accelcal/fit/exponential.hpp"
#include "accelcal/fit/four_point.hpp"
#include "accelcal/fit/n_position.hpp"
#include "accelcal/fit/polynomial.hpp"
#include "accelcal/fit/temperature.hpp"

#include "accelcal/history/history.hpp"
#include "accelcal/history/unit_history.hpp"

#include "accelcal/instruments/instrument_error.hpp"
#include "accelcal/instruments/positioner.hpp"
#include "accelcal/instruments/power_supply.hpp"
#include "accelcal/instruments/scpi.hpp"
#include "accelcal/instruments/scpi_client.hpp"
#include "accelcal/instruments/sensors.hpp"
#include "accelcal/instruments/transport.hpp"
#include "accelcal/instruments/voltmeter.hpp"

#include "accelcal/io/csv.hpp"
#include "accelcal/io/table.hpp"
#include "accelcal/io/tumble_data.hpp"

#include "accelcal/live/eta.hpp"
#include "accelcal/live/pages.hpp"
#include "accelcal/live/run_view.hpp"

#include "accelcal/model/coefficient.hpp"
#include "accelcal/model/static_model.hpp"

#include "accelcal/report/certificate.hpp"
#include "accelcal/report/pdf.hpp"
#include "accelcal/report/svg_chart.hpp"

#include "accelcal/seed/paper.hpp"
#include "accelcal/seed/published_budget.hpp"
#include "accelcal/seed/seed.hpp"

#include "accelcal/serve/server.hpp"

#include "accelcal/simulator/scpi_server.hpp"
#include "accelcal/simulator/station_sim.hpp"

#include "accelcal/spreadsheet/xlsx.hpp"

#include "accelcal/station/campaign.hpp"
#include "accelcal/station/plan_check.hpp"
#include "accelcal/station/sequence.hpp"
#include "accelcal/station/sequencer.hpp"
#include "accelcal/station/station_file.hpp"
#include "accelcal/station/station_links.hpp"

#include "accelcal/stats/allan.hpp"
#include "accelcal/stats/allan_edf.hpp"
#include "accelcal/stats/comparison.hpp"
#include "accelcal/stats/power_law_noise.hpp"
#include "accelcal/stats/summary.hpp"
#include "accelcal/stats/variance_test.hpp"

#include "accelcal/store/clock_check.hpp"
#include "accelcal/store/store.hpp"
#include "accelcal/store/unit_names.hpp"

#include "accelcal/uncertainty/coverage.hpp"
#include "accelcal/uncertainty/expression.hpp"
#include "accelcal/uncertainty/input.hpp"
#include "accelcal/uncertainty/model_file.hpp"
#include "accelcal/uncertainty/model_function.hpp"
#include "accelcal/uncertainty/monte_carlo.hpp"
#include "accelcal/uncertainty/propagation.hpp"
#include "accelcal/uncertainty/random.hpp"
#include "accelcal/uncertainty/type_b.hpp"

#include "accelcal/units/unit.hpp"
