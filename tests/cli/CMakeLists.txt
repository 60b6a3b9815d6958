add_executable(cli_test cli_test.cpp hostile_test.cpp real_output_test.cpp)
if(LWV_SANITIZE)
  # Its tests that run lwv under an address-space limit skip themselves: ASan reserves terabytes
  # of shadow memory, which no such limit leaves room for.
  target_compile_definitions(cli_test PRIVATE LWV_SANITIZED=1)
endif()
target_link_libraries(cli_test PRIVATE lwv_test_support nlohmann_json::nlohmann_json)
add_dependencies(cli_test lwv fixture_good_tool fixture_no_entry lwv_renderer_cpu lwv_tool_colorize lwv_tool_magic_wand
                 lwv_gesture_arrow)
gtest_discover_tests(cli_test PROPERTIES LABELS cli DISCOVERY_TIMEOUT 60)

add_executable(regions_cli_test regions_cli_test.cpp)
target_link_libraries(regions_cli_test PRIVATE lwv_test_support nlohmann_json::nlohmann_json)
add_dependencies(regions_cli_test lwv lwv_tool_colorize lwv_renderer_cpu)
gtest_discover_tests(regions_cli_test PROPERTIES LABELS cli DISCOVERY_TIMEOUT 60)

# Every numeric option of every subcommand at its extremes (issue 21): about 900 runs of lwv, so
# a label of its own, which the sanitizer stage leaves out (the release stage runs it).
add_executable(option_extremes_test option_extremes_test.cpp)
target_link_libraries(option_extremes_test PRIVATE lwv_test_support)
add_dependencies(option_extremes_test lwv lwv_renderer_cpu)
gtest_discover_tests(option_extremes_test PROPERTIES LABELS extremes DISCOVERY_TIMEOUT 60)
