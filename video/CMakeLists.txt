#mex_video : writes frames as MP4 or animated GIF through FFmpeg's libraries.
#No Qt and no OpenSceneGraph : the application hands it pixels.
add_library(mex_video VideoEncoder.cpp)
    target_include_directories(mex_video PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
        target_link_libraries(mex_video PRIVATE PkgConfig::MEX_FFMPEG)
