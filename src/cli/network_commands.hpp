#pragma once
// The network commands' names, summaries and places in `midas --help`: declared by midas-net,
// which carries them out, and by `midas`, which lists them and hands them over (network_handover.cpp).
namespace midas::cli::network_commands {

inline constexpr const char* kServeSummary =
    "Serve the web page: goals for the person, the live view for the engineer";
inline constexpr int kServeOrder = 60;
inline constexpr const char* kComponentSummary = "Serve simulated robot components over MQTT, for `midas run --broker`";
inline constexpr int kComponentOrder = 16;

}  // namespace midas::cli::network_commands
