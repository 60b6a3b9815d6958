# The complete example of docs/writing-a-tool-plugin.md, built by the test suite against the
# installed SDK only.
cmake_minimum_required(VERSION 3.25)
project(desaturate_tool LANGUAGES CXX)
find_package(lwv 0.1 REQUIRED)
lwv_add_plugin(desaturate SOURCES desaturate.cpp)
