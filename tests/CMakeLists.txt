include(GoogleTest)

# accelcal_test(NAME SOURCES... LIBS...): one GoogleTest executable, its tests registered in CTest.
function(accelcal_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_FUNCTION_LIST_DIR}/common)
  target_compile_definitions(${name} PRIVATE
    ACCELCAL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  accelcal_warnings(${name})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 30)
endfunction()

add_subdirectory(unit)
add_subdirectory(reference)
add_subdirectory(cli)
add_subdirectory(report)

add_test(NAME references_check COMMAND ${PROJECT_SOURCE_DIR}/scripts/check-references
         ${PROJECT_SOURCE_DIR})
# The commit-msg hook that `make` installs: subjects of at most 72 characters.
add_test(NAME commit_msg_hook COMMAND sh ${PROJECT_SOURCE_DIR}/tests/tools/commit_msg_test.sh
         ${PROJECT_SOURCE_DIR})
add_test(NAME decisions_index COMMAND sh ${PROJECT_SOURCE_DIR}/tests/tools/decisions_index_test.sh
         ${PROJECT_SOURCE_DIR})
add_test(NAME format_check COMMAND ${PROJECT_SOURCE_DIR}/scripts/check-format
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})

# The installed library linked by a program of its own (examples/find-package).
add_test(NAME example_find_package
         COMMAND ${PROJECT_SOURCE_DIR}/scripts/check-example ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR})
set_tests_properties(example_find_package PROPERTIES TIMEOUT 300)

# The Debian package (issue 24): built, described, unpacked into a scratch root, its program run
# and the find_package example built against it. A sanitizer build's program needs the
# sanitizers' runtime, which no package provides: Release builds only.
if(NOT CMAKE_CXX_FLAGS MATCHES "sanitize")
  add_test(NAME package_install
           COMMAND ${PROJECT_SOURCE_DIR}/scripts/check-package ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR})
  set_tests_properties(package_install PROPERTIES TIMEOUT 600)
endif()

# The web view against a campaign as it runs: sim-server, run and serve as three processes, the
# pages in headless Chromium (issue 20).
add_test(NAME ServeInChromium.LiveCampaign
         COMMAND python3 ${PROJECT_SOURCE_DIR}/tests/serve/serve_test.py
                 --accelcal $<TARGET_FILE:accelcal> --source ${PROJECT_SOURCE_DIR}
                 --work ${CMAKE_CURRENT_BINARY_DIR}/serve-artifacts)
set_tests_properties(ServeInChromium.LiveCampaign PROPERTIES TIMEOUT 480)
