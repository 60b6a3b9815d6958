# Widget tests of lwv-studio under QT_QPA_PLATFORM=offscreen: real plugins, real data, strokes
# driven through the view with QTest mouse events. Only when the studio is built (Qt6 found).
if(NOT TARGET lwv_studio)
  return()
endif()
find_package(Qt6 REQUIRED COMPONENTS Test)

add_executable(studio_test studio_test.cpp studio_workers_test.cpp studio_design_aids_test.cpp orientation_marker_test.cpp studio_slices_test.cpp studio_main.cpp)
target_link_libraries(studio_test PRIVATE lwv_studio Qt6::Test lwv_test_support nlohmann_json::nlohmann_json)
target_compile_definitions(studio_test PRIVATE LWV_BUILD_PLUGIN_DIR="${LWV_PLUGIN_OUTPUT_DIR}"
  LWV_SLOW_RENDERER_DIR="${PROJECT_BINARY_DIR}/tests/fixtures/plugins/slow"
  LWV_STUDIO_EXE="$<TARGET_FILE:lwv-studio>" LWV_DICOM_WRITER="${PROJECT_SOURCE_DIR}/tests/formats/write_dicom_series.py" LWV_OUT_OF_TREE_TOOL_DIR="${PROJECT_BINARY_DIR}/tests/out_of_tree/work/tool-build")
add_dependencies(studio_test lwv lwv-studio lwv_renderer_cpu fixture_slow_renderer lwv_tool_colorize lwv_tool_eraser lwv_tool_brightness
  lwv_tool_silhouette lwv_tool_magic_wand lwv_gesture_pigtail lwv_gesture_drill_down lwv_gesture_roll_up lwv_gesture_arrow)
# (gtest_discover_tests takes one value per property in CMake 3.25: one label, one variable.)
set(studio_env "QT_QPA_PLATFORM=offscreen")
gtest_discover_tests(studio_test TEST_FILTER "-*OutOfTree*"
  PROPERTIES LABELS studio ENVIRONMENT "${studio_env}" DISCOVERY_TIMEOUT 60)
# The tutorial's tool, built out of tree by the out_of_tree_plugin test, appears in the palette.
add_test(NAME StudioOutOfTree.ATutorialToolBuiltOutOfTreeAppearsInThePalette
  COMMAND studio_test --gtest_filter=*OutOfTree*)
set_tests_properties(StudioOutOfTree.ATutorialToolBuiltOutOfTreeAppearsInThePalette PROPERTIES
  LABELS "studio;sdk" ENVIRONMENT "${studio_env}" FIXTURES_REQUIRED out_of_tree_tool)
