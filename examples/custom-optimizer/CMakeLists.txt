# An optimizer of your own as a swarmbench plugin, built out of the tree against an
# installed swarmbench:
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=<swarmbench's install prefix>
#   cmake --build build
#   swarmbench check de --plugin build/libcustom_de.so
#   swarmbench run table1-de.toml --plugin build/libcustom_de.so
cmake_minimum_required(VERSION 3.25)
project(custom_de LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(swarmbench 0.1 REQUIRED)
add_library(custom_de MODULE de_plugin.cpp)
target_link_libraries(custom_de PRIVATE swarmbench::swarmbench)
