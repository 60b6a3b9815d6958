# editing: stroke resampling, splits, design galleries (with the CPU renderer).
lwv_unit_test(stroke_resample_test)
lwv_unit_test(split_test)
lwv_unit_test(gallery_test)
target_compile_definitions(gallery_test PRIVATE LWV_BUILD_PLUGIN_DIR="${LWV_PLUGIN_OUTPUT_DIR}")
add_dependencies(gallery_test lwv_renderer_cpu)
