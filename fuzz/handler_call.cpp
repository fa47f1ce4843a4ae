// Fuzzes the handler-call parser in both syntaxes (scenario calls, library templates with
// ?parameters): an input is refused at an offset inside it, or parsed; a parsed call prints to
// text that parses back to the same call.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "scenario/handler_call.hpp"

namespace {

void check(std::string_view text, midas::scenario::CallSyntax syntax) {
  using namespace midas::scenario;
  HandlerCall call;
  try {
    call = parse_handler_call(text, syntax);
  } catch (const HandlerCallError& e) {
    if (e.offset() > text.size()) std::abort();
    return;
  }
  std::string printed = print_handler_call(call);
  try {
    if (!(parse_handler_call(printed, syntax) == call)) std::abort();
  } catch (const HandlerCallError&) {
    std::abort();
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::string_view text(reinterpret_cast<const char*>(data), size);
  check(text, {});
  check(text, midas::scenario::CallSyntax{true});
  return 0;
}
