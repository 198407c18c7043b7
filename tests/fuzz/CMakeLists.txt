# libFuzzer targets (clang only): configure with -DMEX_FUZZ=ON and a clang
# compiler; packaging/fuzz.sh does that and runs them.
foreach(target fuzz_scene_loader fuzz_session_loader)
  add_executable(${target} ${target}.cpp)
  target_link_libraries(${target} PRIVATE mex_core)
  target_compile_definitions(${target} PRIVATE MEX_SCENES_DIR="${PROJECT_SOURCE_DIR}/scenes")
  target_compile_options(${target} PRIVATE -fsanitize=fuzzer)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
endforeach()
