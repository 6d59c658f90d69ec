# Modules and the direction of their dependencies (each links what it includes, no more):
#   model, stats, report, instruments, units -> core;  store -> model (directions, mountings);
#   fit -> model
#   certificate -> analysis, campaign, store (access inside for who may issue, report for its
#   HTML helpers, units through the TOML reader and for the DCC's SI units, history for the
#   recommended next date, io for the text tables it prints)
#   history -> analysis, campaign, store (uncertainty, stats, report, io and Eigen inside)
#   io -> model, core (stats inside for averages; model for directions and mountings)
#   spreadsheet -> io
#   uncertainty -> core (stats and units inside)
#   calibration -> uncertainty, fit, model (units inside; the whole plan file, its [sequence] too)
#   simulator -> model (units inside, for its [simulator] table);  station -> calibration,
#   instruments, store (units inside)
#   analysis -> calibration, fit, io, stats, uncertainty (from data and plan alone)
#   seed -> analysis, calibration, io, stats, uncertainty (the paper's figures and the demo)
#   campaign -> analysis, store, calibration, io (seed, station and stats inside: stored runs)
#   design -> calibration (analysis, simulator, fit, uncertainty inside)
#   access -> store (io inside for its tables; libsodium for the password hashes)
#   live -> store, station, calibration (analysis, campaign and report inside);  serve -> core
# fit and uncertainty are siblings: neither uses the other. The optional back ends (decision
# 0027), each linked by the programs that want it: store_postgresql -> store (libpqxx inside),
# spreadsheet_xlsx -> spreadsheet (libxlsxwriter), certificate_dcc -> certificate (libxml2),
# serve_http -> serve (cpp-httplib; live, analysis, campaign, history, report inside).
# The version and the commit built from (decision 0019): one generated source, so that a new
# commit recompiles it alone. Configuring again when HEAD moves keeps the commit current.
find_package(Git QUIET)
set(ACCELCAL_COMMIT "")
if(GIT_FOUND AND EXISTS ${PROJECT_SOURCE_DIR}/.git)
  execute_process(COMMAND ${GIT_EXECUTABLE} rev-parse --short=12 HEAD
                  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} OUTPUT_VARIABLE ACCELCAL_COMMIT
                  OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
  execute_process(COMMAND ${GIT_EXECUTABLE} status --porcelain --untracked-files=no
                  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} OUTPUT_VARIABLE ACCELCAL_DIRTY
                  OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
  if(ACCELCAL_COMMIT AND ACCELCAL_DIRTY)
    string(APPEND ACCELCAL_COMMIT "+")
  endif()
  foreach(f HEAD index)
    if(EXISTS ${PROJECT_SOURCE_DIR}/.git/${f})
      set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/.git/${f})
    endif()
  endforeach()
endif()
configure_file(core/version.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/version.cpp @ONLY)

# core: SHA-256 and Base64 from OpenSSL's libcrypto (decision 0027: linked as usual).
accelcal_module(core
  SOURCES core/error.cpp core/file.cpp core/gravity.cpp core/rounding.cpp
          core/text.cpp core/units.cpp core/utc.cpp core/huge_page_heap.cpp
          ${CMAKE_CURRENT_BINARY_DIR}/generated/version.cpp
  PRIVATE_DEPS fmt::fmt PkgConfig::UTF8PROC OpenSSL::Crypto)

accelcal_module(units
  SOURCES units/unit.cpp
  PUBLIC_DEPS accelcal::core
  PRIVATE_DEPS UDUNITS2::UDUNITS2)

accelcal_module(model
  SOURCES model/static_model.cpp model/coefficient.cpp
  PUBLIC_DEPS accelcal::core)

accelcal_module(fit
  SOURCES fit/four_point.cpp fit/n_position.cpp fit/polynomial.cpp fit/temperature.cpp
          fit/exponential.cpp
  PUBLIC_DEPS accelcal::model Eigen3::Eigen
  PRIVATE_DEPS Boost::boost fmt::fmt)

accelcal_module(uncertainty
  SOURCES
    uncertainty/batch_eval.cpp
    uncertainty/batch_math.cpp
    uncertainty/coverage.cpp
    uncertainty/expression.cpp
    uncertainty/input.cpp
    uncertainty/model_file.cpp
    uncertainty/model_units.cpp
    uncertainty/mc_intervals.cpp
    uncertainty/model_function.cpp
    uncertainty/monte_carlo.cpp
    uncertainty/propagation.cpp
    uncertainty/sampler.cpp
    uncertainty/type_b.cpp
  PUBLIC_DEPS accelcal::core Eigen3::Eigen
  PRIVATE_DEPS accelcal::stats accelcal::units Boost::boost fmt::fmt tomlplusplus::tomlplusplus
               Threads::Threads)
target_include_directories(accelcal_uncertainty PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/common)
# The Monte Carlo kernels never read errno: let sqrt and friends vectorise.
set_source_files_properties(uncertainty/batch_eval.cpp uncertainty/batch_math.cpp
                            uncertainty/sampler.cpp PROPERTIES COMPILE_OPTIONS -fno-math-errno)

accelcal_module(stats
  SOURCES stats/allan.cpp stats/allan_edf.cpp stats/allan_sums.cpp stats/power_law_noise.cpp stats/summary.cpp
          stats/variance_test.cpp stats/comparison.cpp
  PUBLIC_DEPS accelcal::core
  PRIVATE_DEPS Boost::boost Eigen3::Eigen Threads::Threads)
target_include_directories(accelcal_stats PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/common)

accelcal_module(io
  SOURCES io/csv.cpp io/table.cpp io/tumble_data.cpp
  PUBLIC_DEPS accelcal::model accelcal::core
  PRIVATE_DEPS accelcal::stats fmt::fmt)

# spreadsheet: io's tables as Excel workbooks. The writer, libxlsxwriter inside, is the back
# end accelcal::spreadsheet_xlsx (decision 0027).
accelcal_module(spreadsheet
  SOURCES spreadsheet/xlsx.cpp
  PUBLIC_DEPS accelcal::io accelcal::core)
target_include_directories(accelcal_spreadsheet PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/common)
if(ACCELCAL_WITH_XLSX)
  accelcal_backend(spreadsheet_xlsx FOR spreadsheet ENTRY accelcal_spreadsheet_xlsx_module
    SOURCES spreadsheet/xlsx_writer.cpp
    LIBS PkgConfig::XLSXWRITER fmt::fmt)
endif()

# calibration: the tumble test's measurement model from the instruments' specifications.
accelcal_module(calibration
  SOURCES calibration/catalogue.cpp calibration/plan.cpp calibration/station_model.cpp
          calibration/n_position_station.cpp calibration/sequence.cpp
  PUBLIC_DEPS accelcal::uncertainty accelcal::model accelcal::fit
  PRIVATE_DEPS accelcal::units tomlplusplus::tomlplusplus fmt::fmt)
target_include_directories(accelcal_calibration PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/common)

accelcal_module(instruments
  SOURCES instruments/instrument_error.cpp instruments/scpi.cpp instruments/line_buffer.cpp
          instruments/tcp_transport.cpp instruments/serial_transport.cpp
          instruments/scpi_client.cpp instruments/voltmeter.cpp instruments/positioner.cpp
          instruments/sensors.cpp instruments/power_supply.cpp
  PUBLIC_DEPS accelcal::core
  PRIVATE_DEPS fmt::fmt)

accelcal_module(simulator
  SOURCES simulator/station_sim.cpp simulator/scpi_server.cpp simulator/station_sim_file.cpp
  PUBLIC_DEPS accelcal::model Threads::Threads
  PRIVATE_DEPS accelcal::units tomlplusplus::tomlplusplus fmt::fmt)
target_include_directories(accelcal_simulator PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/common)

accelcal_module(store
  SOURCES store/store.cpp store/schema.cpp store/people.cpp store/sqlite_backend.cpp
          store/postgresql_loader.cpp
          store/unit_names.cpp store/clock_check.cpp
  PUBLIC_DEPS accelcal::model accelcal::core
  PRIVATE_DEPS SQLite::SQLite3 fmt::fmt)
target_include_directories(accelcal_store PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/common)
# The PostgreSQL back end, libpqxx inside, is accelcal::store_postgresql (decision 0027): libpq
# brings 25 shared libraries, which a program that never opens a postgresql:// database need
# not load.
if(ACCELCAL_WITH_POSTGRESQL)
  accelcal_backend(store_postgresql FOR store ENTRY accelcal_store_postgresql_module
    SOURCES store/postgresql_backend.cpp
    LIBS PkgConfig::PQXX fmt::fmt)
endif()

# access: users' passwords (Argon2id by libsodium), signing in, the roles of each action.
accelcal_module(access
  SOURCES access/access.cpp access/people_json.cpp access/people_text.cpp
  PUBLIC_DEPS accelcal::store accelcal::core nlohmann_json::nlohmann_json
  PRIVATE_DEPS accelcal::io PkgConfig::SODIUM)

accelcal_module(report
  SOURCES report/svg_chart.cpp report/page.cpp report/page_parts.cpp
          report/page_charts.cpp report/static_test_charts.cpp report/pdf.cpp
  PUBLIC_DEPS accelcal::core nlohmann_json::nlohmann_json
  PRIVATE_DEPS accelcal::model fmt::fmt)

accelcal_module(station
  SOURCES station/station_file.cpp station/sequencer.cpp station/timeline.cpp
          station/station_links.cpp station/campaign.cpp station/plan_check.cpp
          station/progress_text.cpp
  PUBLIC_DEPS accelcal::calibration accelcal::instruments accelcal::store
  PRIVATE_DEPS accelcal::units tomlplusplus::tomlplusplus fmt::fmt nlohmann_json::nlohmann_json)
target_include_directories(accelcal_station PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/common)

# analysis: one calibration's analysis for every front end, from its data and plan alone (fit,
# budget, report, run): runs fitted with their uncertainty, units summarised per set point, the
# budget, the static tests of a record, their JSON. No database, no station.
accelcal_module(analysis
  SOURCES analysis/tumble_fit.cpp analysis/budget.cpp analysis/calibration.cpp
          analysis/allan.cpp analysis/json.cpp analysis/tempco.cpp analysis/curvefit.cpp
          analysis/tables.cpp analysis/turn_on.cpp analysis/record_tests.cpp analysis/threshold.cpp
          analysis/static_tests_json.cpp analysis/fit_text.cpp analysis/budget_text.cpp
          analysis/uncertainty_text.cpp analysis/allan_text.cpp analysis/curvefit_text.cpp
          analysis/tempco_text.cpp analysis/static_tests_text.cpp
  PUBLIC_DEPS accelcal::calibration accelcal::fit accelcal::io accelcal::stats accelcal::uncertainty
              nlohmann_json::nlohmann_json
  PRIVATE_DEPS fmt::fmt)

# seed: the seed paper's own figures and arithmetic, shown beside accelcal's (never used by it).
# The paper's Table 1, its plan and its K1 model are compiled in, so that `accelcal demo` runs
# from any directory (a private generated header).
set(SEED_DIR ${PROJECT_SOURCE_DIR}/examples/yu-xiong-2018)
file(READ ${SEED_DIR}/table1.csv ACCELCAL_SEED_TABLE1_CSV)
file(READ ${SEED_DIR}/k1-proper.toml ACCELCAL_SEED_K1_PROPER_TOML)
file(READ ${SEED_DIR}/plan.toml ACCELCAL_SEED_PLAN_TOML)
configure_file(seed/seed_data.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/seed_data.hpp @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${SEED_DIR}/table1.csv
                                                               ${SEED_DIR}/k1-proper.toml
                                                               ${SEED_DIR}/plan.toml)
accelcal_module(seed
  SOURCES seed/published_budget.cpp seed/seed.cpp seed/demo.cpp seed/demo_text.cpp
  PUBLIC_DEPS accelcal::analysis accelcal::calibration accelcal::io accelcal::stats
              accelcal::uncertainty nlohmann_json::nlohmann_json
  PRIVATE_DEPS fmt::fmt)
target_include_directories(accelcal_seed PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)

# campaign: the runs a station stored, as the analysis reads them: a stored run's data and
# plan, imports and exports, the reports of stored runs with the last calibration beside them,
# a stored run's static test.
accelcal_module(campaign
  SOURCES campaign/stored_run.cpp campaign/stored_report.cpp campaign/last_calibration.cpp
          campaign/static_tests.cpp campaign/stored_run_text.cpp campaign/finished_run.cpp
  PUBLIC_DEPS accelcal::analysis accelcal::store accelcal::calibration accelcal::io
              nlohmann_json::nlohmann_json
  PRIVATE_DEPS accelcal::seed accelcal::station accelcal::stats fmt::fmt)

# history: a unit's calibrations across years, their drift and its recalibration interval.
accelcal_module(history
  SOURCES history/history.cpp history/unit_history.cpp history/page.cpp history/history_text.cpp
  PUBLIC_DEPS accelcal::analysis accelcal::campaign accelcal::store accelcal::calibration accelcal::model
              accelcal::core nlohmann_json::nlohmann_json
  PRIVATE_DEPS accelcal::uncertainty accelcal::stats accelcal::report accelcal::io fmt::fmt Eigen3::Eigen)

# certificate: calibration certificates a lab issues: its profile and numbering, what a
# certificate states (from a stored run's analysis), its page and its verification.
# The page's words are compiled in from one catalogue file (a private generated header).
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/certificate/labels.toml ACCELCAL_CERTIFICATE_LABELS_TOML)
configure_file(certificate/labels_data.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/labels_data.hpp
               @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
                                       ${CMAKE_CURRENT_SOURCE_DIR}/certificate/labels.toml)
# The Digital Calibration Certificate's schemas (PTB's, LGPL-3.0, unchanged), compiled in so
# that every DCC written or read is validated against them (libxml2 inside).
set(DCC_SCHEMA_DIR ${CMAKE_CURRENT_SOURCE_DIR}/certificate/dcc-schema)
file(READ ${DCC_SCHEMA_DIR}/dcc-3.1.2.xsd ACCELCAL_DCC_XSD)
file(READ ${DCC_SCHEMA_DIR}/SI_Format-2.1.0.xsd ACCELCAL_SI_XSD)
configure_file(certificate/dcc_schema_data.hpp.in
               ${CMAKE_CURRENT_BINARY_DIR}/generated/dcc_schema_data.hpp @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${DCC_SCHEMA_DIR}/dcc-3.1.2.xsd
                                                               ${DCC_SCHEMA_DIR}/SI_Format-2.1.0.xsd)
accelcal_module(certificate
  SOURCES certificate/lab_profile.cpp certificate/content.cpp certificate/issue.cpp
          certificate/inventory.cpp certificate/conformity.cpp certificate/labels.cpp
          certificate/page.cpp certificate/dcc_verify.cpp certificate/dcc_json.cpp
          certificate/issue_files.cpp certificate/dcc_text.cpp certificate/show.cpp
  PUBLIC_DEPS accelcal::analysis accelcal::campaign accelcal::store accelcal::calibration accelcal::core
              nlohmann_json::nlohmann_json
  PRIVATE_DEPS accelcal::access accelcal::model accelcal::report accelcal::units accelcal::history accelcal::io
               tomlplusplus::tomlplusplus fmt::fmt)
target_include_directories(accelcal_certificate PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/common
                                                        ${CMAKE_CURRENT_BINARY_DIR}/generated)
# The DCC's writer and reader, libxml2 inside (with ICU and liblzma), are the back end
# accelcal::certificate_dcc (decision 0027).
if(ACCELCAL_WITH_DCC)
  accelcal_backend(certificate_dcc FOR certificate ENTRY accelcal_certificate_dcc_module
    SOURCES certificate/xml.cpp certificate/dcc_schema.cpp certificate/dcc_parts.cpp
            certificate/dcc_write.cpp certificate/dcc_results.cpp certificate/dcc_read.cpp
            certificate/dcc_module.cpp
    LIBS accelcal::units accelcal::model LibXml2::LibXml2 fmt::fmt nlohmann_json::nlohmann_json
         Eigen3::Eigen Boost::headers)
  target_include_directories(accelcal_certificate_dcc PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated
                                                              ${CMAKE_CURRENT_SOURCE_DIR}/common)
endif()

# design: the cheapest campaign reaching target uncertainties, checked by simulating it
# (docs/design.md): the station's budget of each candidate plan, the simulated station, the
# analysis of its runs.
accelcal_module(design
  SOURCES design/spec.cpp design/predict.cpp design/design.cpp design/verify.cpp design/json.cpp
          design/design_text.cpp
  PUBLIC_DEPS accelcal::calibration accelcal::model accelcal::core nlohmann_json::nlohmann_json
  PRIVATE_DEPS accelcal::analysis accelcal::simulator accelcal::fit accelcal::uncertainty
               accelcal::stats accelcal::io accelcal::units tomlplusplus::tomlplusplus fmt::fmt)
target_include_directories(accelcal_design PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/common)

# live: what an operator sees of the run database while the station measures, as JSON and as
# self-contained pages (the web view's; docs/serve.md).
accelcal_module(live
  SOURCES live/eta.cpp live/run_view.cpp live/pages.cpp
  PUBLIC_DEPS accelcal::store accelcal::station accelcal::calibration accelcal::core
              nlohmann_json::nlohmann_json
  PRIVATE_DEPS accelcal::analysis accelcal::campaign accelcal::report fmt::fmt)

# serve: the web view over HTTP (decision 0016). The HTTP server, cpp-httplib with OpenSSL,
# zlib and Brotli inside, is the back end accelcal::serve_http (decision 0027).
accelcal_module(serve
  SOURCES serve/server.cpp
  PUBLIC_DEPS accelcal::core
  PRIVATE_DEPS fmt::fmt Threads::Threads)
target_include_directories(accelcal_serve PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/common)
if(ACCELCAL_WITH_HTTP)
  accelcal_backend(serve_http FOR serve ENTRY accelcal_serve_http_module
    SOURCES serve/http_server.cpp serve/connection_watch.cpp
    LIBS accelcal::live accelcal::analysis accelcal::campaign accelcal::history accelcal::report
         accelcal::store accelcal::calibration PkgConfig::HTTPLIB OpenSSL::Crypto fmt::fmt
         nlohmann_json::nlohmann_json Eigen3::Eigen Boost::headers Threads::Threads)
endif()

# accelcal::accelcal: every module, for a program that wants the whole library through the
# umbrella header accelcal/accelcal.hpp (installed and exported with the modules).
get_property(accelcal_all_modules GLOBAL PROPERTY ACCELCAL_MODULES)
add_library(accelcal_all INTERFACE)
add_library(accelcal::accelcal ALIAS accelcal_all)
target_link_libraries(accelcal_all INTERFACE ${accelcal_all_modules})
set_target_properties(accelcal_all PROPERTIES EXPORT_NAME accelcal)
