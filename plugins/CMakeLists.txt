# Every plugin is a folder with its own CMakeLists.txt calling lwv_add_plugin(): adding one needs
# no edit here or in the kernel.
# Shared host code of the renderer plugins comes first.
add_subdirectory(renderers/common)
foreach(kind renderers tools gestures)
  file(GLOB plugin_dirs LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/${kind}/*)
  foreach(dir ${plugin_dirs})
    if(EXISTS ${dir}/CMakeLists.txt AND NOT dir MATCHES "/renderers/common$")
      add_subdirectory(${dir})
    endif()
  endforeach()
endforeach()
