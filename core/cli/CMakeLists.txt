add_executable(motion-explorer-cli main.cpp CheckCommand.cpp)
target_link_libraries(motion-explorer-cli PRIVATE mex_core)
