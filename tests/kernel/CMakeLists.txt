# The kernel's unit tests, one folder per layer (kernel/layers.txt): a test sits with the layer
# whose code it tests and links the kernel as the apps do.
function(lwv_unit_test name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE lwv_test_support ${ARGN})
  gtest_discover_tests(${name} PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)
endfunction()

add_subdirectory(core)
add_subdirectory(topology)
add_subdirectory(features)
add_subdirectory(bundle)
add_subdirectory(render)
add_subdirectory(editing)
