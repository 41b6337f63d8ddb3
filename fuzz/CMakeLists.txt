# fuzz — libFuzzer targets, one per reader (manuals/reliability.md). Built by the `fuzz` preset (clang,
# ASan + UBSan, coverage instrumentation on the whole project); run with scripts/fuzz.sh TARGET SECONDS.
set(TOONALGO_FUZZ_TARGETS json_graph svg scap pli tpl tnz kra kra_tiles edits hybrid png)
add_custom_target(fuzz_all)
foreach(name ${TOONALGO_FUZZ_TARGETS})
    add_executable(fuzz_${name} fuzz_${name}.cpp)
    target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
    target_link_libraries(fuzz_${name} PRIVATE toonalgo toonalgo_io toonalgo_opentoonz toonalgo_krita)
    set_target_properties(fuzz_${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/fuzz)
    add_dependencies(fuzz_all fuzz_${name})
endforeach()
# The edits target drives the edits reader the CLI and Python share (toonalgo_io) on a real session.
target_link_libraries(fuzz_edits PRIVATE nlohmann_json::nlohmann_json)
