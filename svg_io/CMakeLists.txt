# svg_io — exchange formats: toonalgo-graph JSON, SVG (read and write), .scap sketches.
add_library(toonalgo_io STATIC
    src/graph_file.cpp
    src/hybrid_file.cpp
    src/inbetween_edits.cpp
    src/json_graph.cpp
    src/scap.cpp
    src/svg_css.cpp
    src/svg_path.cpp
    src/svg_read.cpp
    src/svg_shapes.cpp
    src/svg_values.cpp
    src/svg_write.cpp
)
add_library(ToonAlgo::io ALIAS toonalgo_io)
target_include_directories(toonalgo_io PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(toonalgo_io PUBLIC toonalgo PUBLIC nlohmann_json::nlohmann_json PRIVATE pugixml::pugixml)
