# experiments/: drives scenarios, algorithms and core (later: specs, the parallel
# runner and the results store).
add_library(swarmbench_experiments simulate.cpp)
target_link_libraries(swarmbench_experiments PUBLIC swarmbench_core swarmbench_scenarios swarmbench_algorithms PRIVATE swarmbench_options)
