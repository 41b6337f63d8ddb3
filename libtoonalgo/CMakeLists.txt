# libtoonalgo — the Qt-free core: the stroke graph (core/) and its renderer (render/).
# Toolsets get one folder each (vectorize/, segment/, inbetween/, denoise/) as their issues land.
add_library(toonalgo STATIC
    core/arc_length.cpp
    core/atomic_file.cpp
    core/bounds.cpp
    core/build_nodes.cpp
    core/color.cpp
    core/components.cpp
    core/graph_edit.cpp
    core/codecs_module.cpp
    core/image_file.cpp
    core/png_codec.cpp
    core/limits.cpp
    core/polygon.cpp
    core/point_grid.cpp
    core/point_kdtree.cpp
    core/resample.cpp
    core/smooth.cpp
    core/spatial_index.cpp
    core/stroke_graph.cpp
    core/transform.cpp
    core/validate.cpp
    denoise/arap_registration.cpp
    denoise/inbetween_pull.cpp
    denoise/level_blend.cpp
    denoise/noise_guard.cpp
    denoise/resketch.cpp
    denoise/stroke_tracks.cpp
    denoise/temporal_noise.cpp
    denoise/window_mean.cpp
    hybrid/centerline_frame.cpp
    hybrid/ewa_render.cpp
    hybrid/hybrid_denoise.cpp
    hybrid/hybrid_inbetween.cpp
    hybrid/image_metrics.cpp
    hybrid/medial_axis.cpp
    hybrid/parallel.cpp
    hybrid/scale_axis.cpp
    hybrid/space_deformation.cpp
    hybrid/splat_build.cpp
    hybrid/splat_deform.cpp
    hybrid/splat_mapping.cpp
    hybrid/stroke_boundary.cpp
    hybrid/textured_drawings.cpp
    inbetween/composite_frames.cpp
    inbetween/composite_interpolation.cpp
    inbetween/coverage.cpp
    inbetween/global_motion.cpp
    inbetween/guide_geometry.cpp
    inbetween/guide_strokes.cpp
    inbetween/loop_alignment.cpp
    inbetween/session.cpp
    inbetween/session_guides.cpp
    inbetween/stroke_guard.cpp
    inbetween/stroke_matching.cpp
    render/raster.cpp
    render/render.cpp
    segment/binary_cut.cpp
    segment/containment_ties.cpp
    segment/lazybrush.cpp
    segment/multilabel_cut.cpp
    segment/scribble_params.cpp
    segment/segments.cpp
    segment/smart_scribbles.cpp
    segment/stroke_groups.cpp
    vectorize/base_centerlines.cpp
    vectorize/filled_areas.cpp
    vectorize/gradient_clustering.cpp
    vectorize/junction_editing.cpp
    vectorize/junction_guides.cpp
    vectorize/merged_lines.cpp
    vectorize/reverse_drawing.cpp
    vectorize/junction_assembly.cpp
    vectorize/topology.cpp
    vectorize/vectorize.cpp
)
add_library(ToonAlgo::core ALIAS toonalgo)
target_include_directories(toonalgo PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/generated>)
# Never Qt: Krita 5 and OpenToonz load this through Qt5 processes.
target_include_directories(toonalgo SYSTEM PRIVATE ${NANOFLANN_INCLUDE_DIR})
find_package(Threads REQUIRED)
find_package(PNG REQUIRED)  # PNG through libpng (core/png_codec.h); other formats via the module below
target_link_libraries(toonalgo PUBLIC Threads::Threads Eigen3::Eigen OpenCV::core OpenCV::imgproc Boost::boost
                               PRIVATE PNG::PNG ${CMAKE_DL_LIBS})

# OpenCV's image codecs as a module the core loads only for formats other than PNG: Debian's
# libopencv_imgcodecs links GDAL and ~130 libraries, which cost every `toonalgo` run 0.2 s to load.
# Built beside the command in the build tree (<build>/lib/toonalgo/), installed in <libdir>/toonalgo/.
if(CMAKE_CXX_FLAGS MATCHES "-fsanitize=")
    # Sanitizer builds: the runtime comes with the executable that loads the module, so its symbols stay
    # undefined here (KDE's --no-undefined would refuse them). This directory's modules only.
    string(REPLACE "-Wl,--no-undefined" "" CMAKE_MODULE_LINKER_FLAGS "${CMAKE_MODULE_LINKER_FLAGS}")
endif()
add_library(toonalgo_opencv_codecs MODULE codecs/opencv_codecs_module.cpp)
target_link_libraries(toonalgo_opencv_codecs PRIVATE OpenCV::imgcodecs)
set_target_properties(toonalgo_opencv_codecs PROPERTIES PREFIX "lib" LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib/toonalgo)
install(TARGETS toonalgo_opencv_codecs LIBRARY DESTINATION ${KDE_INSTALL_LIBDIR}/toonalgo)
target_compile_definitions(toonalgo PRIVATE
    TOONALGO_INSTALL_MODULE_DIR="${CMAKE_INSTALL_PREFIX}/${KDE_INSTALL_LIBDIR}/toonalgo")
add_dependencies(toonalgo toonalgo_opencv_codecs)  # whatever links the core can read every format
target_precompile_headers(toonalgo PRIVATE <Eigen/Core> <Eigen/Geometry> <opencv2/core.hpp> <vector> <string> <algorithm>)
