# algorithms/: optimizers behind core's Optimizer contract, and their registry.
add_library(swarmbench_algorithms baselines.cpp registry.cpp)
target_link_libraries(swarmbench_algorithms PUBLIC swarmbench_core PRIVATE swarmbench_options)
