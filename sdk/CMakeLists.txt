# The SDK: headers only, plus the CMake package (find_package(lwv) + lwv_add_plugin) that lets
# a third party build a plugin out of tree against an installed lwv.
add_library(lwv_sdk INTERFACE)
add_library(lwv::sdk ALIAS lwv_sdk)
target_include_directories(lwv_sdk INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(lwv_sdk INTERFACE cxx_std_20)
target_link_libraries(lwv_sdk INTERFACE Threads::Threads)  # lwv/parallel.hpp
set_target_properties(lwv_sdk PROPERTIES EXPORT_NAME sdk)

include(lwvPlugin)

install(DIRECTORY include/lwv DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS lwv_sdk EXPORT lwvTargets)
set(LWV_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/lwv)
install(EXPORT lwvTargets NAMESPACE lwv:: DESTINATION ${LWV_CMAKE_DIR})

include(CMakePackageConfigHelpers)
configure_package_config_file(cmake/lwvConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/lwvConfig.cmake
  INSTALL_DESTINATION ${LWV_CMAKE_DIR} PATH_VARS LWV_PLUGIN_INSTALL_DIR)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/lwvConfigVersion.cmake
  COMPATIBILITY SameMajorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/lwvConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/lwvConfigVersion.cmake
  cmake/lwvPlugin.cmake DESTINATION ${LWV_CMAKE_DIR})
