mex_add_test(test_package SOURCES test_package.cpp LIBS Qt5::Gui XVFB)
target_compile_definitions(test_package PRIVATE MEX_BINARY_DIR="${CMAKE_BINARY_DIR}")
add_dependencies(test_package motion-explorer motion-explorer-cli man_pages)
set_tests_properties(test_package PROPERTIES TIMEOUT 900)
