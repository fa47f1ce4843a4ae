#include "supervisor/told_in_words.hpp"

#include <cctype>
#include <set>

namespace midas::supervisor {
namespace {

std::string capitalised(std::string s) {
  if (!s.empty()) s[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(s[0])));
  return s;
}

// A sentence that goes on after "; ": lower case but for "I" ("I am going", "please take").
std::string continued(std::string s) {
  bool is_i = s.size() > 1 && s[0] == 'I' && (s[1] == ' ' || s[1] == '\'');
  if (!s.empty() && !is_i) s[0] = static_cast<char>(std::tolower(static_cast<unsigned char>(s[0])));
  return s;
}

}  // namespace

std::string replan_told(const package::PersonText& person, std::string_view reason, const MissionPlan* before,
                        const MissionPlan& after) {
  std::set<std::string> said_before;
  if (before)
    for (const MissionPlan::Said& s : before->said) said_before.insert(s.person);
  std::string now;
  for (const MissionPlan::Said& s : after.said)
    if (!s.person.empty() && !said_before.count(s.person)) {
      now = s.person;
      break;
    }
  std::string why = capitalised(person.say(reason));
  if (why.empty()) why = "I have a new plan";
  // "why; what now", or "why; more. What now" when the reason has two parts already.
  const bool parted = why.find(';') != std::string::npos;
  std::string then = now.empty() ? std::string("I am trying again") : now;
  return why + (parted ? ". " + capitalised(then) : "; " + continued(then));
}

MissionPlan ToldInWords::worded(const MissionPlan& plan) const {
  MissionPlan out = plan;
  out.said.resize(out.plan.steps.size());
  for (std::size_t i = 0; i < out.said.size(); ++i) {
    if (!out.said[i].person.empty() || i >= out.steps.size()) continue;
    for (const auto& seq : out.scenario.sequences)
      if (const scenario::State* s = seq.find(out.steps.first_state(i)); s && !s->note.empty())
        out.said[i].person = capitalised(person_.say(s->note));
  }
  return out;
}

void ToldInWords::planned(const MissionPlan& plan) {
  last_ = worded(plan);
  planned_ = true;
  next_.planned(last_);
}

void ToldInWords::replanned(std::string_view reason, int attempt, const MissionPlan& plan) {
  MissionPlan p = worded(plan);
  p.told = replan_told(person_, reason, planned_ ? &last_ : nullptr, p);
  last_ = p;
  planned_ = true;
  next_.replanned(reason, attempt, last_);
  next_.message("display", last_.told, now_);
}

void ToldInWords::finished(const MissionReport& report) {
  MissionReport r = report;
  for (std::string& m : r.messages) m = person_.say(m);
  next_.finished(r);
}

void ToldInWords::message(std::string_view kind, std::string_view text, Duration time) {
  now_ = time;
  // DisplayAgentStatus's lines ("agent A in state S") name the state for the engineer: as they are.
  const bool agent_status = text.rfind("agent ", 0) == 0 && text.find(" in state ") != std::string_view::npos;
  if (kind != "display" || agent_status) return next_.message(kind, text, time);
  next_.message(kind, person_.say(text), time);
}

}  // namespace midas::supervisor
