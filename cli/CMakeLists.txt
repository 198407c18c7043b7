include(GNUInstallDirs)
# The headless front end: core only, plus the chart painter for `bench --plot`
# when the widgets are built.
add_executable(motion-explorer-cli main.cpp Options.cpp CheckCommand.cpp ExploreCommand.cpp
               BenchCommand.cpp BenchPlot.cpp)
target_include_directories(motion-explorer-cli PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(motion-explorer-cli PRIVATE mex_core nlohmann_json::nlohmann_json)
if(TARGET mex_plot)
  target_link_libraries(motion-explorer-cli PRIVATE mex_plot)
  target_compile_definitions(motion-explorer-cli PRIVATE MEX_HAVE_PLOT)
endif()
execute_process(COMMAND git -C "${PROJECT_SOURCE_DIR}" rev-parse --short HEAD
                OUTPUT_VARIABLE MEX_GIT_REVISION OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT MEX_GIT_REVISION)
  set(MEX_GIT_REVISION "unknown")
endif()
target_compile_definitions(motion-explorer-cli PRIVATE
  MEX_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  MEX_BUILD_TYPE="${CMAKE_BUILD_TYPE}"
  MEX_GIT_REVISION="${MEX_GIT_REVISION}")
install(TARGETS motion-explorer-cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
