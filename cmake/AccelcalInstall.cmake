# Installing accelcal: the program, its catalogue, and the library (every module, its public
# headers and a CMake package) so that another C++ program links it with
#   find_package(accelcal REQUIRED)
#   target_link_libraries(app PRIVATE accelcal::analysis)
# (examples/find-package is such a program; `make test` installs into a scratch prefix and builds
# it there).
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

get_property(ACCELCAL_MODULE_TARGETS GLOBAL PROPERTY ACCELCAL_MODULES)
install(TARGETS ${ACCELCAL_MODULE_TARGETS} EXPORT accelcalTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/include/accelcal DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS accelcal RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# The PostgreSQL back end, loaded by the program from PREFIX/LIBDIR/accelcal (decision 0017).
install(TARGETS accelcal_store_postgresql LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/accelcal)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/catalogue/
        DESTINATION ${CMAKE_INSTALL_DATADIR}/accelcal/catalogue)
install(EXPORT accelcalTargets NAMESPACE accelcal::
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/accelcal)
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/accelcalConfig.cmake.in
                              ${PROJECT_BINARY_DIR}/accelcalConfig.cmake
                              INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/accelcal)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/accelcalConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/accelcalConfig.cmake
              ${PROJECT_BINARY_DIR}/accelcalConfigVersion.cmake
              ${PROJECT_SOURCE_DIR}/cmake/FindUDUNITS2.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/accelcal)
