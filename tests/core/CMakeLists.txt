mex_add_test(test_scene_loader SOURCES test_scene_loader.cpp LIBS mex_core)
# OMPL.app problem files and paths: placement, errors, written back as YAML.
mex_add_test(test_omplapp SOURCES test_omplapp.cpp LIBS mex_core)
# Fiber-bundle suggestion: admissible candidates, reproducible ranking.
mex_add_test(test_suggest SOURCES test_suggest.cpp LIBS mex_core)
mex_add_test(test_scene_file_edit SOURCES test_scene_file_edit.cpp LIBS mex_core)
mex_add_test(test_robots SOURCES test_robots.cpp LIBS mex_core Qt5::Gui)
mex_add_test(test_collision SOURCES test_collision.cpp LIBS mex_core)
mex_add_test(test_bundle SOURCES test_bundle.cpp LIBS mex_core)
mex_add_test(test_explorer SOURCES test_explorer.cpp LIBS mex_core)
# Minima that converge after they were listed are taken out of the tree.
mex_add_test(test_joined_minima SOURCES test_joined_minima.cpp LIBS mex_core)
# The optimizer's detours around contacts that only the fine check sees.
mex_add_test(test_fine_detour SOURCES test_fine_detour.cpp LIBS mex_core)
# The tree search that joins start and goal across narrow passages.
mex_add_test(test_connect_trees SOURCES test_connect_trees.cpp LIBS mex_core)
# The explorer's sampling threads: each index once, on two threads at once.
mex_add_test(test_core_pool SOURCES test_core_pool.cpp LIBS mex_core)
mex_add_test(test_cli SOURCES test_cli.cpp LIBS Qt5::Gui)
target_compile_definitions(test_cli PRIVATE MEX_CLI="$<TARGET_FILE:motion-explorer-cli>")
add_dependencies(test_cli motion-explorer-cli)
# It explores every shipped scene in child processes (about 100 s here); the
# limit stretches with the instrumented builds' slowdown (TimeScale.h).
math(EXPR cli_timeout "600 * ${MEX_TEST_TIME_SCALE}")
set_tests_properties(test_cli PROPERTIES TIMEOUT ${cli_timeout})
if(TARGET mex_plot)
  target_compile_definitions(test_cli PRIVATE MEX_HAVE_PLOT)
endif()
mex_add_test(test_session SOURCES test_session.cpp LIBS mex_core Qt5::Core)
target_compile_definitions(test_session PRIVATE MEX_CLI="$<TARGET_FILE:motion-explorer-cli>")
add_dependencies(test_session motion-explorer-cli)
mex_add_test(test_fuzz_regressions SOURCES test_fuzz_regressions.cpp LIBS mex_core)
# One CTest test per demonstration, each over three seeds, so that CTest
# runs them on both cores (and the longest first: COST).
set(demonstrations soloveyTee123 soloveyTee321 bhattacharyaSquare dronesTree twoArmTorso
    manipulatorsCrossing droneThroughManipulators)
mex_add_test(test_demonstrations SOURCES test_demonstrations.cpp LIBS mex_core
             FUNCTIONS ${demonstrations})
math(EXPR demonstrations_timeout "1200 * ${MEX_TEST_TIME_SCALE}")
# QtTest stops a test function after 300 s of its own; the whole-scene runs
# (53 s for one seed of the drone through two arms alone, over 300 s once on
# CI while other suites shared the cores) get CTest's limit instead.
math(EXPR demonstrations_timeout_ms "${demonstrations_timeout} * 1000")
foreach(fn ${demonstrations})
  set_tests_properties(test_demonstrations.${fn} PROPERTIES TIMEOUT ${demonstrations_timeout}
    COST 1000 ENVIRONMENT "QT_QPA_PLATFORM=offscreen;QTEST_FUNCTION_TIMEOUT=${demonstrations_timeout_ms}")
endforeach()
mex_add_test(test_exploration SOURCES test_exploration.cpp LIBS mex_core)
# The code's shape: layering, no Qt in core, file sizes.
mex_add_test(test_architecture SOURCES test_architecture.cpp LIBS Qt5::Core)
# The fidelity oracle and a fast subset of its cases over several seeds.
mex_add_test(test_fidelity SOURCES test_fidelity.cpp LIBS mex_core)
# The stopping rule: expansions that end by themselves, caps, overrides.
mex_add_test(test_stopping_rule SOURCES test_stopping_rule.cpp LIBS mex_core)
# The explorer's equivalence test: eroded rungs, windings, mixes, variants.
mex_add_test(test_equivalence SOURCES test_equivalence.cpp LIBS mex_core)
# Pulling one path onto another, robots pushed apart: braid-relation variants are one class.
mex_add_test(test_pulling SOURCES test_pulling.cpp LIBS mex_core)
# Candidate routes by winding signature: each once, cheapest first, no loops.
mex_add_test(test_winding_routes SOURCES test_winding_routes.cpp LIBS mex_core)
# First searches on a planar level: long signature routes listed early, their poor minima not.
mex_add_test(test_first_searches SOURCES test_first_searches.cpp LIBS mex_core)
# The three spheres' minima against an oracle of segment robots' crossing walks: each its own class.
mex_add_test(test_segment_classes SOURCES test_segment_classes.cpp LIBS mex_core)
mex_add_test(test_tee_classes SOURCES test_tee_classes.cpp LIBS mex_core)
mex_add_test(test_braid_classes SOURCES test_braid_classes.cpp LIBS mex_core)
