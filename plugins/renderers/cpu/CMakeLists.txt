# The CPU reference renderer: the renderer users trust, against which every speed knob is measured.
find_package(Threads REQUIRED)
lwv_add_plugin(lwv_renderer_cpu
  SOURCES plugin.cpp cpu_renderer.cpp packed_voxels.cpp cell_maxima.cpp voxel_layout.cpp
  LIBRARIES Threads::Threads lwv_renderer_common)
target_include_directories(lwv_renderer_cpu PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
# sqrt without the errno branch: nothing here reads errno.
target_compile_options(lwv_renderer_cpu PRIVATE -fno-math-errno)
