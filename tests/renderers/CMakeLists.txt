# Renderer tests: the real plugins, loaded through the kernel's host, on analytic scenes.
add_executable(cpu_renderer_test cpu_renderer_test.cpp)
target_link_libraries(cpu_renderer_test PRIVATE lwv_test_support)
target_compile_definitions(cpu_renderer_test PRIVATE LWV_BUILD_PLUGIN_DIR="${LWV_PLUGIN_OUTPUT_DIR}")
add_dependencies(cpu_renderer_test lwv_renderer_cpu)
gtest_discover_tests(cpu_renderer_test PROPERTIES LABELS "unit;renderer" DISCOVERY_TIMEOUT 60)
