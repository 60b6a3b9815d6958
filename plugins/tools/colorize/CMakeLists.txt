lwv_add_plugin(lwv_tool_colorize SOURCES colorize.cpp)
