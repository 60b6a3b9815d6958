# The headless `lwv` command (../shared/CLI.md is its contract).
add_executable(lwv
  main.cpp
  commands/volume_options.cpp
  commands/plugins_command.cpp
  commands/info_command.cpp
  commands/preprocess_command.cpp
  commands/topology_command.cpp commands/bricks_command.cpp
  commands/bench_command.cpp
  commands/render_options.cpp
  commands/render_command.cpp
  commands/apply_command.cpp
  commands/bench_render.cpp
  commands/bench_inference.cpp
  commands/bench_split.cpp
  commands/bench_bundle.cpp
  commands/synthetic_volume.cpp
  commands/histogram2d_command.cpp
  commands/bench_susan.cpp
  commands/gallery_command.cpp
  commands/style_command.cpp
)
target_include_directories(lwv PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(lwv PRIVATE lwv_kernel lwv_huge_page_new CLI11::CLI11 nlohmann_json::nlohmann_json lwv_warnings)
install(TARGETS lwv RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
