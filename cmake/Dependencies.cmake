# Finds the third-party libraries and wraps those that only give variables in
# INTERFACE targets, so that every target below links by name.

find_package(Eigen3 REQUIRED NO_MODULE)
find_package(fcl REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(urdfdom REQUIRED)
find_package(assimp REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(Threads REQUIRED)

# Debian's OMPL config gives variables only; OMPL_LIBRARIES also names the
# boost libraries it was built against (installed by install-deps.sh).
find_package(ompl REQUIRED)
add_library(mex_ompl INTERFACE)
target_include_directories(mex_ompl SYSTEM INTERFACE ${OMPL_INCLUDE_DIRS})
target_link_libraries(mex_ompl INTERFACE ${OMPL_LIBRARIES})

if(MEX_BUILD_GUI OR MEX_BUILD_TESTS)
  find_package(Qt5 5.15 REQUIRED COMPONENTS Core Gui Widgets Test)
endif()
if(MEX_BUILD_GUI)
  find_package(OpenGL REQUIRED)
  find_package(OpenSceneGraph 3.6 REQUIRED COMPONENTS osgViewer osgGA osgDB osgUtil osgText)
  add_library(mex_osg INTERFACE)
  target_include_directories(mex_osg SYSTEM INTERFACE ${OPENSCENEGRAPH_INCLUDE_DIRS})
  target_link_libraries(mex_osg INTERFACE ${OPENSCENEGRAPH_LIBRARIES} OpenGL::GL)
  # FFmpeg (libavformat, libavcodec, libswscale, libavutil) records videos.
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(MEX_FFMPEG REQUIRED IMPORTED_TARGET libavformat libavcodec libswscale libavutil)
endif()
