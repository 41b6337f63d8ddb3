# Benchmarks: built with the project, run on demand (figures in bench/README.md). No test runs them.
link_libraries(OpenCV::imgcodecs)  # benchmarks read and write their pictures with OpenCV's codecs
add_executable(bench_foundation bench_foundation.cpp)
target_compile_definitions(bench_foundation PRIVATE TOONALGO_SAMPLES_DIR="${PROJECT_SOURCE_DIR}/samples")
target_link_libraries(bench_foundation PRIVATE toonalgo toonalgo_io)
add_executable(bench_segment bench_segment.cpp segment_families.cpp segment_sweep.cpp segment_groups.cpp)
target_link_libraries(bench_segment PRIVATE toonalgo toonalgo_io nlohmann_json::nlohmann_json)
add_executable(bench_inbetween bench_inbetween.cpp inbetween_pairs.cpp inbetween_motions.cpp inbetween_hard.cpp)
target_link_libraries(bench_inbetween PRIVATE toonalgo toonalgo_io)
add_executable(bench_denoise bench_denoise.cpp denoise_families.cpp)
target_link_libraries(bench_denoise PRIVATE toonalgo toonalgo_io)
add_executable(bench_pli bench_pli.cpp)
target_link_libraries(bench_pli PRIVATE toonalgo toonalgo_opentoonz)
add_executable(bench_vectorize bench_vectorize.cpp vectorize_selection.cpp vectorize_metrics.cpp vectorize_widths.cpp vectorize_brush.cpp vectorize_guides.cpp)
target_link_libraries(bench_vectorize PRIVATE toonalgo toonalgo_io nlohmann_json::nlohmann_json)
# The thinning baseline needs OpenCV's ximgproc (libopencv-contrib-dev, 148 MB: not a build dependency).
find_path(TOONALGO_XIMGPROC_INCLUDE opencv2/ximgproc.hpp PATHS /usr/include/opencv4)
find_library(TOONALGO_XIMGPROC_LIB opencv_ximgproc)
if(TOONALGO_XIMGPROC_INCLUDE AND TOONALGO_XIMGPROC_LIB)
    target_compile_definitions(bench_vectorize PRIVATE TOONALGO_HAVE_XIMGPROC)
    target_link_libraries(bench_vectorize PRIVATE ${TOONALGO_XIMGPROC_LIB})
endif()
add_executable(bench_hybrid bench_hybrid.cpp)
target_link_libraries(bench_hybrid PRIVATE toonalgo)  # --figures writes the manual's pictures
add_executable(bench_hybrid_areas bench_hybrid_areas.cpp)  # scale-axis centerlines of knotty areas
target_link_libraries(bench_hybrid_areas PRIVATE toonalgo)
add_executable(bench_guides bench_guides.cpp)  # issue 20: guide stroke → updated frames
target_compile_definitions(bench_guides PRIVATE TOONALGO_SAMPLES_DIR="${PROJECT_SOURCE_DIR}/samples")
target_link_libraries(bench_guides PRIVATE toonalgo toonalgo_io)
