# lwv_add_plugin(<target> SOURCES <file>... [LIBRARIES <lib>...] [OUTPUT_DIRECTORY <dir>])
#
# Builds one plugin library <target>.so (no "lib" prefix) against lwv::sdk only, with hidden
# symbols except the plugin entry, and installs it into the plugin folder lwv searches
# (lib/lwv/plugins under the install prefix). In lwv's own tree the library lands in the build
# tree's plugin folder, where the lwv executable finds it.
function(lwv_add_plugin target)
  cmake_parse_arguments(ARG "" "OUTPUT_DIRECTORY" "SOURCES;LIBRARIES" ${ARGN})
  if(NOT ARG_SOURCES)
    message(FATAL_ERROR "lwv_add_plugin(${target}): SOURCES is required")
  endif()
  add_library(${target} MODULE ${ARG_SOURCES})
  if(TARGET lwv_sdk)
    target_link_libraries(${target} PRIVATE lwv_sdk)
  else()
    target_link_libraries(${target} PRIVATE lwv::sdk)
  endif()
  if(TARGET lwv_warnings)
    target_link_libraries(${target} PRIVATE lwv_warnings)
  endif()
  target_link_libraries(${target} PRIVATE ${ARG_LIBRARIES})
  set_target_properties(${target} PROPERTIES PREFIX "" CXX_VISIBILITY_PRESET hidden
    VISIBILITY_INLINES_HIDDEN ON)
  if(ARG_OUTPUT_DIRECTORY)
    set_target_properties(${target} PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${ARG_OUTPUT_DIRECTORY})
  elseif(DEFINED LWV_PLUGIN_OUTPUT_DIR)
    set_target_properties(${target} PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${LWV_PLUGIN_OUTPUT_DIR})
  endif()
  if(DEFINED LWV_PLUGIN_INSTALL_DIR)
    install(TARGETS ${target} LIBRARY DESTINATION ${LWV_PLUGIN_INSTALL_DIR})
  elseif(DEFINED LWV_PLUGIN_DIR)
    install(TARGETS ${target} LIBRARY DESTINATION ${LWV_PLUGIN_DIR})
  endif()
endfunction()
