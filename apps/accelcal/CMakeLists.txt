add_library(accelcal_cli STATIC
  cmd_fit.cpp
  cmd_fit_run.cpp
  cmd_demo.cpp
  cmd_uncertainty.cpp
  cmd_budget.cpp
  cmd_curvefit.cpp
  cmd_tempco.cpp
  cmd_allan.cpp
  cmd_run.cpp
  cmd_run_void.cpp
  cmd_sim_server.cpp
  cmd_db.cpp
  cmd_db_import.cpp
  cmd_report.cpp
  cmd_certificate.cpp
  cmd_certificate_issue.cpp
  cmd_history.cpp
  cmd_serve.cpp
  cmd_design.cpp
  cmd_dcc.cpp
  cmd_user.cpp
  cmd_audit.cpp
  options.cpp)
target_include_directories(accelcal_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(accelcal_cli PUBLIC
  accelcal::core accelcal::model accelcal::fit accelcal::uncertainty accelcal::stats accelcal::io
  accelcal::units accelcal::calibration accelcal::station accelcal::simulator accelcal::store accelcal::report accelcal::analysis accelcal::campaign accelcal::seed accelcal::spreadsheet accelcal::certificate
  accelcal::history accelcal::serve accelcal::design accelcal::access
  CLI11::CLI11 fmt::fmt nlohmann_json::nlohmann_json)
accelcal_warnings(accelcal_cli)
target_compile_definitions(accelcal_cli PRIVATE
  ACCELCAL_VERSION="${PROJECT_VERSION}")

# Two programs of one command line (decision 0027). accelcal links no optional back end, so
# that the commands most runs are made of start without loading their libraries; a command
# line that needs one (dispatch.cpp) is run by accelcal-full, which links every back end this
# build has, beside accelcal in the build tree and in LIBEXECDIR/accelcal when installed.
include(GNUInstallDirs)
add_executable(accelcal main.cpp dispatch.cpp)
target_compile_definitions(accelcal PRIVATE ACCELCAL_VERSION="${PROJECT_VERSION}"
                                            ACCELCAL_FRONT=1
                                            ACCELCAL_INSTALL_LIBEXECDIR="${CMAKE_INSTALL_LIBEXECDIR}")
get_property(accelcal_backends GLOBAL PROPERTY ACCELCAL_BACKENDS)
add_executable(accelcal_full main.cpp)
set_target_properties(accelcal_full PROPERTIES OUTPUT_NAME accelcal-full)
target_compile_definitions(accelcal_full PRIVATE ACCELCAL_VERSION="${PROJECT_VERSION}")
target_link_libraries(accelcal_full PRIVATE accelcal_cli ${accelcal_backends})
accelcal_warnings(accelcal_full)
add_dependencies(accelcal accelcal_full)
# The program finds its instrument catalogue beside itself (catalogue/, in the build tree) or in
# ../share/accelcal/catalogue (installed); no path of the source tree is compiled in.
add_custom_target(accelcal_catalogue
  COMMAND ${CMAKE_COMMAND} -E copy_directory ${PROJECT_SOURCE_DIR}/catalogue
          ${CMAKE_CURRENT_BINARY_DIR}/catalogue
  COMMENT "Catalogue beside the program")
add_dependencies(accelcal accelcal_catalogue)
target_link_libraries(accelcal PRIVATE accelcal_cli)
accelcal_warnings(accelcal)
