// `midas version`: what this build is.
#include <iostream>

#include "cli/command.hpp"

namespace {
const midas::cli::Registrar reg{{"version", "Print the version of midas", [](CLI::App&) {
                                   return midas::cli::Runner([] {
                                     std::cout << "midas " << MIDAS_VERSION << "\n";
                                     return 0;
                                   });
                                 }, 1000}};
}
