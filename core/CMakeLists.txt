# core/: the world, perception, tabu memory, the step problem, the Optimizer contract,
# episodes and metrics. Knows nothing of the folders above it.
add_library(swarmbench_core
  atomic_file.cpp
  box_sweep.cpp
  broad_phase.cpp
  episode.cpp
  error.cpp
  evaluator.cpp
  geometry.cpp
  metrics.cpp
  perception.cpp
  planner.cpp
  random.cpp
  scratch_folder.cpp
  step_problem.cpp
  tabu.cpp
  trig.cpp
  world.cpp)
target_include_directories(swarmbench_core PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
                           $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/generated>
                           $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/swarmbench>)
target_link_libraries(swarmbench_core PUBLIC Eigen3::Eigen fmt::fmt PRIVATE Boost::headers swarmbench_sleef swarmbench_options)
