# algorithms/: optimizers behind core's Optimizer contract, their parameters and registry.
add_library(swarmbench_algorithms aco.cpp baselines.cpp es.cpp hbmo.cpp orca.cpp orca_lp.cpp params.cpp pso.cpp registry.cpp sampling.cpp
            tabu_screen.cpp)
target_link_libraries(swarmbench_algorithms PUBLIC swarmbench_core PRIVATE swarmbench_options)
