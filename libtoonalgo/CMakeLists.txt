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
    core/image_file.cpp
    core/limits.cpp
    core/polygon.cpp
    core/point_kdtree.cpp
    core/resample.cpp
    core/smooth.cpp
    core/spatial_index.cpp
    core/stroke_graph.cpp
    core/transform.cpp
    core/validate.cpp
    denoise/arap_registration.cpp
    denoise/noise_guard.cpp
    denoise/resketch.cpp
    denoise/stroke_tracks.cpp
    denoise/temporal_noise.cpp
    hybrid/centerline_frame.cpp
    hybrid/ewa_render.cpp
    hybrid/hybrid_denoise.cpp
    hybrid/hybrid_inbetween.cpp
    hybrid/image_metrics.cpp
    hybrid/parallel.cpp
    hybrid/splat_build.cpp
    hybrid/splat_deform.cpp
    hybrid/splat_mapping.cpp
    hybrid/stroke_boundary.cpp
    hybrid/textured_drawings.cpp
    inbetween/composite_interpolation.cpp
    inbetween/coverage.cpp
    inbetween/global_motion.cpp
    inbetween/guide_geometry.cpp
    inbetween/guide_strokes.cpp
    inbetween/session.cpp
    inbetween/stroke_guard.cpp
    inbetween/stroke_matching.cpp
    render/raster.cpp
    render/render.cpp
    segment/binary_cut.cpp
    segment/lazybrush.cpp
    segment/scribble_params.cpp
    segment/segments.cpp
    segment/smart_scribbles.cpp
    vectorize/base_centerlines.cpp
    vectorize/filled_areas.cpp
    vectorize/gradient_clustering.cpp
    vectorize/junction_editing.cpp
    vectorize/junction_guides.cpp
    vectorize/reverse_drawing.cpp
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
target_link_libraries(toonalgo PUBLIC Threads::Threads Eigen3::Eigen OpenCV::core OpenCV::imgproc OpenCV::imgcodecs Boost::boost)
target_precompile_headers(toonalgo PRIVATE <Eigen/Core> <Eigen/Geometry> <opencv2/core.hpp> <vector> <string> <algorithm>)
