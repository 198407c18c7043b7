mex_add_test(test_scene_loader SOURCES test_scene_loader.cpp LIBS mex_core)
mex_add_test(test_robots SOURCES test_robots.cpp LIBS mex_core Qt5::Gui)
mex_add_test(test_collision SOURCES test_collision.cpp LIBS mex_core)
mex_add_test(test_bundle SOURCES test_bundle.cpp LIBS mex_core)
