# Tests of the widgets and the application. Those that render need a GL
# context and run under xvfb-run (Mesa llvmpipe).
mex_add_test(test_scene_graph SOURCES test_scene_graph.cpp LIBS mex_widgets)
mex_add_test(test_scene_view SOURCES test_scene_view.cpp LIBS mex_widgets XVFB)
mex_add_test(test_bundle_editor SOURCES test_bundle_editor.cpp LIBS mex_widgets)
mex_add_test(test_level_table SOURCES test_level_table.cpp LIBS mex_widgets)
mex_add_test(test_convergence_chart SOURCES test_convergence_chart.cpp LIBS mex_widgets)
mex_add_test(test_main_window SOURCES test_main_window.cpp LIBS mex_gui PkgConfig::MEX_FFMPEG XVFB)
mex_add_test(test_minima_tree SOURCES test_minima_tree.cpp LIBS mex_gui)
mex_add_test(test_explorer_worker SOURCES test_explorer_worker.cpp LIBS mex_gui)
mex_add_test(test_playback SOURCES test_playback.cpp LIBS mex_gui XVFB)
# The video encoder read back through FFmpeg's decoders (tests/VideoFrames.h).
mex_add_test(test_video SOURCES test_video.cpp LIBS mex_video Qt5::Gui PkgConfig::MEX_FFMPEG)

# Runs the real executable, as a user or a script would.
mex_add_test(test_screenshot SOURCES test_screenshot.cpp LIBS mex_core Qt5::Gui PkgConfig::MEX_FFMPEG XVFB)
target_compile_definitions(test_screenshot PRIVATE MEX_GUI_EXE="$<TARGET_FILE:motion-explorer>")
add_dependencies(test_screenshot motion-explorer)

# The whole application as a user drives it; keeps its picture as an artifact.
mex_add_test(test_end_to_end SOURCES test_end_to_end.cpp LIBS mex_gui XVFB)
target_compile_definitions(test_end_to_end PRIVATE MEX_ARTIFACTS_DIR="${CMAKE_BINARY_DIR}/artifacts")

# Sessions and the recovery file; runs the real executable and kills it.
mex_add_test(test_gui_session SOURCES test_gui_session.cpp LIBS mex_gui)
target_compile_definitions(test_gui_session PRIVATE MEX_GUI_EXE="$<TARGET_FILE:motion-explorer>")
add_dependencies(test_gui_session motion-explorer)

# Expand/cancel and open/close loops: no crash, no hang, bounded memory.
mex_add_test(test_soak SOURCES test_soak.cpp LIBS mex_gui)

# The parameter table through scene files, the panel, sessions and the CLI.
mex_add_test(test_parameters SOURCES test_parameters.cpp ${PROJECT_SOURCE_DIR}/cli/Options.cpp
             LIBS mex_widgets nlohmann_json::nlohmann_json)
target_include_directories(test_parameters PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(test_parameters PRIVATE MEX_CLI="$<TARGET_FILE:motion-explorer-cli>")
add_dependencies(test_parameters motion-explorer-cli)
