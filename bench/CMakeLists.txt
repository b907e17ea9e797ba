# bench/: measurements, not tests: the tables behind the test thresholds, the pagmo2
# comparison and the microbenchmarks (see BENCHMARKS.md).
add_executable(optimizer_targets optimizer_targets.cpp)
target_link_libraries(optimizer_targets PRIVATE swarmbench_algorithms swarmbench_scenarios swarmbench_options)

find_package(Pagmo REQUIRED)
add_executable(pagmo_comparison pagmo_comparison.cpp)
target_link_libraries(pagmo_comparison PRIVATE swarmbench_algorithms swarmbench_scenarios Pagmo::pagmo swarmbench_options)
if(SWARMBENCH_BUILD_TESTS)
  add_test(NAME pagmo_comparison COMMAND pagmo_comparison)
  set_tests_properties(pagmo_comparison PROPERTIES LABELS quality)
endif()

find_package(benchmark REQUIRED)
add_executable(micro micro.cpp)
target_link_libraries(micro PRIVATE swarmbench_algorithms swarmbench_reference benchmark::benchmark swarmbench_options)
add_executable(pagmo_step pagmo_step.cpp)
target_link_libraries(pagmo_step PRIVATE swarmbench_algorithms swarmbench_reference Pagmo::pagmo benchmark::benchmark
                      swarmbench_options)

add_executable(tabu_rules tabu_rules.cpp)
target_link_libraries(tabu_rules PRIVATE swarmbench_algorithms swarmbench_scenarios swarmbench_options)
