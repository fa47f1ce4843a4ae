// midas-net carries out the network commands itself (see network_handover.cpp for `midas`).
#include "cli/command.hpp"

namespace midas::cli {

void hand_over_to_network_program() {}

}  // namespace midas::cli
