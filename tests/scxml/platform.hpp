#pragma once
// The platform functions the chart's scripts call (one per handler), as Qt's ECMAScript data
// model can reach C++: a QObject whose invokable method the functions call with their arguments
// as JSON. Each call is checked against midas's call of the same rank and answered with the
// result midas's handler gave, so that both runs see the same robot; the first call that differs
// stops the replay.
#include <QObject>
#include <QString>

#include <cstdint>
#include <string>
#include <vector>

#include "recorded_run.hpp"

namespace midas::scxml_check {

class Platform : public QObject {
  Q_OBJECT

 public:
  explicit Platform(const std::vector<CallSeen>& expected) : expected_(expected) {}

  void set_tick(std::uint64_t tick) { tick_ = tick; }
  const std::vector<CallSeen>& calls() const { return calls_; }
  // Empty while every call matched midas's; else what differed first.
  const std::string& divergence() const { return divergence_; }

  // `args` is the JSON text of the call's argument object; the answer the JSON text of its result.
  Q_INVOKABLE QString call(const QString& handler, const QString& args);

 private:
  const std::vector<CallSeen>& expected_;
  std::vector<CallSeen> calls_;
  std::uint64_t tick_ = 0;
  std::string divergence_;
};

// Where two calls differ ("" when `got` is `want` with some defaulted arguments left out).
std::string call_difference(const CallSeen& want, const CallSeen& got);
std::string call_text(const CallSeen& call);

}  // namespace midas::scxml_check
