# cli — the `toonalgo` command: main.cpp dispatches, one cmd_<name>.cpp per subcommand.
add_executable(toonalgo_cli
    main.cpp
    args.cpp
    progress_bar.cpp
    stats.cpp
    demo_report.cpp
    drawing_input.cpp
    level_preview.cpp
    gif_writer.cpp
    demo_denoise.cpp
    demo_hybrid.cpp
    demo_inbetween.cpp
    demo_opentoonz.cpp
    demo_segment.cpp
    demo_vectorize.cpp
    cmd_convert.cpp
    convert_outputs.cpp
    cmd_demo.cpp
    cmd_denoise.cpp
    cmd_inbetween.cpp
    inbetween_edits.cpp
    inbetween_level.cpp
    inbetween_scene.cpp
    json_file.cpp
    cmd_info.cpp
    info_documents.cpp
    cmd_register.cpp
    cmd_render.cpp
    cmd_vectorize.cpp
    vectorize_junctions.cpp
    kra_output.cpp
    inbetween_kra.cpp
    cmd_segment.cpp
    cmd_batch.cpp
    batch_plan.cpp
    batch_unit.cpp
    batch_local.cpp
    batch_slurm.cpp
    batch_summary.cpp
    cmd_hybrid.cpp
)
set_target_properties(toonalgo_cli PROPERTIES OUTPUT_NAME toonalgo)
target_compile_definitions(toonalgo_cli PRIVATE TOONALGO_SAMPLES_DIR="${PROJECT_SOURCE_DIR}/samples")
find_package(GIF REQUIRED)  # giflib, for animation previews
target_link_libraries(toonalgo_cli PRIVATE toonalgo toonalgo_io toonalgo_opentoonz toonalgo_krita nlohmann_json::nlohmann_json GIF::GIF)
install(TARGETS toonalgo_cli ${KDE_INSTALL_TARGETS_DEFAULT_ARGS})
