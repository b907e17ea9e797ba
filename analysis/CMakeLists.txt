# analysis/: what is made from results alone: trajectory files, figures (later: tables,
# statistics, the report).
add_library(swarmbench_analysis episode_svg.cpp trajectory_csv.cpp)
target_link_libraries(swarmbench_analysis PUBLIC swarmbench_core PRIVATE swarmbench_options)
