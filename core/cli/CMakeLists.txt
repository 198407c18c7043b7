add_executable(motion-explorer-cli main.cpp Options.cpp CheckCommand.cpp ExploreCommand.cpp)
target_link_libraries(motion-explorer-cli PRIVATE mex_core)
