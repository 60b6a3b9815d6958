# GoogleTest suites through CTest. One label per suite (gtest_discover_tests in CMake 3.25 keeps
# only the first of a list): unit, renderer, gpu (needs an NVIDIA GPU), editing, gestures, cli,
# studio (Qt widgets, offscreen), sdk (installs and builds out of tree), bench, fuzz.
find_package(GTest REQUIRED)
include(GoogleTest)

# Real volumes shipped beside the checkout (../shared/data); tests skip with a reason without it.
get_filename_component(LWV_SHARED_DATA_DIR ${PROJECT_SOURCE_DIR}/../shared/data ABSOLUTE)

add_library(lwv_test_support INTERFACE)
target_include_directories(lwv_test_support INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/support)
target_compile_definitions(lwv_test_support INTERFACE
  LWV_SHARED_DATA_DIR="${LWV_SHARED_DATA_DIR}"
  LWV_PROJECT_DATA_DIR="${PROJECT_SOURCE_DIR}/data"
  LWV_EXE="$<TARGET_FILE:lwv>"
  LWV_FIXTURE_PLUGIN_DIR="${CMAKE_CURRENT_BINARY_DIR}/fixtures/plugins/out")
target_link_libraries(lwv_test_support INTERFACE GTest::gtest GTest::gtest_main lwv_kernel lwv_warnings)

add_subdirectory(fixtures/plugins)
add_subdirectory(kernel)
add_subdirectory(renderers)
add_subdirectory(editing)
add_subdirectory(gestures)
add_subdirectory(cli)
add_subdirectory(formats)
add_subdirectory(out_of_tree)
add_subdirectory(bench)
add_subdirectory(studio)

# The kernel's layering (kernel/layers.txt): no include goes up a layer (docs/architecture.md).
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME kernel_layers COMMAND Python3::Interpreter ${PROJECT_SOURCE_DIR}/scripts/check-layers.py ${PROJECT_SOURCE_DIR}/kernel)
set_tests_properties(kernel_layers PROPERTIES LABELS unit)
