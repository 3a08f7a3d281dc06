# What `cmake --install` puts where, and the Debian package CPack makes of it
# (docs/library.md). Modules install their own libraries and public headers
# (parkstack_module in cmake/project_warnings.cmake); this file adds the
# package config, the binary, the data and the packaging.
include(CMakePackageConfigHelpers)

set(PARKSTACK_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/parkstack)
set(PARKSTACK_INSTALL_DATADIR ${CMAKE_INSTALL_DATADIR}/parkstack)

install(TARGETS parkstack RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(EXPORT parkstackTargets NAMESPACE parkstack:: DESTINATION ${PARKSTACK_INSTALL_CMAKEDIR})
configure_package_config_file(cmake/parkstackConfig.cmake.in ${PROJECT_BINARY_DIR}/parkstackConfig.cmake
  INSTALL_DESTINATION ${PARKSTACK_INSTALL_CMAKEDIR} PATH_VARS PARKSTACK_INSTALL_DATADIR)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/parkstackConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/parkstackConfig.cmake ${PROJECT_BINARY_DIR}/parkstackConfigVersion.cmake
        DESTINATION ${PARKSTACK_INSTALL_CMAKEDIR})

# Data: the shipped scenarios with their format's schema, the experiment
# schema, and the bench report's script (the binary looks for it here).
install(DIRECTORY scenarios/ DESTINATION ${PARKSTACK_INSTALL_DATADIR}/scenarios)
install(FILES runner/experiment.schema.json DESTINATION ${PARKSTACK_INSTALL_DATADIR})
install(FILES bench/report.py render/plots/trace_plots.py DESTINATION ${PARKSTACK_INSTALL_DATADIR})

# The Debian package: run-time libraries found by dpkg-shlibdeps from the
# binaries; what the binary runs and what a consumer of the headers needs, by hand.
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME parkstack)
set(CPACK_PACKAGE_VENDOR "parkstack")
set(CPACK_PACKAGE_CONTACT "parkstack developers <parkstack@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "Parking path planning (Accelerated RRT*) executed in closed loop in Box2D")
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS_PRIVATE_DIRS ${PROJECT_BINARY_DIR})
set(CPACK_DEBIAN_PACKAGE_GENERATE_SHLIBS ON)
# libeigen3-dev: the public headers use Eigen; ffmpeg: `run --video`;
# fonts-dejavu-core: the renderer's font; python3-matplotlib: `bench report`.
set(CPACK_DEBIAN_PACKAGE_DEPENDS "libeigen3-dev (>= 3.4), ffmpeg, fonts-dejavu-core, python3-matplotlib")
if(PARKSTACK_PYTHON)
  string(APPEND CPACK_DEBIAN_PACKAGE_DEPENDS ", python3 (>= 3.11), python3 (<< 3.12), python3-numpy")
endif()
include(CPack)
