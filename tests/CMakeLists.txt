# QtTest suites, one executable each, registered with CTest.
#   mex_add_test(NAME SOURCES... [LIBS ...] [XVFB] [LABELS ...])
# XVFB runs the test under xvfb-run (for tests that need a GL context);
# every other test runs with QT_QPA_PLATFORM=offscreen.
set(MEX_SHARED_DIR "${PROJECT_SOURCE_DIR}/../shared" CACHE PATH "Shared test inputs (robots, paper)")
find_program(XVFB_RUN xvfb-run)
set(MEX_TESTS_DIR "${CMAKE_CURRENT_SOURCE_DIR}")
set(CMAKE_AUTOMOC ON)

function(mex_add_test name)
  cmake_parse_arguments(T "XVFB" "" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${T_SOURCES} ${T_UNPARSED_ARGUMENTS})
  target_link_libraries(${name} PRIVATE Qt5::Test ${T_LIBS})
  target_compile_definitions(${name} PRIVATE
    MEX_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    MEX_SHARED_DIR="${MEX_SHARED_DIR}"
    MEX_TEST_DATA="${MEX_TESTS_DIR}/data")
  target_include_directories(${name} PRIVATE ${MEX_TESTS_DIR})
  if(T_XVFB AND XVFB_RUN)
    add_test(NAME ${name} COMMAND ${XVFB_RUN} -a -s "-screen 0 1280x1024x24" $<TARGET_FILE:${name}>)
  else()
    add_test(NAME ${name} COMMAND ${name})
  endif()
  set_tests_properties(${name} PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=offscreen" LABELS "${T_LABELS}")
  if(T_XVFB)
    set_tests_properties(${name} PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=xcb")
  endif()
endfunction()

add_subdirectory(core)
if(MEX_BUILD_GUI)
  add_subdirectory(packaging)
endif()
if(MEX_BUILD_GUI AND EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/gui/CMakeLists.txt")
  add_subdirectory(gui)
endif()
