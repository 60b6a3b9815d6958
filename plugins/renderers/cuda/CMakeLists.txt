# The CUDA renderer: built whenever nvcc is found (/usr/local/cuda on every machine of the
# project), for Hopper (sm_90) plus PTX. cudart is linked statically, so the plugin loads on a
# machine without a GPU or driver and reports itself unavailable with the reason.
if(NOT LWV_CUDA)
  message(STATUS "lwv: LWV_CUDA is off, the CUDA renderer is not built")
  return()
endif()
include(CheckLanguage)
if(NOT DEFINED CMAKE_CUDA_COMPILER AND EXISTS /usr/local/cuda/bin/nvcc)
  set(CMAKE_CUDA_COMPILER /usr/local/cuda/bin/nvcc)
endif()
check_language(CUDA)
if(NOT CMAKE_CUDA_COMPILER)
  message(STATUS "lwv: nvcc not found, the CUDA renderer is not built")
  return()
endif()
if(NOT DEFINED CMAKE_CUDA_ARCHITECTURES)
  set(CMAKE_CUDA_ARCHITECTURES 90)
endif()
enable_language(CUDA)
# CMake 3.25 does not know the C++20 dialect for nvcc (it came in 3.26); teach it, since the SDK
# requires cxx_std_20 of everything that includes it.
if(NOT CMAKE_CUDA20_STANDARD_COMPILE_OPTION)
  set(CMAKE_CUDA20_STANDARD_COMPILE_OPTION "-std=c++20")
  set(CMAKE_CUDA20_EXTENSION_COMPILE_OPTION "-std=c++20")
  list(APPEND CMAKE_CUDA_COMPILE_FEATURES cuda_std_20)
  set(CMAKE_CUDA20_COMPILE_FEATURES cuda_std_20)
endif()
find_package(CUDAToolkit REQUIRED)
message(STATUS "lwv: building the CUDA renderer for sm_${CMAKE_CUDA_ARCHITECTURES}")

lwv_add_plugin(lwv_renderer_cuda
  SOURCES plugin.cpp cuda_renderer.cpp device_resources.cu render_kernels.cu
  LIBRARIES lwv_renderer_common CUDA::cudart_static)
target_include_directories(lwv_renderer_cuda PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
set_target_properties(lwv_renderer_cuda PROPERTIES CUDA_ARCHITECTURES "${CMAKE_CUDA_ARCHITECTURES}-real;${CMAKE_CUDA_ARCHITECTURES}-virtual")
target_compile_options(lwv_renderer_cuda PRIVATE $<$<COMPILE_LANGUAGE:CUDA>:--extended-lambda -Xcompiler=-fvisibility=hidden>)
set(LWV_CUDA_RENDERER_BUILT ON CACHE INTERNAL "")
