# Benchmarks (not tests): run by hand or by scripts/, never timed inside a test.
add_executable(lwv_render_bench render_bench.cpp)
target_link_libraries(lwv_render_bench PRIVATE lwv_kernel nlohmann_json::nlohmann_json lwv_warnings)
target_compile_definitions(lwv_render_bench PRIVATE LWV_BUILD_PLUGIN_DIR="${LWV_PLUGIN_OUTPUT_DIR}"
  LWV_SHARED_DATA_DIR="${LWV_SHARED_DATA_DIR}")

add_executable(lwv_gesture_bench gesture_bench.cpp)
target_link_libraries(lwv_gesture_bench PRIVATE lwv_kernel nlohmann_json::nlohmann_json lwv_warnings)
target_compile_definitions(lwv_gesture_bench PRIVATE LWV_BUILD_PLUGIN_DIR="${LWV_PLUGIN_OUTPUT_DIR}")
add_dependencies(lwv_gesture_bench lwv_gesture_pigtail lwv_gesture_drill_down lwv_gesture_roll_up lwv_gesture_arrow)
