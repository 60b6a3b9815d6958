add_executable(cli_test cli_test.cpp)
target_link_libraries(cli_test PRIVATE lwv_test_support nlohmann_json::nlohmann_json)
add_dependencies(cli_test lwv fixture_good_tool fixture_no_entry)
gtest_discover_tests(cli_test PROPERTIES LABELS cli DISCOVERY_TIMEOUT 60)
