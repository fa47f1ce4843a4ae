#include "platform.hpp"

namespace midas::scxml_check {

std::string call_text(const CallSeen& call) {
  return "tick " + std::to_string(call.tick) + " " + call.handler + "(" + call.args.dump() + ")";
}

std::string call_difference(const CallSeen& want, const CallSeen& got) {
  if (want.tick != got.tick || want.handler != got.handler) return "another call";
  // The chart passes the arguments the scenario writes; midas's trace has every parameter.
  for (const auto& [name, value] : got.args.items()) {
    auto it = want.args.find(name);
    if (it == want.args.end()) return "argument " + name + " that midas's call has not";
    if (*it != value) return "argument " + name + " = " + value.dump() + " instead of " + it->dump();
  }
  return {};
}

QString Platform::call(const QString& handler, const QString& args) {
  if (!divergence_.empty()) return QStringLiteral("null");
  CallSeen got{tick_, handler.toStdString(), nlohmann::json::parse(args.toStdString(), nullptr, false), nullptr};
  if (got.args.is_discarded() || !got.args.is_object()) got.args = nlohmann::json::object();
  calls_.push_back(got);
  const std::size_t n = calls_.size() - 1;
  if (n >= expected_.size()) {
    divergence_ = "call " + std::to_string(n + 1) + ": Qt calls " + call_text(got) + " after midas's last call";
    return QStringLiteral("null");
  }
  const CallSeen& want = expected_[n];
  if (std::string why = call_difference(want, got); !why.empty()) {
    divergence_ = "call " + std::to_string(n + 1) + ": midas calls " + call_text(want) + ", Qt calls " + call_text(got) +
                  " (" + why + ")";
    return QStringLiteral("null");
  }
  calls_.back().result = want.result;
  return QString::fromStdString(want.result.dump());
}

}  // namespace midas::scxml_check
