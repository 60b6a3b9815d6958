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
message(STATUS "out-of-tree plugin built against the installed SDK and listed by lwv")
