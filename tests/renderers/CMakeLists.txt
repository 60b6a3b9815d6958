# Renderer tests: the real plugins, loaded through the kernel's host, on analytic scenes.
add_executable(cpu_renderer_test cpu_renderer_test.cpp)
target_link_libraries(cpu_renderer_test PRIVATE lwv_test_support)
target_compile_definitions(cpu_renderer_test PRIVATE LWV_BUILD_PLUGIN_DIR="${LWV_PLUGIN_OUTPUT_DIR}")
add_dependencies(cpu_renderer_test lwv_renderer_cpu)
gtest_discover_tests(cpu_renderer_test PROPERTIES LABELS renderer DISCOVERY_TIMEOUT 60)

# The CUDA renderer's tests: built with the plugin. GPU cases carry the label gpu (they skip with
# the plugin's reason where no device exists); the load-anywhere case runs everywhere.
if(TARGET lwv_renderer_cuda)
  add_executable(cuda_renderer_test cuda_renderer_test.cpp)
  target_link_libraries(cuda_renderer_test PRIVATE lwv_test_support)
  target_compile_definitions(cuda_renderer_test PRIVATE LWV_BUILD_PLUGIN_DIR="${LWV_PLUGIN_OUTPUT_DIR}")
  add_dependencies(cuda_renderer_test lwv_renderer_cuda lwv_renderer_cpu)
  gtest_discover_tests(cuda_renderer_test TEST_FILTER "*LoadsEverywhere*" PROPERTIES LABELS renderer DISCOVERY_TIMEOUT 60)
  gtest_discover_tests(cuda_renderer_test TEST_FILTER "-*LoadsEverywhere*" PROPERTIES LABELS gpu DISCOVERY_TIMEOUT 60)
endif()

# The sampling functions the CPU and CUDA renderers share, on known answers.
add_executable(march_test march_test.cpp)
target_link_libraries(march_test PRIVATE lwv_renderer_common GTest::gtest_main lwv_warnings)
gtest_discover_tests(march_test PROPERTIES LABELS "unit;renderer" DISCOVERY_TIMEOUT 60)
