# `cmake --install build/release --prefix P`: the CLI, the libraries, the public headers
# and a CMake package, so that `find_package(swarmbench)` and the one imported target
# swarmbench::swarmbench are all an out-of-tree optimizer or plugin needs
# (examples/custom-optimizer, docs/extending.md).
if(SWARMBENCH_FUZZ)
  return()
endif()
include(CMakePackageConfigHelpers)

# The umbrella target: every library, with the include path and the dependencies.
add_library(swarmbench_all INTERFACE)
set_target_properties(swarmbench_all PROPERTIES EXPORT_NAME swarmbench)
target_link_libraries(swarmbench_all INTERFACE swarmbench_core swarmbench_scenarios swarmbench_algorithms
                      swarmbench_experiments swarmbench_analysis)
add_library(swarmbench::swarmbench ALIAS swarmbench_all)

set(swarmbench_libraries swarmbench_core swarmbench_scenarios swarmbench_algorithms swarmbench_experiments
    swarmbench_analysis)
set(swarmbench_rpath "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
set_target_properties(swarmbench PROPERTIES INSTALL_RPATH "${swarmbench_rpath}")
set_target_properties(${swarmbench_libraries} PROPERTIES INSTALL_RPATH "$ORIGIN")
install(TARGETS swarmbench RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS ${swarmbench_libraries} swarmbench_all EXPORT swarmbenchTargets
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
# Headers keep their folders: #include "algorithms/plugin.hpp".
foreach(dir core scenarios algorithms experiments analysis)
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/${dir}/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/swarmbench/${dir}
          FILES_MATCHING PATTERN "*.hpp")
endforeach()
install(FILES ${PROJECT_BINARY_DIR}/generated/swarmbench/version.hpp
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/swarmbench/swarmbench)

set(swarmbench_cmake_dir ${CMAKE_INSTALL_LIBDIR}/cmake/swarmbench)
install(EXPORT swarmbenchTargets NAMESPACE swarmbench:: DESTINATION ${swarmbench_cmake_dir})
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/swarmbenchConfig.cmake.in
                              ${PROJECT_BINARY_DIR}/swarmbenchConfig.cmake INSTALL_DESTINATION ${swarmbench_cmake_dir}
                              PATH_VARS CMAKE_INSTALL_BINDIR)
# A plugin must be built against the same minor version (the ABI check refuses others).
write_basic_package_version_file(${PROJECT_BINARY_DIR}/swarmbenchConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/swarmbenchConfig.cmake ${PROJECT_BINARY_DIR}/swarmbenchConfigVersion.cmake
        DESTINATION ${swarmbench_cmake_dir})
