# lwv-studio, the Qt6 Widgets desktop editor: built when Qt6 is found (Debian: qt6-base-dev).
find_package(Qt6 6.2 QUIET COMPONENTS Widgets)
if(NOT Qt6_FOUND)
  message(STATUS "lwv-studio: Qt6 Widgets not found, the editor is not built (install qt6-base-dev)")
  return()
endif()

add_library(lwv_studio STATIC
  bench/latency_bench.cpp
  model/branch_histograms.cpp
  model/crosshair_picker.cpp
  model/feature_fields.cpp
  model/histogram2d_request.cpp
  model/latest_job_worker.cpp
  model/studio_document.cpp
  model/stroke_queue.cpp
  model/render_worker.cpp
  model/replay_task.cpp
  model/slice_geometry.cpp
  model/slice_state.cpp
  model/tf_control_points.cpp
  model/volume_loader.cpp
  ui/annotation_panel.cpp
  ui/branch_panel.cpp
  ui/gallery_dialog.cpp
  ui/histogram2d_panel.cpp
  ui/ghost_window.cpp
  ui/main_window.cpp
  ui/raw_volume_dialog.cpp
  ui/render_view.cpp
  ui/selection_outline.cpp
  ui/series_dialog.cpp
  ui/slice_view.cpp
  ui/style_panel.cpp
  ui/tf_editor.cpp
  ui/tool_palette.cpp
)
set_target_properties(lwv_studio PROPERTIES AUTOMOC ON)
target_include_directories(lwv_studio PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(lwv_studio PUBLIC lwv_kernel Qt6::Widgets PRIVATE nlohmann_json::nlohmann_json lwv_warnings)

add_executable(lwv-studio main.cpp)
target_link_libraries(lwv-studio PRIVATE lwv_studio lwv_huge_page_new lwv_warnings)
install(TARGETS lwv-studio RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
