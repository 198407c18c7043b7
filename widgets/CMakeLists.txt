# mex_widgets: the Qt widgets of the application (DESIGN.md section 5). They
# show and edit what mex_core computes; they plan nothing and start no threads.
set(CMAKE_AUTOMOC ON)
add_library(mex_widgets
  ShapeNode.cpp
  SceneGraphBuilder.cpp
  SceneView.cpp
  BundleCommands.cpp
  FiberBundleEditor.cpp
  MinimaTreeModel.cpp
  MinimaTreeView.cpp
  PathInterpolator.cpp
  PlaybackBar.cpp
  ParameterPanel.cpp
  ExplorationOverlay.cpp
)
target_include_directories(mex_widgets PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(mex_widgets PUBLIC mex_core Qt5::Widgets mex_osg)
