# mex_core: the planning core. No Qt here, by design (DESIGN.md section 2).
add_library(mex_core
  params/ParameterTable.cpp
  geometry/Shape.cpp
  scene/Diagnostics.cpp
  scene/MeshLoader.cpp
  scene/UrdfLoader.cpp
  scene/Scene.cpp
  scene/YamlReader.cpp
  scene/ShapeReader.cpp
  scene/SceneSections.cpp
  scene/BundleSections.cpp
  scene/SceneLoader.cpp
  scene/IniFile.cpp
  scene/OmplAppProblem.cpp
  scene/OmplAppPath.cpp
  kinematics/RobotModel.cpp
  scene/SpaceSpec.cpp
  spaces/LevelSpace.cpp
  spaces/RobotProductSpace.cpp
  bundle/Level.cpp
  bundle/FiberBundle.cpp
  bundle/BundleCandidates.cpp
  collision/CollisionGeometry.cpp
  collision/CollisionChecker.cpp
  spaces/ConfigurationSampler.cpp
  spaces/MotionValidator.cpp
  spaces/LevelContext.cpp
  spaces/PathInterpolator.cpp
  explorer/CorePool.cpp
  explorer/ExpansionResult.cpp
  explorer/Explorer.cpp
  explorer/ExplorerListed.cpp
  explorer/ExplorerMinima.cpp
  explorer/ExplorerSampling.cpp
  explorer/Snapshots.cpp
  roadmap/Roadmap.cpp
  roadmap/AlternativePaths.cpp
  roadmap/ConnectTrees.cpp
  roadmap/LiftedRoute.cpp
  roadmap/WindingRoutes.cpp
  roadmap/KShortestPaths.cpp
  roadmap/SparseRoadmap.cpp
  roadmap/DenseRoadmap.cpp
  minima/Comparison.cpp
  minima/Cycling.cpp
  minima/Winding.cpp
  minima/Deformation.cpp
  minima/Pulling.cpp
  minima/KnownClasses.cpp
  minima/PathOptimizer.cpp
  minima/PathOptimizerTightening.cpp
  minima/Retiming.cpp
  minima/FineDetour.cpp
  minima/LocalMinimaTree.cpp
  io/JsonExport.cpp
  io/TreeJson.cpp
  io/SceneWriter.cpp
  io/Session.cpp
  io/SceneFileEdit.cpp
  io/BundleEntryText.cpp
  exploration/Exploration.cpp
  bench/BenchReport.cpp
  bench/BenchSummary.cpp
  bench/BraidClasses.cpp
  bench/ClassCount.cpp
  bench/Benchmark.cpp
  bench/BundleRanking.cpp
  bench/SegmentClasses.cpp
  bench/TeeClasses.cpp
  bench/Fidelity.cpp
  bench/ReferenceTimes.cpp
)
target_include_directories(mex_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# The checker's and optimizer's inner loops (forward kinematics, shape pair
# tests) run about 10 % faster at -O3 than at RelWithDebInfo's -O2 (`bench
# --collision scenes/drone_manipulators.yaml`); no fast-math, so the results
# are the same.
target_compile_options(mex_core PRIVATE $<$<CONFIG:RelWithDebInfo,Release>:-O3>)
target_link_libraries(mex_core
  PUBLIC Eigen3::Eigen mex_ompl Threads::Threads
  PRIVATE fcl yaml-cpp urdfdom::urdfdom_model assimp::assimp nlohmann_json::nlohmann_json)
target_compile_definitions(mex_core PUBLIC MEX_VERSION="${PROJECT_VERSION}")
