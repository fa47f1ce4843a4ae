#include "package/robot_package.hpp"

#include <algorithm>
#include <cctype>
#include <set>

#include <unistd.h>

#include "common/files.hpp"
#include "exec/registry.hpp"
#include "package/typed_problem.hpp"
#include "pddl/parser.hpp"
#include "robot/sim_spec.hpp"
#include "world/connectivity.hpp"
#include "world/world_file.hpp"
#include "package/request_text.hpp"

namespace midas::package {
namespace {

std::string quoted(std::string_view s) { return "'" + std::string(s) + "'"; }

using text::lower;

// Runs `read`, keeping its problems instead of stopping at them.
template <class F>
void reading(std::vector<Diagnostic>& problems, F&& read) {
  try {
    read();
  } catch (const InputError& e) {
    problems.insert(problems.end(), e.diagnostics().begin(), e.diagnostics().end());
  }
}

// Every handler call and event a library's blocks and operators use, with where.
struct LibraryUse {
  std::vector<const scenario::HandlerCall*> calls;
  std::vector<std::pair<std::string, SourceLocation>> events;
};

void use_block(const translate::StateBlock& b, LibraryUse& u) {
  for (const auto* list : {&b.on_entry, &b.on_do, &b.on_exit})
    for (const auto& c : *list) u.calls.push_back(&c);
  for (const scenario::Trigger& t : b.triggers) {
    if (t.kind == scenario::Trigger::Kind::Event) u.events.emplace_back(t.event, t.where);
    else u.calls.push_back(&t.condition);
    for (const auto& c : t.actions) u.calls.push_back(&c);
  }
}

LibraryUse library_use(const translate::HandlerLibrary& lib) {
  LibraryUse u;
  use_block(lib.emergency, u);
  use_block(lib.completed, u);
  use_block(lib.failed, u);
  for (const translate::OperatorHandlers& op : lib.operators)
    for (const translate::Stage& s : op.stages) {
      for (const auto* list : {&s.on_entry, &s.on_do, &s.on_exit, &s.on_completion, &s.on_failure})
        for (const auto& c : *list) u.calls.push_back(&c);
      for (const auto& c : s.failure_conditions) u.calls.push_back(&c);
      if (s.completion_condition) u.calls.push_back(&*s.completion_condition);
      if (!s.completion_event.empty()) u.events.emplace_back(s.completion_event, s.where);
      for (const auto& e : s.failure_events) u.events.emplace_back(e, s.where);
    }
  return u;
}

}  // namespace

RobotPackage load_robot_package(const std::string& dir) {
  RobotPackage p;
  p.dir = dir;
  std::vector<Diagnostic> problems;
  p.domain_file = dir + "/domain.pddl";
  reading(problems, [&] {
    p.domain_text = read_file(p.domain_file);
    p.domain = pddl::parse_domain(p.domain_text, p.domain_file);
  });
  reading(problems, [&] {
    std::string file = dir + "/handlers.yaml";
    p.library = translate::read_handler_library(read_file(file), file);
  });
  reading(problems, [&] {
    std::string file = dir + "/robot.yaml";
    p.robot = robot::read_robot_description(read_file(file), file);
  });
  reading(problems, [&] { p.world = world::load_world(dir + "/world.yaml"); });
  reading(problems, [&] {
    std::string file = dir + "/requests.yaml";
    p.requests = read_requests(read_file(file), file);
  });
  reading(problems, [&] { p.binding = world::load_binding(dir + "/binding.yaml"); });
  // words.yaml may be left out: the person then reads the objects' labels and the states' notes.
  if (std::string file = dir + "/words.yaml"; ::access(file.c_str(), F_OK) == 0)
    reading(problems, [&] { p.words = read_words(read_file(file), file); });
  if (!problems.empty()) throw InputError(std::move(problems));
  return p;
}

pddl::Problem bound_problem(const RobotPackage& package, const world::HomeGraph& graph, const std::string& goal) {
  return with_goal(package.domain, world::bind(package.domain, graph, package.binding), goal);
}

pddl::Problem home_problem(const RobotPackage& package, const std::string& goal) {
  return bound_problem(package, world::HomeGraph::from_world(package.world, world::Connectivity{}), goal);
}

RequestProblem request_problem(const RobotPackage& package, const world::HomeGraph& graph, std::string_view request) {
  RequestProblem out;
  out.request = understand(package.requests, request, slot_values(package, home_problem(package, "(and)")),
                           home_values(package));
  out.problem = bound_problem(package, graph, out.request.goal);
  out.problem.name = out.request.problem_name;
  return out;
}

std::map<std::string, std::vector<std::string>, std::less<>> objects_by_type(const pddl::Domain& domain,
                                                                             const pddl::Problem& problem) {
  std::map<std::string, std::vector<std::string>, std::less<>> out;
  for (std::size_t t = 0; t < domain.types.size(); ++t) {
    std::vector<std::string>& names = out[domain.types[t].name];
    for (const pddl::TypedName& o : problem.objects)
      if (domain.fits(o.types, {static_cast<int>(t)})) names.push_back(o.name);
  }
  return out;
}

SlotValues slot_values(const RobotPackage& package, const pddl::Problem& problem) {
  SlotValues out;
  for (const auto& [type, objects] : objects_by_type(package.domain, problem))
    for (const std::string& o : objects) {
      Nameable n{o, {lower(o)}, {}, {}};
      const world::Item* item = package.world.item(o);
      if (item && !item->label.empty() && lower(item->label) != lower(o)) n.names.push_back(lower(item->label));
      // The person's words (words.yaml) name it too, and say it in messages.
      n.said = package.words.object(o, item ? item->label : "");
      if (lower(n.said) != lower(o)) n.names.push_back(lower(n.said));
      // A piece of furniture is named by its room too ("the kitchen"): asked back when the room
      // holds several.
      if (const world::Scene* s = package.world.scene(o); s && !s->room.empty()) n.aliases.push_back(lower(s->room));
      out[type].push_back(std::move(n));
    }
  return out;
}

HomeValues home_values(const RobotPackage& package) {
  HomeValues out;
  if (!package.world.person.waypoint.empty()) out["person"] = package.world.person.waypoint;
  return out;
}

std::vector<Diagnostic> check_robot_package(const RobotPackage& p) {
  std::vector<Diagnostic> out;
  const robot::RobotDescription& robot = p.robot;
  const std::string lib_file = p.library.file.empty() ? std::string("handlers.yaml") : p.library.file;

  // The simulation keys of robot.yaml: what `midas run` builds its simulated components from.
  for (Diagnostic& d : robot::check_simulation(robot)) out.push_back(std::move(d));

  // The words: operators of the domain, their own parameters; objects of the home (below).
  for (Diagnostic& d : check_words(p.words, p.domain)) out.push_back(std::move(d));

  // Operators: each one of the domain has handlers, and the library describes no other.
  for (const pddl::Action& a : p.domain.actions)
    if (!p.library.find(lower(a.name)))
      out.push_back({a.where, "operator " + quoted(a.name) + " of the domain has no handlers in " + lib_file});
  for (const translate::OperatorHandlers& op : p.library.operators)
    if (std::none_of(p.domain.actions.begin(), p.domain.actions.end(),
                     [&](const pddl::Action& a) { return lower(a.name) == op.name; }))
      out.push_back({op.where, "handlers for " + quoted(op.name) + ", which is no operator of " + p.domain_file});

  // Calls: each handler is a command's, a latch's or the executor's own.
  exec::HandlerRegistry builtins = exec::HandlerRegistry::with_builtins();
  LibraryUse use = library_use(p.library);
  std::set<std::string> robot_handlers;
  for (const std::string& h : robot.handler_names()) robot_handlers.insert(h);
  for (const scenario::HandlerCall* c : use.calls)
    if (!robot_handlers.count(c->handler) && !builtins.find(c->handler))
      out.push_back({c->where, "handler " + quoted(c->handler) + " is no command or latch of " + robot.file +
                                   " and no built-in of the executor"});
  // Events: each is sent by a component.
  for (const auto& [event, where] : use.events)
    if (!robot.event(event))
      out.push_back({where, "event " + quoted(event) + " is sent by no component of " + robot.file});

  // Command arguments of a PDDL type: the domain declares it.
  for (const robot::ComponentSpec& c : robot.components)
    for (const robot::CommandSpec& cmd : c.commands)
      for (const robot::CommandArg& a : cmd.args)
        if (a.type.kind == robot::ArgType::Kind::Object && p.domain.find_type(a.type.pddl_type) < 0)
          out.push_back({a.where, "argument " + a.param + " of " + c.name + "." + cmd.verb + " has type " +
                                      quoted(a.type.pddl_type) + ", which " + p.domain_file + " does not declare"});

  // Requests: slot types the domain declares, goals that read once filled with the home's objects.
  for (const auto& [slot, type] : p.requests.slots)
    if (p.domain.find_type(type) < 0)
      out.push_back({p.requests.slot_where.at(slot),
                     "slot " + quoted(slot) + " has type " + quoted(type) + ", which " + p.domain_file + " does not declare"});
  pddl::Problem home;
  try {
    home = home_problem(p, "(and)");
  } catch (const InputError& e) {
    out.insert(out.end(), e.diagnostics().begin(), e.diagnostics().end());
    return out;
  }
  // Words for objects the home does not have are a typing slip: said of nothing.
  for (const auto& said : p.words.object_where)  // (a structured binding cannot be captured in C++17)
    if (std::none_of(home.objects.begin(), home.objects.end(),
                     [&](const pddl::TypedName& o) { return lower(o.name) == said.first; }))
      out.push_back({said.second, "words for " + quoted(said.first) + ", which is no object of the home"});
  // So are more names (requests.yaml's understand.names) for an object the home does not have.
  for (const auto& named : p.requests.language.name_where)
    if (std::none_of(home.objects.begin(), home.objects.end(),
                     [&](const pddl::TypedName& o) { return lower(o.name) == named.first; }))
      out.push_back({named.second, "names for " + quoted(named.first) + ", which is no object of the home"});
  SlotValues values = slot_values(p, home);
  HomeValues home_vals = home_values(p);
  for (const RequestTemplate& t : p.requests.requests) {
    std::map<std::string, std::string, std::less<>> sample(home_vals.begin(), home_vals.end());
    bool fillable = true;
    for (const auto& [slot, type] : p.requests.slots) {
      auto vs = values.find(type);
      if (vs == values.end() || vs->second.empty()) {
        if (t.goal.find("{" + slot + "}") != std::string::npos) fillable = false;
        continue;
      }
      sample[slot] = vs->second.front().object;
    }
    if (!fillable) {
      out.push_back({t.where, "request " + quoted(t.name) + " names a slot with no object in the home"});
      continue;
    }
    try {
      home_problem(p, fill_goal(t.goal, sample));
    } catch (const InputError& e) {
      for (const Diagnostic& d : e.diagnostics())
        out.push_back({t.goal_where, "the goal of request " + quoted(t.name) + " does not read: " + d.message});
    }
  }
  std::stable_sort(out.begin(), out.end(), [](const Diagnostic& a, const Diagnostic& b) {
    if (a.where.file != b.where.file) return a.where.file < b.where.file;
    return a.where.line != b.where.line ? a.where.line < b.where.line : a.where.column < b.where.column;
  });
  return out;
}

}  // namespace midas::package
