# A third party's plugin project: nothing from lwv's source tree, only the installed package.
cmake_minimum_required(VERSION 3.25)
project(straight_line_gesture LANGUAGES CXX)
find_package(lwv 0.1 REQUIRED)
lwv_add_plugin(straight_line SOURCES straight_line.cpp)
