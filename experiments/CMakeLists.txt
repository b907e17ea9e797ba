# experiments/: drives scenarios, algorithms and core: one episode (simulate), specs,
# the parallel runner and the results store.
file(GLOB SHIPPED_SPECS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/specs/*.toml)
list(SORT SHIPPED_SPECS)
swarmbench_embed(OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/shipped_specs.cpp FUNCTION shipped_specs FILES ${SHIPPED_SPECS})

add_library(swarmbench_experiments
  progress.cpp replay.cpp runner.cpp simulate.cpp spec.cpp sqlite.cpp store.cpp writer_lock.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/shipped_specs.cpp)
target_link_libraries(swarmbench_experiments
  PUBLIC swarmbench_core swarmbench_scenarios swarmbench_algorithms
  PRIVATE swarmbench_toml TBB::tbb SQLite::SQLite3 swarmbench_options)
# spec.cpp's types with external linkage hold types of its anonymous namespace, which
# GCC flags (-Wsubobject-linkage) once the file is included in a unity batch.
set_source_files_properties(spec.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
