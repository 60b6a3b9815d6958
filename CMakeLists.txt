cmake_minimum_required(VERSION 3.25)
project(lwv VERSION 0.1.0 DESCRIPTION "Local WYSIWYG volume visualization" LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(LWV_BUILD_TESTS "Build the test suites" ON)
option(LWV_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(LWV_FUZZ "Build only the libFuzzer targets (needs clang)" OFF)
option(LWV_WERROR "Treat warnings as errors" OFF)
option(LWV_CUDA "Build the CUDA renderer when nvcc is found" ON)

include(GNUInstallDirs)
list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake ${CMAKE_CURRENT_SOURCE_DIR}/sdk/cmake)
include(LwvWarnings)

# One layout for the build tree and the install prefix: executables in bin/, plugins in
# lib/lwv/plugins/. The kernel finds plugins relative to the executable in both.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(LWV_PLUGIN_INSTALL_DIR ${CMAKE_INSTALL_LIBDIR}/lwv/plugins)
set(LWV_PLUGIN_OUTPUT_DIR ${CMAKE_BINARY_DIR}/lib/lwv/plugins)

if(LWV_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Boost 1.74 REQUIRED)
find_package(spdlog REQUIRED)
find_package(ZLIB REQUIRED)
find_package(Threads REQUIRED)

add_subdirectory(sdk)

if(LWV_FUZZ)
  # Coverage instrumentation for everything the fuzzers reach, not just their own files.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined)
  add_link_options(-fsanitize=address,undefined)
  find_package(nlohmann_json REQUIRED)
  add_subdirectory(kernel)
  enable_testing()
  add_subdirectory(tests/fuzz)
  return()
endif()


find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)
add_subdirectory(kernel)
add_subdirectory(plugins)
add_subdirectory(apps)

if(LWV_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
