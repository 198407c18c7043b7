# mex_widgets: the Qt widgets of the application (DESIGN.md section 5). They
# show and edit what mex_core computes; they plan nothing and start no threads.
set(CMAKE_AUTOMOC ON)
add_library(mex_widgets
  ShapeNode.cpp
  DiskLabel.cpp
  SceneGraphBuilder.cpp
  SceneGraphBuilderGhosts.cpp
  SceneView.cpp
  BundleDocument.cpp
  BundleCommands.cpp
  BundleSummary.cpp
  ChoiceDelegate.cpp
  SpinBoxDelegate.cpp
  LevelTableModel.cpp
  FiberBundleEditor.cpp
  FiberBundleEditorSave.cpp
  MinimaTreeModel.cpp
  MinimaTreeView.cpp
  HideMinimumCommand.cpp
  PlaybackBar.cpp
  ParameterPanel.cpp
  ParameterSpinBox.cpp
  ExplorationOverlay.cpp
  ConvergenceChart.cpp
  ComparePanel.cpp
  ViewLegend.cpp
)
target_include_directories(mex_widgets PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(mex_widgets PUBLIC mex_core mex_plot Qt5::Widgets mex_osg)
