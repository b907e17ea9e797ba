# algorithms/: optimizers behind core's Optimizer contract, their parameters and registry.
add_library(swarmbench_algorithms aco.cpp baselines.cpp es.cpp hbmo.cpp orca.cpp orca_lp.cpp params.cpp plugin_loader.cpp pso.cpp registry.cpp sampling.cpp
            tabu_screen.cpp
            pagmo_problem.cpp pagmo_roster.cpp pagmo_de.cpp pagmo_evolutionary.cpp pagmo_local.cpp pagmo_swarm.cpp)
# Plugins: dlopen, and OpenSSL's SHA-256 for the file hash each run records.
find_package(OpenSSL REQUIRED COMPONENTS Crypto)
# pagmo2 (Debian's libpagmo-dev): the pagmo-* searchers run its algorithms on our Evaluator.
find_package(Pagmo REQUIRED)
target_link_libraries(swarmbench_algorithms PUBLIC swarmbench_core PRIVATE OpenSSL::Crypto ${CMAKE_DL_LIBS} Pagmo::pagmo
                      swarmbench_options)
