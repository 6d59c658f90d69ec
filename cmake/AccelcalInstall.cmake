# Installing accelcal: the program, its catalogue, and the library (every module, its public
# headers and a CMake package) so that another C++ program links it with
#   find_package(accelcal REQUIRED)
#   target_link_libraries(app PRIVATE accelcal::analysis)
# (examples/find-package is such a program; `make test` installs into a scratch prefix and builds
# it there).
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

get_property(ACCELCAL_MODULE_TARGETS GLOBAL PROPERTY ACCELCAL_MODULES)
install(TARGETS ${ACCELCAL_MODULE_TARGETS} accelcal_all EXPORT accelcalTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/include/accelcal DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS accelcal RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# The program with every back end, which accelcal runs for the command lines that need one
# (decision 0027).
install(TARGETS accelcal_full RUNTIME DESTINATION ${CMAKE_INSTALL_LIBEXECDIR}/accelcal)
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
# The examples and the project's own documents, where Debian keeps a package's.
install(DIRECTORY ${PROJECT_SOURCE_DIR}/examples/ DESTINATION ${CMAKE_INSTALL_DOCDIR}/examples)
install(FILES ${PROJECT_SOURCE_DIR}/README.md ${PROJECT_SOURCE_DIR}/CHANGELOG.md
              ${PROJECT_SOURCE_DIR}/CITATION.cff DESTINATION ${CMAKE_INSTALL_DOCDIR})
install(FILES ${PROJECT_SOURCE_DIR}/LICENSE DESTINATION ${CMAKE_INSTALL_DOCDIR} RENAME copyright)

# `make package`: a Debian package of all of the above under /usr (CPack, decision 0019). Its
# Depends are the runtime libraries the two programs link, found by
# dpkg-shlibdeps; building against the installed library needs the -dev packages of its
# public dependencies too, which it recommends.
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME accelcal)
set(CPACK_PACKAGE_VENDOR "accelcal contributors")
set(CPACK_PACKAGE_CONTACT "accelcal contributors")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "${PROJECT_DESCRIPTION}")
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_RESOURCE_FILE_LICENSE ${PROJECT_SOURCE_DIR}/LICENSE)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS
    "cmake, g++, libeigen3-dev, nlohmann-json3-dev, libfmt-dev, libtomlplusplus-dev, libudunits2-dev, libsqlite3-dev, libssl-dev, libboost-dev, libxml2-dev")
set(CPACK_DEBIAN_PACKAGE_DESCRIPTION
    "Calibration of precision accelerometers in the Earth's gravity field\n The accelcal program and C++ library: tumble fits with covariance, GUM and Monte\n Carlo uncertainty from the instruments' specifications, the test station's\n sequencer and run database, reports, certificates and test design.")
include(CPack)
