lwv_add_plugin(lwv_tool_eraser SOURCES eraser.cpp)
