// swarmbench: the command-line entry point (cli/app.cpp holds the commands).
#include "cli/commands.hpp"

int main(int argc, char** argv) { return swarmbench::cli::run_command_line(argc, argv); }
