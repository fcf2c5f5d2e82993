#include <iostream>

#include "apps/cli.h"
#include "core/process_tuning.h"

int main(int argc, char** argv) {
  semloc::KeepFreedMemoryForReuse();
  return semloc::cli::Run(argc, argv, std::cout, std::cerr);
}
