# Krita adapter: .kra documents as stroke graphs and images. Depends on the core, never the reverse;
# no Qt, so the Python module built on it loads inside Krita 5 (Qt5).
find_package(PkgConfig REQUIRED)
pkg_check_modules(LIBZIP REQUIRED IMPORTED_TARGET libzip)
add_library(toonalgo_krita STATIC src/kra.cpp src/kra_tiles.cpp)
add_library(ToonAlgo::krita ALIAS toonalgo_krita)
target_include_directories(toonalgo_krita PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(toonalgo_krita PUBLIC toonalgo toonalgo_io PRIVATE pugixml::pugixml PkgConfig::LIBZIP)
