# libFuzzer targets for the header parsers, bundles (structure-aware: fuzz_bundle's mutator keeps
# the checksums valid) and sessions (configure with -DLWV_FUZZ=ON and clang++). Each is a CTest
# test that fuzzes for LWV_FUZZ_SECONDS from its seed corpus (corpus/NAME) and the regression
# inputs found earlier (regressions/NAME, kept by scripts/fuzz-long.sh); scripts/fuzz-long.sh runs
# each for an hour.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "LWV_FUZZ needs clang++ (libFuzzer)")
endif()
set(LWV_FUZZ_SECONDS 20 CACHE STRING "Seconds each fuzz test runs")
enable_testing()
foreach(target fuzz_raw_name fuzz_nrrd_header fuzz_bundle fuzz_session fuzz_volume_file fuzz_slice_geometry)
  add_executable(${target} ${target}.cpp)
  target_compile_options(${target} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_libraries(${target} PRIVATE lwv_kernel)
  string(REPLACE "fuzz_" "" corpus ${target})
  add_test(NAME ${target}
    COMMAND ${target} -max_total_time=${LWV_FUZZ_SECONDS} -timeout=5 -rss_limit_mb=2048
      -artifact_prefix=${CMAKE_CURRENT_BINARY_DIR}/${target}- ${CMAKE_CURRENT_BINARY_DIR}/corpus_${corpus}
      ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${corpus} ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${corpus})
  file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/corpus_${corpus})
  set_tests_properties(${target} PROPERTIES LABELS fuzz)
endforeach()
