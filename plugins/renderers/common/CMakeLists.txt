# Host-side code the renderer plugins share (they see only sdk/ otherwise): the scene's sampled
# volume, the styled and opacity-corrected tables, and the brick occupancy grid.
add_library(lwv_renderer_common STATIC occupancy_grid.cpp)
target_include_directories(lwv_renderer_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
find_package(Threads REQUIRED)
target_link_libraries(lwv_renderer_common PUBLIC lwv_sdk Threads::Threads PRIVATE lwv_warnings)
set_target_properties(lwv_renderer_common PROPERTIES POSITION_INDEPENDENT_CODE ON CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON)
