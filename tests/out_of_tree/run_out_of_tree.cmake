# cmake -DLWV_BUILD_DIR=... -DPLUGIN_SOURCE_DIR=... -DWORK_DIR=... -DGENERATOR=... -DCXX=... -P run_out_of_tree.cmake
function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "failed (${rc}): ${ARGN}\n${out}\n${err}")
  endif()
  set(last_output "${out}" PARENT_SCOPE)
endfunction()

file(REMOVE_RECURSE ${WORK_DIR})
set(prefix ${WORK_DIR}/prefix)
set(build ${WORK_DIR}/build)

# 1. Install the SDK (and lwv) into a fresh prefix.
run(${CMAKE_COMMAND} --install ${LWV_BUILD_DIR} --prefix ${prefix})
if(NOT EXISTS ${prefix}/include/lwv/plugin.hpp OR NOT EXISTS ${prefix}/lib/cmake/lwv/lwvConfig.cmake)
  message(FATAL_ERROR "the install lacks the SDK headers or the CMake package")
endif()

# 2. Build the plugin against the installed package only (no source tree on the include path).
run(${CMAKE_COMMAND} -S ${PLUGIN_SOURCE_DIR} -B ${build} -G ${GENERATOR} -DCMAKE_CXX_COMPILER=${CXX}
    -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_BUILD_TYPE=Release)
run(${CMAKE_COMMAND} --build ${build})

# 3. The unchanged, installed lwv lists it.
set(ENV{LWV_PLUGIN_PATH} ${build})
run(${prefix}/bin/lwv plugins --json)
string(JSON count LENGTH "${last_output}" plugins)
set(found FALSE)
math(EXPR last "${count} - 1")
foreach(i RANGE ${last})
  string(JSON name GET "${last_output}" plugins ${i} name)
  string(JSON status GET "${last_output}" plugins ${i} status)
  string(JSON kind GET "${last_output}" plugins ${i} kind)
  if(name STREQUAL "straight-line")
    if(NOT status STREQUAL "ok" OR NOT kind STREQUAL "gesture")
      message(FATAL_ERROR "straight-line listed with status ${status}, kind ${kind}:\n${last_output}")
    endif()
    set(found TRUE)
  endif()
endforeach()
if(NOT found)
  message(FATAL_ERROR "lwv plugins --json does not list the out-of-tree plugin:\n${last_output}")
endif()

# 4. The installed plugin folder works too: install the plugin into the prefix, unset the path.
run(${CMAKE_COMMAND} --install ${build} --prefix ${prefix})
unset(ENV{LWV_PLUGIN_PATH})
run(${prefix}/bin/lwv plugins --json)
string(FIND "${last_output}" "\"name\":\"straight-line\"" at)
if(at EQUAL -1)
  message(FATAL_ERROR "the plugin installed into the prefix is not found:\n${last_output}")
endif()
# 5. The tutorial's tool (docs/writing-a-tool-plugin.md): built out of tree, used by the unchanged
#    lwv in a scripted session, and it changes the tables.
set(tool_build ${WORK_DIR}/tool-build)
run(${CMAKE_COMMAND} -S ${TOOL_SOURCE_DIR} -B ${tool_build} -G ${GENERATOR} -DCMAKE_CXX_COMPILER=${CXX}
    -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_BUILD_TYPE=Release)
run(${CMAKE_COMMAND} --build ${tool_build})
set(ENV{LWV_PLUGIN_PATH} ${tool_build})
run(${prefix}/bin/lwv preprocess ${SAMPLE} --branches 16 -o ${WORK_DIR}/tooth.lwv)
file(WRITE ${WORK_DIR}/session.json
  "{\"version\":1,\"operations\":[{\"tool\":\"desaturate\",\"strength\":1.0,\"points\":[[330,300],[350,310],[370,320],[390,330],[410,335]]}]}")
file(WRITE ${WORK_DIR}/empty.json "{\"version\":1,\"operations\":[]}")
run(${prefix}/bin/lwv apply ${WORK_DIR}/tooth.lwv --session ${WORK_DIR}/session.json -o ${WORK_DIR}/edited.png
    --azimuth 30 --elevation 20 --dump-tf ${WORK_DIR}/edited.json)
run(${prefix}/bin/lwv apply ${WORK_DIR}/tooth.lwv --session ${WORK_DIR}/empty.json -o ${WORK_DIR}/plain.png
    --azimuth 30 --elevation 20 --dump-tf ${WORK_DIR}/plain.json)
file(READ ${WORK_DIR}/edited.json edited)
file(READ ${WORK_DIR}/plain.json plain)
if(edited STREQUAL plain)
  message(FATAL_ERROR "the out-of-tree desaturate tool changed nothing")
endif()
message(STATUS "out-of-tree plugins built against the installed SDK, listed and used by lwv")
