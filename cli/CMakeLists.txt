# cli/: the swarmbench executable, above experiments/ and analysis/.
add_executable(swarmbench check_command.cpp experiment_commands.cpp main.cpp listings.cpp plugin_option.cpp replay_command.cpp simulate_command.cpp)
target_link_libraries(swarmbench PRIVATE swarmbench_experiments swarmbench_analysis CLI11::CLI11 swarmbench_options)
