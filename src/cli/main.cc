// polyaudit: main() is the command line.
#include "commands.h"

int main(int argc, char** argv) { return polyaudit::cli::run(argc, argv); }
