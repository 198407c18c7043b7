# motion-explorer: the application. Its window and modes live in a static
# library so that tests can drive the real MainWindow.
set(CMAKE_AUTOMOC ON)
add_library(mex_gui STATIC
  MainWindow.cpp
  MainWindowExplorer.cpp
  MainWindowExport.cpp
  MainWindowSession.cpp
  MainWindowActions.cpp
  MainWindowRecord.cpp
  MainWindowCompare.cpp
  MainWindowPicking.cpp
  MainWindowExpandToFull.cpp
  ScenePaths.cpp
  HeadlessRender.cpp
  VideoRecorder.cpp
  ExplorerRunner.cpp
  ExplorerWorker.cpp
  ExplorationController.cpp
  SessionController.cpp
  SuggestionThread.cpp
  SuggestionDialog.cpp
)
target_include_directories(mex_gui PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(mex_gui PUBLIC mex_widgets mex_video)
target_compile_definitions(mex_gui PRIVATE MEX_GUI_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(motion-explorer main.cpp)
target_link_libraries(motion-explorer PRIVATE mex_gui)

install(TARGETS motion-explorer RUNTIME DESTINATION bin)
