add_library(accelcal_cli STATIC
  static_test_output.cpp
  cmd_fit.cpp
  gravity_options.cpp
  cmd_demo.cpp
  cmd_uncertainty.cpp
  cmd_budget.cpp
  cmd_curvefit.cpp
  cmd_tempco.cpp
  cmd_allan.cpp
  cmd_run.cpp
  cmd_sim_server.cpp
  cmd_db.cpp
  cmd_report.cpp
  cmd_certificate.cpp
  cmd_history.cpp
  cmd_serve.cpp
  cmd_design.cpp
  cmd_dcc.cpp
  data_file_options.cpp
  quantity_option.cpp
  table_output.cpp)
target_include_directories(accelcal_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(accelcal_cli PUBLIC
  accelcal::core accelcal::model accelcal::fit accelcal::uncertainty accelcal::stats accelcal::io
  accelcal::units accelcal::calibration accelcal::station accelcal::simulator accelcal::store accelcal::report accelcal::analysis accelcal::campaign accelcal::seed accelcal::spreadsheet accelcal::certificate
  accelcal::history accelcal::serve accelcal::design
  CLI11::CLI11 fmt::fmt nlohmann_json::nlohmann_json)
accelcal_warnings(accelcal_cli)
target_compile_definitions(accelcal_cli PRIVATE
  ACCELCAL_VERSION="${PROJECT_VERSION}")

add_executable(accelcal main.cpp huge_page_heap.cpp)
# The program finds its instrument catalogue beside itself (catalogue/, in the build tree) or in
# ../share/accelcal/catalogue (installed); no path of the source tree is compiled in.
add_custom_target(accelcal_catalogue
  COMMAND ${CMAKE_COMMAND} -E copy_directory ${PROJECT_SOURCE_DIR}/catalogue
          ${CMAKE_CURRENT_BINARY_DIR}/catalogue
  COMMENT "Catalogue beside the program")
add_dependencies(accelcal accelcal_catalogue)
target_link_libraries(accelcal PRIVATE accelcal_cli)
target_compile_definitions(accelcal PRIVATE ACCELCAL_VERSION="${PROJECT_VERSION}")
accelcal_warnings(accelcal)
