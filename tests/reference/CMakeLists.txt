# Test support shared with bench/: the step problem as first written (the reference the
# culled one must equal bit for bit) and realistic step problems to measure it on.
add_library(swarmbench_reference STATIC reference_step_problem.cpp walked_step.cpp)
target_link_libraries(swarmbench_reference PUBLIC swarmbench_core swarmbench_scenarios PRIVATE swarmbench_options)
