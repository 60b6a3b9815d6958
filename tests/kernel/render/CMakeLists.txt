# render: the plugin host (against the fixture plugins), the renderer session (against the slow
# renderer, which logs its calls), cameras, lit-sphere styles.
lwv_unit_test(plugin_host_test)
add_dependencies(plugin_host_test fixture_good_tool fixture_no_entry)
lwv_unit_test(camera_test)
lwv_unit_test(lit_sphere_test)
target_link_libraries(lit_sphere_test PRIVATE nlohmann_json::nlohmann_json)
lwv_unit_test(renderer_session_test)
target_compile_definitions(renderer_session_test PRIVATE
  LWV_SLOW_RENDERER_DIR="${PROJECT_BINARY_DIR}/tests/fixtures/plugins/slow")
add_dependencies(renderer_session_test fixture_slow_renderer)
