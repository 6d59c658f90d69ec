accelcal_test(cli_accelcal SOURCES cli_test.cpp uncertainty_cli_test.cpp budget_cli_test.cpp analysis_cli_test.cpp station_cli_test.cpp supply_cli_test.cpp static_tests_cli_test.cpp serve_cli_test.cpp bad_corpus_test.cpp report_cli_test.cpp files_cli_test.cpp docs_cli_test.cpp tables_cli_test.cpp certificate_cli_test.cpp dcc_cli_test.cpp gravity_cli_test.cpp history_cli_test.cpp implausible_cli_test.cpp unit_names_cli_test.cpp stored_records_cli_test.cpp record_fault_campaign_test.cpp design_cli_test.cpp version_cli_test.cpp backends_cli_test.cpp users_cli_test.cpp run_command.cpp LIBS nlohmann_json::nlohmann_json PkgConfig::PQXX accelcal::store_postgresql SQLite::SQLite3)
target_compile_definitions(cli_accelcal PRIVATE ACCELCAL_BINARY="$<TARGET_FILE:accelcal>"
                                               ACCELCAL_FULL_BINARY="$<TARGET_FILE:accelcal_full>")
add_dependencies(cli_accelcal accelcal)

# Faults injected between the sequencer and the instruments (tests/cli/line_proxy.py): what the
# station stores must be what the plan asked for.
accelcal_test(cli_station_faults SOURCES station_fault_test.cpp fault_campaign_test.cpp run_command.cpp LIBS nlohmann_json::nlohmann_json accelcal::store_postgresql PkgConfig::PQXX)
target_compile_definitions(cli_station_faults PRIVATE ACCELCAL_BINARY="$<TARGET_FILE:accelcal>"
                                               ACCELCAL_FULL_BINARY="$<TARGET_FILE:accelcal_full>")
add_dependencies(cli_station_faults accelcal)
