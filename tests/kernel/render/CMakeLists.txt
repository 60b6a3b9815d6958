# render: the plugin host (against the fixture plugins), cameras, lit-sphere styles.
lwv_unit_test(plugin_host_test)
add_dependencies(plugin_host_test fixture_good_tool fixture_no_entry)
lwv_unit_test(camera_test)
lwv_unit_test(lit_sphere_test)
target_link_libraries(lit_sphere_test PRIVATE nlohmann_json::nlohmann_json)
