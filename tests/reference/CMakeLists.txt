# Test support shared with bench/: the step problem and World::advance as first written
# (the references the culled ones must equal bit for bit), and realistic step problems
# to measure them on.
add_library(swarmbench_reference STATIC reference_geometry.cpp reference_step_problem.cpp reference_world.cpp walked_step.cpp)
target_link_libraries(swarmbench_reference PUBLIC swarmbench_core swarmbench_scenarios PRIVATE swarmbench_options)
