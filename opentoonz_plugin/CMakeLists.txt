# OpenToonz adapter: .pli vector levels as stroke graphs. Depends on the core, never the reverse.
add_library(toonalgo_opentoonz STATIC src/pli_read.cpp src/pli_region_grid.cpp src/pli_flatten.cpp src/pli_write.cpp src/pli_write_source_frames.cpp src/pli_encoding.cpp src/pli_fills.cpp src/pli_fill_places.cpp src/pli_contacts.cpp src/pli_regions.cpp src/pli_shape_fills.cpp src/quadratic_fit.cpp src/tnz.cpp src/tpl.cpp)
add_library(ToonAlgo::opentoonz ALIAS toonalgo_opentoonz)
target_include_directories(toonalgo_opentoonz PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(toonalgo_opentoonz PUBLIC toonalgo PRIVATE pugixml::pugixml)
