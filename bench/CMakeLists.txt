# Benchmarks: built with the project, run on demand (figures in bench/README.md). No test runs them.
add_executable(bench_foundation bench_foundation.cpp)
target_compile_definitions(bench_foundation PRIVATE TOONALGO_SAMPLES_DIR="${PROJECT_SOURCE_DIR}/samples")
target_link_libraries(bench_foundation PRIVATE toonalgo toonalgo_io)
add_executable(bench_segment bench_segment.cpp)
target_link_libraries(bench_segment PRIVATE toonalgo toonalgo_io nlohmann_json::nlohmann_json)
add_executable(bench_inbetween bench_inbetween.cpp)
target_link_libraries(bench_inbetween PRIVATE toonalgo toonalgo_io)
