# lwv_warnings: the project's warning set, applied to every target the project builds.
add_library(lwv_warnings INTERFACE)
target_compile_options(lwv_warnings INTERFACE -Wall -Wextra -Wpedantic
  $<$<BOOL:${LWV_WERROR}>:-Werror>)
