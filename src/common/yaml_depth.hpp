#pragma once
// yaml-cpp recurses once per level of flow nesting ([ and {): the YAML readers refuse absurd
// depths before handing it the text.
#include <cstddef>
#include <optional>
#include <string_view>

namespace midas {

// The offset of the first bracket that opens a level deeper than `limit`, outside quotes and
// comments; nullopt when there is none.
std::optional<std::size_t> yaml_flow_too_deep(std::string_view text, int limit);

}  // namespace midas
