include(GNUInstallDirs)
# The headless front end: core only, plus the chart painter (plot/, mex_plot) for `bench --plot`
# when the Qt parts are built.
add_executable(motion-explorer-cli main.cpp Options.cpp CheckCommand.cpp ExploreCommand.cpp
               BenchCommand.cpp FidelityCommand.cpp SuggestCommand.cpp BenchPlot.cpp)
target_include_directories(motion-explorer-cli PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(motion-explorer-cli PRIVATE mex_core nlohmann_json::nlohmann_json)
if(TARGET mex_plot)
  target_link_libraries(motion-explorer-cli PRIVATE mex_plot)
  target_compile_definitions(motion-explorer-cli PRIVATE MEX_HAVE_PLOT)
endif()
add_custom_target(mex_git_revision
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
          -DOUT=${CMAKE_CURRENT_BINARY_DIR}/GitRevision.h -P ${PROJECT_SOURCE_DIR}/cmake/GitRevision.cmake
  BYPRODUCTS ${CMAKE_CURRENT_BINARY_DIR}/GitRevision.h
  COMMENT "Git revision")
add_dependencies(motion-explorer-cli mex_git_revision)
target_include_directories(motion-explorer-cli PRIVATE ${CMAKE_CURRENT_BINARY_DIR})
target_compile_definitions(motion-explorer-cli PRIVATE
  MEX_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  MEX_BUILD_TYPE="${CMAKE_BUILD_TYPE}")
install(TARGETS motion-explorer-cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
