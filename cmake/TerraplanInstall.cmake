# Install rules and the exported CMake package: find_package(terraplan) then link
# terraplan::terraplan.
include(CMakePackageConfigHelpers)
get_property(libs GLOBAL PROPERTY TERRAPLAN_LIBRARIES)
# terraplan_ompl is not exported: it holds this machine's absolute OMPL paths. The package
# config finds OMPL again where it is installed and makes terraplan::ompl from that.
install(TARGETS ${libs} terraplan EXPORT terraplanTargets
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
set(cfgdir ${CMAKE_INSTALL_LIBDIR}/cmake/terraplan)
install(EXPORT terraplanTargets NAMESPACE terraplan:: DESTINATION ${cfgdir})
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/terraplanConfig.cmake.in
  ${PROJECT_BINARY_DIR}/terraplanConfig.cmake INSTALL_DESTINATION ${cfgdir})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/terraplanConfigVersion.cmake
  COMPATIBILITY SameMajorVersion)
install(FILES ${PROJECT_BINARY_DIR}/terraplanConfig.cmake
              ${PROJECT_BINARY_DIR}/terraplanConfigVersion.cmake DESTINATION ${cfgdir})
