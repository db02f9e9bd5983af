// trainbridge: railway train-bridge dynamic interaction.
#include "cli/command_line.h"

int main(int argc, char** argv) { return tb::cli::runCommandLine(argc, argv); }
