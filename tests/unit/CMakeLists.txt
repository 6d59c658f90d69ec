accelcal_test(unit_core SOURCES core_test.cpp gravity_test.cpp rounding_test.cpp text_test.cpp
  LIBS accelcal::core)
accelcal_test(unit_model SOURCES model_test.cpp LIBS accelcal::model)
accelcal_test(unit_fit SOURCES four_point_test.cpp n_position_test.cpp temperature_test.cpp
  LIBS accelcal::fit)
accelcal_test(unit_stats SOURCES summary_test.cpp allan_test.cpp allan_edf_test.cpp LIBS accelcal::stats)
accelcal_test(unit_io SOURCES csv_test.cpp tumble_data_test.cpp table_test.cpp
  LIBS accelcal::io accelcal::spreadsheet_xlsx)
accelcal_test(unit_uncertainty
  SOURCES dual_test.cpp expression_test.cpp coverage_test.cpp propagation_test.cpp
          model_file_test.cpp model_units_test.cpp monte_carlo_test.cpp dof_test.cpp
  LIBS accelcal::uncertainty accelcal::units)
accelcal_test(unit_calibration SOURCES calibration_test.cpp LIBS accelcal::calibration accelcal::fit accelcal::seed)
accelcal_test(unit_robustness SOURCES robustness_test.cpp LIBS accelcal::uncertainty accelcal::io accelcal::station)
accelcal_test(unit_instruments SOURCES scpi_test.cpp serial_test.cpp LIBS accelcal::instruments)
accelcal_test(unit_sim_server SOURCES sim_server_test.cpp LIBS accelcal::instruments accelcal::simulator)
accelcal_test(unit_store SOURCES store_test.cpp store_location_test.cpp LIBS accelcal::store_postgresql SQLite::SQLite3 PkgConfig::PQXX)
accelcal_test(unit_access SOURCES access_test.cpp LIBS accelcal::access)
accelcal_test(unit_report SOURCES report_test.cpp LIBS accelcal::report)
accelcal_test(unit_station SOURCES station_file_test.cpp campaign_test.cpp LIBS accelcal::station accelcal::simulator)
accelcal_test(unit_history SOURCES history_test.cpp LIBS accelcal::history)
accelcal_test(unit_certificate SOURCES lab_profile_test.cpp certificate_parts_test.cpp certificate_dcc_test.cpp
              LIBS accelcal::certificate_dcc)
accelcal_test(unit_analysis SOURCES analysis_test.cpp analysis_io_test.cpp turn_on_test.cpp
              static_tests_test.cpp LIBS accelcal::analysis accelcal::campaign accelcal::seed
              accelcal::station accelcal::simulator)
# The Monte Carlo kernels (batch_eval, batch_math, sampler) are the module's private headers.
target_include_directories(unit_uncertainty PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_include_directories(unit_stats PRIVATE ${PROJECT_SOURCE_DIR}/src)  # the Allan sums' header
accelcal_test(unit_live SOURCES live_test.cpp serve_signals_test.cpp
              LIBS accelcal::live accelcal::serve_http)
accelcal_test(unit_design SOURCES design_test.cpp
              LIBS accelcal::design accelcal::simulator accelcal::uncertainty)
# The umbrella header and target (issue 46): every public header, every module.
accelcal_test(unit_umbrella SOURCES umbrella_test.cpp apps_layout_test.cpp LIBS accelcal::accelcal)
# The modules without their back ends (decision 0027): what a program that links none says.
accelcal_test(unit_backend_absent SOURCES backend_absent_test.cpp
              LIBS accelcal::store accelcal::spreadsheet accelcal::certificate accelcal::serve)
