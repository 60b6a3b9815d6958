# lwv_warnings: the project's warning set, applied to every target the project builds.
add_library(lwv_warnings INTERFACE)
# C++ only: nvcc takes other flags (CUDA sources get theirs in their plugin).
target_compile_options(lwv_warnings INTERFACE $<$<COMPILE_LANGUAGE:CXX>:-Wall -Wextra -Wpedantic
  $<$<BOOL:${LWV_WERROR}>:-Werror>>)
