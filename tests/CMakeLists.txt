find_package(GTest REQUIRED)
include(GoogleTest)

# What every test program is compiled with: the same definitions, so that one precompiled
# header (GoogleTest, Eigen, fmt) serves them all.
add_library(swarmbench_test_options INTERFACE)
target_compile_definitions(swarmbench_test_options INTERFACE SWARMBENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                           SWARMBENCH_BIN="$<TARGET_FILE:swarmbench>")
target_link_libraries(swarmbench_test_options INTERFACE GTest::gtest_main swarmbench_options)

# Unit tests: one file per class or module, one executable (links once per build).
add_executable(swarmbench_tests
  test_atomic_file.cpp
  test_box_sweep.cpp
  test_episode.cpp
  test_evaluator.cpp
  test_algorithms.cpp
  test_cell_means.cpp
  test_claims.cpp
  test_error.cpp
  test_generator.cpp
  test_hbmo.cpp
  test_params.cpp
  test_standard_functions.cpp
  test_geometry.cpp
  test_metrics.cpp
  test_orca.cpp
  test_orca_lp.cpp
  test_outputs.cpp
  test_pagmo_roster.cpp
  test_perception.cpp
  test_progress.cpp
  test_random.cpp
  test_registry.cpp
  test_replay.cpp
  test_run_columns.cpp
  test_run_records.cpp
  test_scenario_file.cpp
  test_spec.cpp
  test_spec_grid.cpp
  test_spec_settings.cpp
  test_statistics.cpp
  test_store.cpp
  test_store_extend.cpp
  test_step_problem.cpp
  test_step_problem_culling.cpp
  test_tabu.cpp
  test_tabu_screen.cpp
  test_task_codec.cpp
  test_verdict_fixtures.cpp
  test_verdict_tables.cpp
  test_verdicts.cpp
  test_ranks.cpp
  test_world.cpp
  test_world_order.cpp
  test_anytime.cpp
  test_world_broad_phase.cpp
  test_broad_phase.cpp
  test_trig.cpp)
target_link_libraries(swarmbench_tests PRIVATE swarmbench_experiments swarmbench_analysis swarmbench_reference swarmbench_test_options)
# The culling's equivalence on 400-robot worlds: 2 s in release, 27 s under ASan, over
# the code the smaller worlds of its suite run under the sanitizers. Label "long".
set(swarmbench_long_unit_tests "StepProblemCulling.EqualsTheReferenceOnDenseWorldsUpTo400Robots")
gtest_discover_tests(swarmbench_tests DISCOVERY_TIMEOUT 120 TEST_FILTER "-${swarmbench_long_unit_tests}")
gtest_discover_tests(swarmbench_tests DISCOVERY_TIMEOUT 120 TEST_FILTER "${swarmbench_long_unit_tests}"
                     PROPERTIES LABELS long)
# GoogleTest, Eigen and fmt parsed once per build, not once per test file.
target_precompile_headers(swarmbench_tests PRIVATE <gtest/gtest.h> <Eigen/Core> <fmt/format.h> <vector> <string>)

# Measurements asserted as tests: the optimizers' targets on standard functions. Label
# "quality": run in the release presets; the sanitizer preset leaves them out (millions
# of evaluations of code the unit tests already run under the sanitizers).
add_executable(swarmbench_quality_tests test_optimizer_quality.cpp)
target_precompile_headers(swarmbench_quality_tests REUSE_FROM swarmbench_tests)
target_link_libraries(swarmbench_quality_tests PRIVATE swarmbench_algorithms swarmbench_scenarios swarmbench_test_options)
gtest_discover_tests(swarmbench_quality_tests DISCOVERY_TIMEOUT 120 PROPERTIES LABELS quality)

# The command line as a user meets it: exit codes, one-line errors, files left behind.
add_executable(swarmbench_cli_tests test_cli.cpp test_cli_experiments.cpp test_cli_reliability.cpp
               test_cli_reliability_files.cpp test_cli_reliability_runtime.cpp test_cli_reliability_specs.cpp
               test_export_ioh.cpp)
target_link_libraries(swarmbench_cli_tests PRIVATE swarmbench_experiments swarmbench_test_options)
add_dependencies(swarmbench_cli_tests swarmbench)
# Label "long", release only: the million-condition spec (0.2 s and 6 MB in release; under
# ASan 5 s and 570 MB, its own quarantine and shadow, past the bound the test asserts), and
# the tests that kill or interrupt runs (what they check is the processes' and the
# database's behaviour, over code the other CLI tests run under the sanitizers; 75 s there).
set(swarmbench_long_cli_tests "CliReliability.AMillionConditionsFitInLittleMemory:CliExperiments.AKillWhileGrowingLeavesTheOldDatabase:CliReliability.KillsAndTermsMidRunResumeToTheSameResults:CliExperiments.CtrlCStopsCleanlyWithEverythingFinishedStored")
gtest_discover_tests(swarmbench_cli_tests DISCOVERY_TIMEOUT 120 TEST_FILTER "-${swarmbench_long_cli_tests}")
gtest_discover_tests(swarmbench_cli_tests DISCOVERY_TIMEOUT 120 TEST_FILTER "${swarmbench_long_cli_tests}"
                     PROPERTIES LABELS long)
# Replaying shipped specs through the command line. Label "long": release presets only.
add_executable(swarmbench_replay_tests test_replay_shipped.cpp)
target_precompile_headers(swarmbench_replay_tests REUSE_FROM swarmbench_tests)
target_link_libraries(swarmbench_replay_tests PRIVATE swarmbench_experiments swarmbench_test_options)
add_dependencies(swarmbench_replay_tests swarmbench)
gtest_discover_tests(swarmbench_replay_tests DISCOVERY_TIMEOUT 120 PROPERTIES LABELS long)
# An independent audit of the world from results databases alone (the stress spec and a
# sample of the paper's problems, every algorithm, both modes): a Python script,
# standard library only. Label "long".
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME audit_trajectory
         COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/audit_trajectory.py $<TARGET_FILE:swarmbench>
                 ${CMAKE_CURRENT_BINARY_DIR}/audit)
set_tests_properties(audit_trajectory PROPERTIES LABELS long)
# The HTML report in headless chromium: every table and figure present and visible; the
# screenshot stays as the artefact, browser/report-screenshot.png. Label "long".
add_test(NAME browser_report
         COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/browser_report.py $<TARGET_FILE:swarmbench>
                 ${CMAKE_CURRENT_BINARY_DIR}/browser)
set_tests_properties(browser_report PROPERTIES LABELS long)
# The episode viewer (replay --html) in headless chromium: frame 20's robots equal the
# trajectory CSV's; the screenshot stays as the artefact, viewer/viewer-frame20.png.
add_test(NAME browser_viewer
         COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/browser_viewer.py $<TARGET_FILE:swarmbench>
                 ${CMAKE_CURRENT_BINARY_DIR}/viewer)
set_tests_properties(browser_viewer PROPERTIES LABELS long)
# An optimizer of one's own: the staged install, examples/custom-optimizer built against
# it and run, replayed and checked; plugins that break a rule caught. Label "long".
add_subdirectory(plugins)
add_test(NAME installed_plugin
         COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/installed_plugin.py ${PROJECT_BINARY_DIR}
                 ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/installed $<TARGET_FILE_DIR:test_plugin_other_abi>)
set_tests_properties(installed_plugin PROPERTIES LABELS long)
# docs/settings.md is `swarmbench settings --markdown`, so the docs cannot drift from the
# settings tables.
add_test(NAME docs_settings COMMAND ${CMAKE_COMMAND} "-DCOMMAND=$<TARGET_FILE:swarmbench>;settings;--markdown"
         -DDOC=${PROJECT_SOURCE_DIR}/docs/settings.md -P ${CMAKE_CURRENT_SOURCE_DIR}/generated_doc.cmake)
# The contract, over every registered algorithm (no list of names kept here).
add_test(NAME check_all_algorithms COMMAND swarmbench check --all)
# 13 s in release, 75 s under ASan, over the algorithms' code that the unit tests
# (Algorithms.*, PagmoRoster.*) run under the sanitizers. Label "long".
set_tests_properties(check_all_algorithms PROPERTIES LABELS long)
# Distributed sweeps under mpirun -np 3: the local run's values, kill -9 of any rank then
# a rerun. Label "long". A build without MPI checks instead that --mpi says so.
if(SWARMBENCH_HAVE_MPI)
  add_test(NAME mpi_sweep
           COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/mpi_sweep.py $<TARGET_FILE:swarmbench>
                   ${CMAKE_CURRENT_BINARY_DIR}/mpi)
  set_tests_properties(mpi_sweep PROPERTIES LABELS long)
  # A bad command line under mpirun is reported once, by rank 0 (a few seconds).
  add_test(NAME mpi_errors
           COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/mpi_errors.py $<TARGET_FILE:swarmbench>
                   ${CMAKE_CURRENT_BINARY_DIR}/mpi_errors)
else()
  add_test(NAME mpi_unavailable COMMAND swarmbench run ${PROJECT_SOURCE_DIR}/experiments/specs/fig6.toml --mpi)
  set_tests_properties(mpi_unavailable PROPERTIES PASS_REGULAR_EXPRESSION "--mpi: this build of swarmbench has no MPI")
endif()
# GCC 12 reports a false -Wrestrict inside std::string at -O3 (GCC bug 105651); with the
# precompiled header it also reports false -Wstringop-overflow and -Warray-bounds there,
# so the command-line tests do without it.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  set_source_files_properties(test_cli_experiments.cpp test_cli_reliability.cpp test_cli_reliability_files.cpp
                              test_cli_reliability_runtime.cpp test_cli_reliability_specs.cpp test_export_ioh.cpp
                              PROPERTIES COMPILE_OPTIONS -Wno-restrict)
endif()

# The Python package (python/) against the command line, with Debian's pytest: the
# module's API (tests/python), and examples/python as a user runs them (label "long":
# Table 1's 25 worlds x 2 runs and a sweep, 40 s).
if(TARGET swarmbench_python)
  set(swarmbench_python_env "PYTHONPATH=${SWARMBENCH_PYTHON_MODULE_DIR};SWARMBENCH_BIN=$<TARGET_FILE:swarmbench>"
      "SWARMBENCH_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
  add_test(NAME python_module COMMAND ${SWARMBENCH_PYTHON_EXECUTABLE} -m pytest -q -p no:cacheprovider
           ${CMAKE_CURRENT_SOURCE_DIR}/python)
  add_test(NAME python_examples COMMAND ${SWARMBENCH_PYTHON_EXECUTABLE} -m pytest -q -p no:cacheprovider
           ${CMAKE_CURRENT_SOURCE_DIR}/python_examples)
  set_tests_properties(python_module python_examples PROPERTIES ENVIRONMENT "${swarmbench_python_env}")
  set_tests_properties(python_examples PROPERTIES LABELS long)
endif()

# A fresh build has no timing data: ctest would start these last and wait on them alone.
# Their COST (about their seconds in release) starts them first, beside the short tests.
foreach(t audit_trajectory installed_plugin mpi_sweep python_examples browser_report browser_viewer check_all_algorithms)
  if(TEST ${t})
    set_tests_properties(${t} PROPERTIES COST 50)
  endif()
endforeach()
