# scenarios/: random and paper worlds, and scenario files.
add_library(swarmbench_scenarios generator.cpp paper_problems.cpp scenario_file.cpp standard_functions.cpp toml_text.cpp)
target_link_libraries(swarmbench_scenarios PUBLIC swarmbench_core PRIVATE swarmbench_toml swarmbench_options)
