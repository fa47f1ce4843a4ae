#pragma once
// The handlers every scenario may call without any robot: messages, logging, assignment and
// arithmetic, comparisons for conditions, timers and internal events. docs/executor.md lists them.
#include "exec/registry.hpp"

namespace midas::exec {

void add_builtins(HandlerRegistry& registry);

}  // namespace midas::exec
