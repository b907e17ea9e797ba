# The step problem as first written, the reference the culled one must equal bit for
# bit; used by the tests and by bench/micro.
add_library(swarmbench_reference STATIC reference_step_problem.cpp)
target_link_libraries(swarmbench_reference PUBLIC swarmbench_core PRIVATE swarmbench_options)
