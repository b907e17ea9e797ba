# algorithms/: optimizers behind core's Optimizer contract, their parameters and registry.
add_library(swarmbench_algorithms aco.cpp baselines.cpp es.cpp hbmo.cpp orca.cpp orca_lp.cpp params.cpp plugin_loader.cpp pso.cpp registry.cpp sampling.cpp
            tabu_screen.cpp)
# Plugins: dlopen, and OpenSSL's SHA-256 for the file hash each run records.
find_package(OpenSSL REQUIRED COMPONENTS Crypto)
target_link_libraries(swarmbench_algorithms PUBLIC swarmbench_core PRIVATE OpenSSL::Crypto ${CMAKE_DL_LIBS} swarmbench_options)
