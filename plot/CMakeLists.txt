# mex_plot: the convergence chart painter (QtGui only, no widgets), one
# library that both front ends use: the application's Convergence dock and
# the CLI's `bench --plot`.
add_library(mex_plot ConvergencePlot.cpp)
target_include_directories(mex_plot PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(mex_plot PUBLIC Qt5::Gui)
