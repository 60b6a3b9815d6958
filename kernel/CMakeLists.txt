# The kernel: plugin host, volume and bundle I/O, topology, the editing model, feature inference
# and sessions. Static libraries linked into the apps and the tests; plugins never link them.
#
# One library per layer (kernel/layers.txt, docs/architecture.md): lwv_core, lwv_topology, …,
# lwv_session, each linking only the layer below it. The layering check (scripts/check-layers.py,
# CTest kernel_layers) is what guarantees no include goes up; a link error on an upward call is a
# bonus (it shows only where the definition was not already pulled in). lwv_kernel is all of them. A new source goes into
# LWV_KERNEL_SOURCES; its folder decides its layer. Every folder lies under its layer's
# (kernel/core/io/, kernel/render/plugins/, kernel/editing/ and kernel/editing/sketch/, …), so an
# include names the layer first: "core/io/gzip.hpp", "editing/sketch/straighten.hpp".
set(LWV_KERNEL_SOURCES
  core/common/log.cpp core/common/number_ranges.cpp
  core/memory/large_allocations.cpp core/memory/memory_guard.cpp
  core/volume/volume.cpp core/volume/patient_axes.cpp
  core/io/raw_name.cpp core/io/byte_order.cpp core/io/gzip.cpp core/io/nrrd_header.cpp core/io/volume_reader.cpp core/io/volume_format.cpp core/io/real_values.cpp core/io/nifti_reader.cpp core/io/metaimage_reader.cpp core/io/vti_reader.cpp core/io/dicom/slice_geometry.cpp core/io/dicom/dicom_series.cpp core/io/isolated_process.cpp core/io/bounded_read.cpp core/io/atomic_file.cpp core/io/checksum.cpp core/io/mapped_file.cpp
  core/image/png_writer.cpp core/image/srgb_encoding.cpp core/image/plot.cpp core/image/bitmap_font.cpp core/image/text_raster.cpp
  topology/grid.cpp topology/vertex_order.cpp topology/plateau_order.cpp topology/plateau_blobs.cpp topology/link.cpp topology/candidates.cpp topology/extrema.cpp topology/neighbourhood_scan.cpp topology/monotone_paths.cpp topology/voxel_segments.cpp topology/merge_tree.cpp topology/contour_tree.cpp topology/skeleton.cpp topology/rooted_skeleton.cpp topology/branch_decomposition.cpp topology/regions.cpp topology/simplification.cpp topology/topology.cpp
  features/susan.cpp features/histogram2d.cpp features/background.cpp
  bundle/bundle.cpp bundle/assembled_bundle.cpp bundle/bundle_checks.cpp bundle/bundle_sections.cpp bundle/bricked_array.cpp bundle/susan_cache.cpp
  render/plugins/plugin_host.cpp render/plugins/shared_library.cpp
  render/styles/lit_sphere.cpp render/styles/style_json.cpp
  render/transfer_function_spec.cpp render/view_presets.cpp render/transfer_function_2d_spec.cpp render/renderer_session.cpp render/split_scene.cpp render/branch_map.cpp render/session_view.cpp
  editing/inference/seed_pixels.cpp editing/inference/feature_inference.cpp editing/inference/relative_visibility.cpp
  editing/annotations.cpp editing/color_lab.cpp editing/edit_document.cpp editing/slice_stroke.cpp editing/stroke_context.cpp editing/stroke_path.cpp editing/style_transfer.cpp editing/tool_stroke.cpp editing/table_dump.cpp
  editing/splits/branch_cut.cpp editing/splits/stroke_split.cpp
  editing/sketch/sketch_operations.cpp editing/sketch/straighten.cpp editing/sketch/loop_target.cpp editing/sketch/ghost_camera.cpp
  editing/gallery/design_gallery.cpp editing/gallery/materials.cpp editing/gallery/reveal.cpp editing/gallery/contact_sheet.cpp
  session/session.cpp session/session_commands.cpp session/operation_report.cpp session/editing_session.cpp
)

# The layers, lowest first, and their folders: LWV_KERNEL_LAYERS and LWV_LAYER_<layer>_FOLDERS.
file(STRINGS ${CMAKE_CURRENT_SOURCE_DIR}/layers.txt layer_lines REGEX "^[a-z]+:")
set(LWV_KERNEL_LAYERS "")
foreach(line IN LISTS layer_lines)
  string(REGEX MATCH "^([a-z]+):(.*)$" _ "${line}")
  set(layer ${CMAKE_MATCH_1})
  separate_arguments(folders UNIX_COMMAND "${CMAKE_MATCH_2}")
  list(APPEND LWV_KERNEL_LAYERS ${layer})
  set(LWV_LAYER_${layer}_FOLDERS ${folders})
endforeach()

# Every listed folder, checked to lie under its layer's and named once.
set(LWV_KERNEL_FOLDERS "")
foreach(layer IN LISTS LWV_KERNEL_LAYERS)
  foreach(folder IN LISTS LWV_LAYER_${layer}_FOLDERS)
    string(REGEX MATCH "^[a-z_0-9]+" first "${folder}")
    if(NOT first STREQUAL layer OR folder IN_LIST LWV_KERNEL_FOLDERS)
      message(FATAL_ERROR "kernel/layers.txt: '${folder}' is not a folder of layer ${layer} named once")
    endif()
    list(APPEND LWV_KERNEL_FOLDERS ${folder})
  endforeach()
endforeach()

# A source's folder: the longest listed folder its path lies in (core/io/dicom/x.cpp is core/io's).
function(lwv_folder_of source out)
  set(best "")
  foreach(folder IN LISTS LWV_KERNEL_FOLDERS)
    string(LENGTH "${folder}" length)
    string(LENGTH "${best}" best_length)
    string(FIND "${source}" "${folder}/" at)
    if(at EQUAL 0 AND length GREATER best_length)
      set(best ${folder})
    endif()
  endforeach()
  set(${out} ${best} PARENT_SCOPE)
endfunction()

set(below "")
set(placed "")
foreach(layer IN LISTS LWV_KERNEL_LAYERS)
  set(layer_sources "")
  foreach(source IN LISTS LWV_KERNEL_SOURCES)
    lwv_folder_of(${source} folder)
    if(folder IN_LIST LWV_LAYER_${layer}_FOLDERS)
      list(APPEND layer_sources ${source})
    endif()
  endforeach()
  if(NOT layer_sources)
    message(FATAL_ERROR "kernel/layers.txt: layer '${layer}' has no sources")
  endif()
  list(APPEND placed ${layer_sources})
  add_library(lwv_${layer} STATIC ${layer_sources})
  target_include_directories(lwv_${layer} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  # The same settings for every layer: one compile line for every kernel file, as before the split.
  target_link_libraries(lwv_${layer} PUBLIC lwv_sdk spdlog::spdlog ZLIB::ZLIB Threads::Threads ${below}
                        PRIVATE lwv_warnings Boost::headers nlohmann_json::nlohmann_json)
  # Boost.DLL reads std::filesystem paths (program_location: the plugin folder beside the executable).
  target_compile_definitions(lwv_${layer} PRIVATE BOOST_DLL_USE_STD_FS
    LWV_INSTALL_PLUGIN_DIR="${CMAKE_INSTALL_PREFIX}/${LWV_PLUGIN_INSTALL_DIR}")
  set(below lwv_${layer})
endforeach()
foreach(source IN LISTS LWV_KERNEL_SOURCES)
  if(NOT source IN_LIST placed)
    message(FATAL_ERROR "kernel/${source}: its folder is in no layer of kernel/layers.txt")
  endif()
endforeach()
add_library(lwv_kernel INTERFACE)
target_link_libraries(lwv_kernel INTERFACE ${below})

# The format libraries (docs/decisions.md, issue 25), each included by one reader's .cpp only:
# GDCM for DICOM, the NIfTI C library, MetaIO (ITK's build of it) for MetaImage, expat for VTK XML. Their
# headers are system headers, so that lwv's warnings-as-errors do not judge them.
find_package(GDCM REQUIRED)
# (Debian's NIFTIConfig.cmake names /usr/lib/ paths where the libraries are not: found by hand.)
find_path(LWV_NIFTI_INCLUDE_DIR nifti2_io.h PATH_SUFFIXES nifti REQUIRED)
find_library(LWV_NIFTI_LIBRARY NAMES nifti2 REQUIRED)
find_library(LWV_ZNZ_LIBRARY NAMES znz REQUIRED)
find_path(LWV_METAIO_INCLUDE_DIR metaImage.h PATH_SUFFIXES ITK-5.2 ITK-5.3 ITK-5.4 REQUIRED)
find_library(LWV_METAIO_LIBRARY NAMES ITKMetaIO-5.2 ITKMetaIO-5.3 ITKMetaIO-5.4 REQUIRED)
find_package(EXPAT REQUIRED)

target_include_directories(lwv_core SYSTEM PRIVATE ${GDCM_INCLUDE_DIRS} ${LWV_NIFTI_INCLUDE_DIR} ${LWV_METAIO_INCLUDE_DIR})
target_link_libraries(lwv_core PRIVATE gdcmMSFF ${LWV_NIFTI_LIBRARY} ${LWV_ZNZ_LIBRARY} ${LWV_METAIO_LIBRARY} EXPAT::EXPAT)

# The apps' operator new (core/memory/huge_page_new.cpp): an object library, so that only the
# executables that link it replace operator new.
add_library(lwv_huge_page_new OBJECT core/memory/huge_page_new.cpp)
target_include_directories(lwv_huge_page_new PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(lwv_huge_page_new PRIVATE lwv_warnings)

find_package(PNG REQUIRED)
find_package(Freetype REQUIRED)  # annotation text (core/image/text_raster.cpp)
target_link_libraries(lwv_core PUBLIC PNG::PNG PRIVATE Freetype::Freetype)  # core/image/
target_link_libraries(lwv_render PUBLIC ${CMAKE_DL_LIBS})  # render/plugins/
# zstd (Debian libzstd-dev) compresses the bundle's per-voxel sections by bricks (issue 28).
find_package(PkgConfig REQUIRED)
pkg_check_modules(ZSTD REQUIRED IMPORTED_TARGET libzstd)
target_link_libraries(lwv_bundle PRIVATE PkgConfig::ZSTD)
