# experiments/: drives scenarios, algorithms and core: one episode (simulate), specs,
# the parallel runner and the results store.
file(GLOB SHIPPED_SPECS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/specs/*.toml)
list(SORT SHIPPED_SPECS)
swarmbench_embed(OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/shipped_specs.cpp FUNCTION shipped_specs FILES ${SHIPPED_SPECS})

add_library(swarmbench_experiments
  contract_check.cpp progress.cpp replay.cpp run_columns.cpp runner.cpp simulate.cpp sqlite.cpp store.cpp
  store_extend.cpp store_rows.cpp task_codec.cpp trajectory_rows.cpp writer_lock.cpp
  # The spec, one file per job (docs/architecture.md).
  spec.cpp spec_canonical.cpp spec_conditions.cpp spec_grid.cpp spec_settings.cpp spec_toml.cpp spec_variants.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/shipped_specs.cpp)
target_link_libraries(swarmbench_experiments
  PUBLIC swarmbench_core swarmbench_scenarios swarmbench_algorithms
  PRIVATE swarmbench_toml TBB::tbb SQLite::SQLite3 cereal::cereal swarmbench_options)
# Distributed sweeps on MPI (Debian's OpenMPI) when the machine has it; without it,
# --mpi says that this build has none.
if(SWARMBENCH_MPI)
  find_package(MPI COMPONENTS CXX)
endif()
if(MPI_CXX_FOUND)
  target_sources(swarmbench_experiments PRIVATE mpi_runner.cpp)
  target_link_libraries(swarmbench_experiments PRIVATE MPI::MPI_CXX)
  message(STATUS "swarmbench: MPI ${MPI_CXX_VERSION} found; --mpi is available")
else()
  target_sources(swarmbench_experiments PRIVATE mpi_runner_none.cpp)
  message(STATUS "swarmbench: no MPI; --mpi will say so")
endif()
if(MPI_CXX_FOUND)
  set(SWARMBENCH_HAVE_MPI ON PARENT_SCOPE)
else()
  set(SWARMBENCH_HAVE_MPI OFF PARENT_SCOPE)
endif()
