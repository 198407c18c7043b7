# QtTest suites, one executable each, registered with CTest.
#   mex_add_test(NAME SOURCES... [LIBS ...] [XVFB] [LABELS ...] [FUNCTIONS ...])
# XVFB runs the test under xvfb-run (for tests that need a GL context);
# every other test runs with QT_QPA_PLATFORM=offscreen. FUNCTIONS registers
# one CTest test per QtTest function (NAME.FUNCTION) in place of one for the
# whole suite (offscreen suites), so that CTest spreads a long suite's
# functions over the cores.
set(MEX_SHARED_DIR "${PROJECT_SOURCE_DIR}/../shared" CACHE PATH "Shared test inputs (robots, paper)")
find_program(XVFB_RUN xvfb-run)
set(MEX_TESTS_DIR "${CMAKE_CURRENT_SOURCE_DIR}")
set(CMAKE_AUTOMOC ON)

# Under AddressSanitizer, Mesa unloads its software rasteriser (swrast_dri.so)
# when the GL context goes; LeakSanitizer then cannot see the memory that the
# driver's globals still point to and reports it as leaked (112 bytes). The
# rendering tests keep the driver mapped by preloading it (libasan first, as
# ASan requires), so nothing needs suppressing.
set(MEX_XVFB_ENV "")
if(MEX_SANITIZE)
  execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libasan.so
                  OUTPUT_VARIABLE asan_runtime OUTPUT_STRIP_TRAILING_WHITESPACE)
  find_file(MEX_MESA_SWRAST swrast_dri.so PATHS /usr/lib/x86_64-linux-gnu/dri /usr/lib/dri
            NO_DEFAULT_PATH)
  if(MEX_MESA_SWRAST AND EXISTS "${asan_runtime}")
    set(MEX_XVFB_ENV env "LD_PRELOAD=${asan_runtime}:${MEX_MESA_SWRAST}")
  endif()
endif()

# Hang guards (CTest timeouts, child-process waits) stretch in instrumented
# builds, which do the same work several times slower; see TimeScale.h.
set(MEX_TEST_TIME_SCALE 1)
if(MEX_SANITIZE OR MEX_TSAN)
  set(MEX_TEST_TIME_SCALE 10)
endif()

function(mex_add_test name)
  cmake_parse_arguments(T "XVFB" "" "SOURCES;LIBS;LABELS;FUNCTIONS" ${ARGN})
  add_executable(${name} ${T_SOURCES} ${T_UNPARSED_ARGUMENTS})
  target_link_libraries(${name} PRIVATE Qt5::Test ${T_LIBS})
  target_compile_definitions(${name} PRIVATE
    MEX_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    MEX_SHARED_DIR="${MEX_SHARED_DIR}"
    MEX_TEST_DATA="${MEX_TESTS_DIR}/data"
    MEX_TEST_TIME_SCALE=${MEX_TEST_TIME_SCALE})
  target_include_directories(${name} PRIVATE ${MEX_TESTS_DIR})
  if(T_FUNCTIONS)
    foreach(fn ${T_FUNCTIONS})
      add_test(NAME ${name}.${fn} COMMAND ${name} ${fn})
      set_tests_properties(${name}.${fn} PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=offscreen"
                                                    LABELS "${T_LABELS}")
    endforeach()
    return()
  endif()
  if(T_XVFB AND XVFB_RUN)
    add_test(NAME ${name} COMMAND ${XVFB_RUN} -a -s "-screen 0 1280x1024x24" ${MEX_XVFB_ENV}
                                  $<TARGET_FILE:${name}>)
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
