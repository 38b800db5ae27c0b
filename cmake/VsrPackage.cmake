# Installable CMake package: find_package(vsrover) in a downstream project gives vsrover::<layer>
# targets and vsrover::vsrover (all layers).
include(CMakePackageConfigHelpers)

set(VSR_PACKAGE_CORE_ONLY ${VSR_CORE_ONLY})
install(EXPORT vsroverTargets NAMESPACE vsrover:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/vsrover)
configure_package_config_file(${CMAKE_CURRENT_LIST_DIR}/vsroverConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/vsroverConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/vsrover)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/vsroverConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/vsroverConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/vsroverConfigVersion.cmake
              ${CMAKE_CURRENT_LIST_DIR}/VsrDependencies.cmake
              ${CMAKE_CURRENT_LIST_DIR}/VsrWriteIfChanged.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/vsrover)
