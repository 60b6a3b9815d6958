# The SDK's promise, checked end to end: install lwv into a temp prefix, build a plugin out of
# tree with find_package(lwv) + lwv_add_plugin against that install alone, and see the unchanged
# `lwv plugins --json` list it through LWV_PLUGIN_PATH.
add_test(NAME out_of_tree_plugin
  COMMAND ${CMAKE_COMMAND}
    -DLWV_BUILD_DIR=${PROJECT_BINARY_DIR}
    -DPLUGIN_SOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/gesture
    -DTOOL_SOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/desaturate
    -DSAMPLE=${PROJECT_SOURCE_DIR}/data/tooth_103x94x161_uint8.raw.gz
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/work
    -DGENERATOR=${CMAKE_GENERATOR}
    -DCXX=${CMAKE_CXX_COMPILER}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/run_out_of_tree.cmake)
set_tests_properties(out_of_tree_plugin PROPERTIES LABELS "e2e;sdk" TIMEOUT 600 FIXTURES_SETUP out_of_tree_tool)

add_test(NAME sdk_headers_need_only_the_standard_library
  COMMAND ${CMAKE_COMMAND} -DSDK_INCLUDE_DIR=${PROJECT_SOURCE_DIR}/sdk/include
    -P ${CMAKE_CURRENT_SOURCE_DIR}/check_sdk_includes.cmake)
set_tests_properties(sdk_headers_need_only_the_standard_library PROPERTIES LABELS "unit;sdk")
