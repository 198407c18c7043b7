cmake_minimum_required(VERSION 3.22)
project(MotionExplorer VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Multi-robot motion explorer: local-minima trees over fiber-bundle sequences")

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

option(MEX_BUILD_GUI "Build the Qt application and widgets" ON)
option(MEX_BUILD_TESTS "Build the QtTest suites" ON)
option(MEX_SANITIZE "Build with AddressSanitizer and UBSan" OFF)

add_compile_options(-Wall -Wextra)
if(MEX_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

include(cmake/Dependencies.cmake)

add_subdirectory(core)
if(MEX_BUILD_GUI)
  add_subdirectory(widgets)
  add_subdirectory(gui)
endif()
add_subdirectory(packaging)
if(MEX_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
