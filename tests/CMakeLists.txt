# QtTest suite through CTest (ECMAddTests). Tests never time anything: speed lives in bench/.
set(CMAKE_AUTOMOC ON)
# Test code compares against plain string literals; KDE's strict string casts only add noise here.
remove_definitions(-DQT_NO_CAST_FROM_ASCII -DQT_NO_CAST_TO_ASCII -DQT_NO_CAST_FROM_BYTEARRAY -DQT_USE_QSTRINGBUILDER)
find_program(RSVG_CONVERT rsvg-convert REQUIRED)
find_program(INKSCAPE inkscape REQUIRED)  # the SVG we write must open in Inkscape

add_library(toonalgo_testsupport INTERFACE)
target_include_directories(toonalgo_testsupport INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(toonalgo_testsupport INTERFACE
    TOONALGO_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
    TOONALGO_SAMPLES="${PROJECT_SOURCE_DIR}/samples"
    TOONALGO_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    TOONALGO_CLI="$<TARGET_FILE:toonalgo_cli>"
    RSVG_CONVERT="${RSVG_CONVERT}"
    INKSCAPE="${INKSCAPE}")
# Tests read pictures back with OpenCV's own codecs: the reference for what the core's PNG code gives.
target_link_libraries(toonalgo_testsupport INTERFACE toonalgo toonalgo_io toonalgo_opentoonz toonalgo_krita Qt6::Test OpenCV::imgcodecs)

ecm_add_tests(
    test_stroke_graph.cpp
    test_graph_edit.cpp
    test_spatial_index.cpp
    test_json_io.cpp
    test_svg_read.cpp
    test_svg_roundtrip.cpp
    test_render.cpp
    test_cli.cpp
    test_inkscape.cpp
    test_smart_scribbles.cpp
    test_lazybrush.cpp
    test_inbetween.cpp
    test_inbetween_tools.cpp
    test_inbetween_matching.cpp
    test_guide_strokes.cpp
    test_denoise.cpp
    test_pli.cpp
    test_pli_fills.cpp
    test_vectorize.cpp
    test_reverse_drawing.cpp
    test_filled_areas.cpp
    test_kra.cpp
    test_krita_plugin.cpp
    test_krita_inbetween_editing.cpp
    test_reliability.cpp
    test_batch.cpp
    test_hybrid.cpp
    LINK_LIBRARIES toonalgo_testsupport
)
add_dependencies(test_cli toonalgo_cli)
add_dependencies(test_reliability toonalgo_cli)
add_dependencies(test_batch toonalgo_cli)
add_dependencies(test_hybrid toonalgo_cli)
ecm_add_tests(test_hybrid_areas.cpp LINK_LIBRARIES toonalgo_testsupport)  # lines–areas hybrid: space deformation, scale axis
add_dependencies(test_hybrid_areas toonalgo_cli)
# Dozens of real commands per case (and a Slurm cluster's queue): longer than QtTest's 5-minute watchdog.
set_tests_properties(test_batch PROPERTIES TIMEOUT 1800 ENVIRONMENT "QTEST_FUNCTION_TIMEOUT=1800000")
# The re-sketched sequences of test_denoise take minutes each on a loaded machine (QtTest's default is 300 s).
set_tests_properties(test_denoise PROPERTIES ENVIRONMENT "QTEST_FUNCTION_TIMEOUT=900000")
ecm_add_tests(test_brush_strokes.cpp LINK_LIBRARIES toonalgo_testsupport)  # thick and tapered ink (issue 16)
# Junction choices by guide stroke (core and `vectorize --guides`).
ecm_add_tests(test_junction_guides.cpp LINK_LIBRARIES toonalgo_testsupport)
add_dependencies(test_junction_guides toonalgo_cli)
# PNG through libpng against OpenCV's reader; other formats through the codecs module.
find_package(PNG REQUIRED)
ecm_add_tests(test_image_file.cpp LINK_LIBRARIES toonalgo_testsupport PNG::PNG)
add_dependencies(test_image_file toonalgo_cli)

# The plugin test needs the Python module's path (empty when it is not built).
set(_toonalgo_module "")
if(TARGET toonalgo_python)
    set(_toonalgo_module "$<TARGET_FILE:toonalgo_python>")
    add_dependencies(test_krita_plugin toonalgo_python)
    # The plugin's logic with the module, without Krita.
    add_test(NAME test_krita_logic COMMAND ${TOONALGO_PYTHON_EXECUTABLE} ${PROJECT_SOURCE_DIR}/krita_plugin/tests/test_logic.py -v)
    set_tests_properties(test_krita_logic PROPERTIES ENVIRONMENT "PYTHONPATH=$<TARGET_FILE_DIR:toonalgo_python>")
    add_test(NAME test_krita_edit_session COMMAND ${TOONALGO_PYTHON_EXECUTABLE} ${PROJECT_SOURCE_DIR}/krita_plugin/tests/test_edit_session.py -v)
    set_tests_properties(test_krita_edit_session PROPERTIES ENVIRONMENT "PYTHONPATH=$<TARGET_FILE_DIR:toonalgo_python>")
    # Junction choices, live scribbles and named labels with the module, without Krita.
    add_test(NAME test_krita_interactive_logic COMMAND ${TOONALGO_PYTHON_EXECUTABLE} ${PROJECT_SOURCE_DIR}/krita_plugin/tests/test_interactive.py -v)
    set_tests_properties(test_krita_interactive_logic PROPERTIES ENVIRONMENT "PYTHONPATH=$<TARGET_FILE_DIR:toonalgo_python>")
endif()
target_compile_definitions(test_krita_plugin PRIVATE TOONALGO_PYTHON_MODULE="${_toonalgo_module}" TOONALGO_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                                     TOONALGO_BINARY_DIR="${CMAKE_BINARY_DIR}")
# Alone: real Krita under Xvfb is heavy, and its windows should not race another test's display.
set_tests_properties(test_krita_plugin PROPERTIES TIMEOUT 400 RUN_SERIAL TRUE)
# Inbetween editing in real Krita (issue 20): the same module and environment.
add_dependencies(test_krita_inbetween_editing toonalgo_cli)
if(TARGET toonalgo_python)
    add_dependencies(test_krita_inbetween_editing toonalgo_python)
endif()
target_compile_definitions(test_krita_inbetween_editing PRIVATE TOONALGO_PYTHON_MODULE="${_toonalgo_module}" TOONALGO_BINARY_DIR="${CMAKE_BINARY_DIR}")
set_tests_properties(test_krita_inbetween_editing PROPERTIES TIMEOUT 500 RUN_SERIAL TRUE ENVIRONMENT "QTEST_FUNCTION_TIMEOUT=480000")
# Junction choices, named and live scribbles in real Krita (the same set-up: tests/krita_run.h).
ecm_add_tests(test_krita_interactive.cpp LINK_LIBRARIES toonalgo_testsupport)
target_compile_definitions(test_krita_interactive PRIVATE TOONALGO_PYTHON_MODULE="${_toonalgo_module}" TOONALGO_BINARY_DIR="${CMAKE_BINARY_DIR}")
if(TARGET toonalgo_python)
    add_dependencies(test_krita_interactive toonalgo_python)
endif()
set_tests_properties(test_krita_interactive PROPERTIES TIMEOUT 400 RUN_SERIAL TRUE)
# The Smart Scribbles tests score generated sketches (bench/segment_families: the bench's hard families).
target_sources(test_smart_scribbles PRIVATE ${PROJECT_SOURCE_DIR}/bench/segment_families.cpp)
target_include_directories(test_smart_scribbles PRIVATE ${PROJECT_SOURCE_DIR}/bench)
