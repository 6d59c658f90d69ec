accelcal_test(cli_accelcal SOURCES cli_test.cpp uncertainty_cli_test.cpp budget_cli_test.cpp analysis_cli_test.cpp station_cli_test.cpp bad_corpus_test.cpp report_cli_test.cpp run_command.cpp LIBS nlohmann_json::nlohmann_json PkgConfig::PQXX)
target_compile_definitions(cli_accelcal PRIVATE ACCELCAL_BINARY="$<TARGET_FILE:accelcal>")
add_dependencies(cli_accelcal accelcal)
