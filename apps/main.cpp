#include <iostream>

#include "apps/cli.h"

int main(int argc, char** argv) { return semloc::cli::Run(argc, argv, std::cout, std::cerr); }
