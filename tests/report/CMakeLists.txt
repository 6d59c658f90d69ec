# The report in a real browser: headless Chromium (Debian's chromium). The PNG and PDF are kept
# in the build tree (the test log prints their paths) for whoever reads the CI run.
add_test(NAME ReportInChromium.SeedReport
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/seed_report_test.sh $<TARGET_FILE:accelcal>
                 ${CMAKE_CURRENT_BINARY_DIR}/artifacts)
set_tests_properties(ReportInChromium.SeedReport PROPERTIES TIMEOUT 300)
