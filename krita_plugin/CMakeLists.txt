# Krita adapter: .kra documents as stroke graphs and images. Depends on the core, never the reverse;
# no Qt, so the Python module built on it loads inside Krita 5 (Qt5).
find_package(PkgConfig REQUIRED)
pkg_check_modules(LIBZIP REQUIRED IMPORTED_TARGET libzip)
add_library(toonalgo_krita STATIC src/kra.cpp src/kra_paint_layers.cpp src/kra_add_layers.cpp src/kra_shapes.cpp src/kra_tiles.cpp)
add_library(ToonAlgo::krita ALIAS toonalgo_krita)
target_include_directories(toonalgo_krita PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(toonalgo_krita PUBLIC toonalgo toonalgo_io PRIVATE pugixml::pugixml PkgConfig::LIBZIP)

# The Python module for the plugin, against Debian's python3.11 (the Python Krita 5.1.5 embeds).
option(TOONALGO_PYTHON "Build the toonalgo Python module (pybind11) for the Krita plugin" ON)
if(TOONALGO_PYTHON)
    if(NOT Python3_EXECUTABLE AND EXISTS /usr/bin/python3.11)
        set(Python3_EXECUTABLE /usr/bin/python3.11)  # Debian's, not another python3 on PATH
    endif()
    find_package(Python3 3.11 COMPONENTS Interpreter Development.Module)
    find_package(pybind11 CONFIG)
    if(Python3_FOUND AND pybind11_FOUND)
        # Python's symbols resolve when the interpreter loads the module: drop KDE's --no-undefined here
        # (this directory's modules only).
        string(REPLACE "-Wl,--no-undefined" "" CMAKE_MODULE_LINKER_FLAGS "${CMAKE_MODULE_LINKER_FLAGS}")
        string(REPLACE "-Wl,--no-undefined" "" CMAKE_SHARED_LINKER_FLAGS "${CMAKE_SHARED_LINKER_FLAGS}")
        pybind11_add_module(toonalgo_python MODULE python/toonalgo_module.cpp python/session_bindings.cpp)
        set(TOONALGO_PYTHON_EXECUTABLE ${Python3_EXECUTABLE} CACHE INTERNAL "the Python the module is built for")
        set_target_properties(toonalgo_python PROPERTIES OUTPUT_NAME toonalgo LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/python)
        target_link_libraries(toonalgo_python PRIVATE toonalgo toonalgo_io toonalgo_krita)
        # `cmake --build --preset release --target install-krita-plugin` (or uninstall-…): for the current user.
        add_custom_target(install-krita-plugin COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install.sh --module $<TARGET_FILE:toonalgo_python>
                          DEPENDS toonalgo_python USES_TERMINAL)
        add_custom_target(uninstall-krita-plugin COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install.sh --uninstall USES_TERMINAL)
    else()
        message(STATUS "toonalgo Python module: skipped (needs python3-dev and pybind11-dev)")
    endif()
endif()
