# The report in a real browser: headless Chromium (Debian's chromium). The PNG and PDF are kept
# in the build tree (the test log prints their paths) for whoever reads the CI run.
add_test(NAME ReportInChromium.SeedReport
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/seed_report_test.sh $<TARGET_FILE:accelcal>
                 ${CMAKE_CURRENT_BINARY_DIR}/artifacts)
set_tests_properties(ReportInChromium.SeedReport PROPERTIES TIMEOUT 300)

# A temperature campaign's report: its temperature section in Chromium (issue 19).
add_test(NAME ReportInChromium.TemperatureCampaign
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/temperature_report_test.sh $<TARGET_FILE:accelcal>
                 ${CMAKE_CURRENT_BINARY_DIR}/artifacts-temperature ${PROJECT_SOURCE_DIR})
set_tests_properties(ReportInChromium.TemperatureCampaign PROPERTIES TIMEOUT 300)
