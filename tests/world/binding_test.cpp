// The binding: SAM's home graph through examples/sam/binding.yaml gives the problem of the golden
// file (objects, init, function values, as sets) at the start, and after the updates a replanning
// writes exactly the facts those updates change; a binding with faults is refused at its file
// positions.
#include <gtest/gtest.h>

#include <set>

#include "common/files.hpp"
#include "pddl/parser.hpp"
#include "world/binding.hpp"
#include "world/connectivity.hpp"
#include "world/home_graph.hpp"
#include "world/world_file.hpp"

namespace midas::world {
namespace {

const std::string kSource = MIDAS_SOURCE_DIR;

const pddl::Domain& sam() {
  static const pddl::Domain d = pddl::parse_domain(read_file(kSource + "/examples/sam/domain.pddl"), "domain.pddl");
  return d;
}

const World& apartment() {
  static const World w = load_world(kSource + "/examples/sam/world.yaml");
  return w;
}

// The supervisor's routes: every door open, so that a closed door is a fact, not a change of routes.
const Connectivity& routes() {
  static const Connectivity c = [] {
    RoutePlanner planner(apartment());
    return connect_waypoints(apartment(), planner, std::set<std::string>{});
  }();
  return c;
}

const Binding& sam_binding() {
  static const Binding b = load_binding(kSource + "/examples/sam/binding.yaml");
  return b;
}

struct Facts {
  std::set<std::string> objects, init, values;
};

Facts facts_of(const pddl::Problem& p) {
  const pddl::Domain& d = sam();
  Facts f;
  for (const auto& o : p.objects) {
    EXPECT_EQ(o.types.size(), 1u) << o.name;
    f.objects.insert(o.name + " - " + d.types[o.types.at(0)].name);
  }
  for (const auto& a : p.init) f.init.insert(pddl::to_string(d, p, a));
  for (const auto& [fv, v] : p.function_values) {
    std::string s = "(" + d.functions[fv.function].name;
    for (int o : fv.args) s += " " + p.objects[o].name;
    f.values.insert(s + ") = " + std::to_string(v));
  }
  return f;
}

// The golden problem of SAM's first request (tests/data/golden), as `midas run` wrote it.
Facts golden() {
  const std::string file = kSource + "/tests/data/golden/sam/bring-migralgine-to-the-person/problem.pddl";
  return facts_of(pddl::parse_problem(sam(), read_file(file), file));
}

// What `after` holds that `before` does not, and the other way round.
struct Change {
  std::set<std::string> added, removed;
};
Change change(const std::set<std::string>& before, const std::set<std::string>& after) {
  Change c;
  for (const auto& f : after)
    if (!before.count(f)) c.added.insert(f);
  for (const auto& f : before)
    if (!after.count(f)) c.removed.insert(f);
  return c;
}

void expect_same(const Facts& bound, const Facts& want) {
  EXPECT_EQ(bound.objects, want.objects);
  EXPECT_EQ(bound.init, want.init);
  EXPECT_EQ(bound.values, want.values);
}

TEST(Binding, SamInitialStateIsTheGoldenProblems) {
  HomeGraph g = HomeGraph::from_world(apartment(), routes());
  pddl::Problem p = bind(sam(), g, sam_binding());
  Facts f = facts_of(p);
  expect_same(f, golden());
  // Not vacuous: the seed's facts are there.
  EXPECT_TRUE(f.init.count("(mobile-base pt1 abm)"));
  EXPECT_TRUE(f.init.count("(in-scene migralgine table)"));
  EXPECT_TRUE(f.init.count("(not-clamp-open)"));
  EXPECT_FALSE(f.init.count("(clamp-open)"));
  EXPECT_TRUE(p.minimize_total_cost);
  EXPECT_EQ(p.domain_name, "sam");
  EXPECT_GT(f.values.size(), 10u);
}

TEST(Binding, AfterUpdatesOnlyTheirFactsChange) {
  HomeGraph g = HomeGraph::from_world(apartment(), routes());
  Facts before = facts_of(bind(sam(), g, sam_binding()));
  g.set_door_open("living-door", false);
  g.set_base_at("pt3");
  g.set_holding("migralgine");
  g.set_arm_pose("ptrt", "rotrt");
  g.set_gripper_open(false);
  g.set_item_with_person("book");
  Facts f = facts_of(bind(sam(), g, sam_binding()));
  EXPECT_EQ(f.objects, before.objects);
  EXPECT_EQ(f.values, before.values);
  Change c = change(before.init, f.init);
  EXPECT_EQ(c.added, (std::set<std::string>{"(door-closed living-door)", "(mobile-base pt3 abm)", "(arm-pose ptrt rotrt)",
                                            "(clamp-holds migralgine)", "(person-holds book)"}));
  EXPECT_EQ(c.removed,
            (std::set<std::string>{"(door-open living-door)", "(mobile-base pt1 abm)", "(arm-pose ptr3 rotr3)",
                                   "(position migralgine pt2)", "(in-scene migralgine table)",
                                   "(usr-selected-zone table migralgine)", "(position book pt6)", "(in-scene book shelf)",
                                   "(usr-selected-zone shelf book)", "(clamp-empty)"}));
}

TEST(Binding, BaseBetweenTwoWaypointsStandsOnAVirtualOne) {
  // The base stopped on pt3 -> pt4: a virtual waypoint with links to both ends.
  const Connection* leg = nullptr;
  for (const Connection& c : routes().paths)
    if (c.from == "pt3" && c.to == "pt4") leg = &c;
  ASSERT_NE(leg, nullptr);
  VirtualWaypoint here;
  here.links.push_back(Connection{"here", "pt3", 1.0, 5, {}, {}});
  int rest = drive_time(apartment(), leg->length_m - 1.0);
  here.links.push_back(Connection{"here", "pt4", leg->length_m - 1.0, rest, {}, {}});
  here.handles = {"kitchen-door"};
  HomeGraph g = HomeGraph::from_world(apartment(), routes());
  Facts before = facts_of(bind(sam(), g, sam_binding()));
  g.set_base_between(here);
  g.set_arm_pose("ptrt", "rotrt");
  g.set_item_lost("glass");  // looked for on the counter and not found
  Facts f = facts_of(bind(sam(), g, sam_binding()));
  Change objects = change(before.objects, f.objects), values = change(before.values, f.values);
  EXPECT_EQ(objects.added, (std::set<std::string>{"here - point2d"}));
  EXPECT_TRUE(objects.removed.empty());
  EXPECT_EQ(values.added, (std::set<std::string>{"(drive-time here pt3) = 5",
                                                 "(drive-time here pt4) = " + std::to_string(rest)}));
  EXPECT_TRUE(values.removed.empty());
  Change c = change(before.init, f.init);
  EXPECT_EQ(c.added, (std::set<std::string>{"(mobile-base here abm)", "(arm-pose ptrt rotrt)", "(path here pt3)",
                                            "(path here pt4)", "(door-handle kitchen-door here)"}));
  EXPECT_EQ(c.removed, (std::set<std::string>{"(mobile-base pt1 abm)", "(arm-pose ptr3 rotr3)", "(position glass pt7)",
                                              "(in-scene glass counter)", "(usr-selected-zone counter glass)"}));

  // Back on a waypoint of the map, the virtual one is gone with its links.
  g.set_base_at("pt4");
  Facts back = facts_of(bind(sam(), g, sam_binding()));
  EXPECT_FALSE(back.objects.count("here - point2d"));
  EXPECT_FALSE(back.values.count("(drive-time here pt3) = 5"));
  EXPECT_TRUE(back.init.count("(mobile-base pt4 abm)"));
}

TEST(Binding, UpdatesRefuseUnknownThings) {
  HomeGraph g = HomeGraph::from_world(apartment(), routes());
  EXPECT_THROW(g.set_door_open("garage-door", false), std::invalid_argument);
  EXPECT_THROW(g.set_door_open("pt1", false), std::invalid_argument);  // a waypoint, not a door
  EXPECT_THROW(g.set_base_at("table"), std::invalid_argument);
  EXPECT_THROW(g.set_holding("pt2"), std::invalid_argument);
  EXPECT_THROW(g.set_arm_pose("rotr1", "ptr1"), std::invalid_argument);
  EXPECT_THROW(g.set_item_at("glass", "pt7", "fridge"), std::invalid_argument);
  // Nothing half-written: the door and the base are as before.
  Facts f = facts_of(bind(sam(), g, sam_binding()));
  EXPECT_TRUE(f.init.count("(mobile-base pt1 abm)"));
  EXPECT_TRUE(f.init.count("(position glass pt7)"));
}

// ---- A faulty binding: every problem at once, at the query's position, with the row.

std::vector<Diagnostic> errors_of(const std::string& yaml) {
  HomeGraph g = HomeGraph::from_world(apartment(), routes());
  try {
    bind(sam(), g, parse_binding(yaml, "bad.yaml"));
  } catch (const InputError& e) {
    return e.diagnostics();
  }
  return {};
}

bool has(const std::vector<Diagnostic>& ds, int line, int col, const std::string& part) {
  for (const auto& d : ds)
    if (d.where.file == "bad.yaml" && d.where.line == line && d.where.column == col &&
        d.message.find(part) != std::string::npos)
      return true;
  return false;
}

std::string dump(const std::vector<Diagnostic>& ds) {
  std::string s;
  for (const auto& d : ds) s += format_diagnostic(d) + "\n";
  return s;
}

TEST(Binding, FaultsAreListedTogetherWithPositionsAndRows) {
  std::string yaml =
      "objects:\n"
      "  point2D: SELECT ?x WHERE { ?x a home:Waypoint }\n"
      "  door: SELECT ?x WHERE { ?x a home:Door }\n"
      "  robot: SELECT ?x WHERE { ?x a home:Robot }\n"                                     // 4: no such type
      "predicates:\n"
      "  door-open: SELECT ?d ?x WHERE { ?d a home:Door ; home:isOpen ?x }\n"              // 6: arity
      "  path: SELECT ?a ?b WHERE { ?r home:from ?a ; home:to ?b ; home:throughDoor ?b }\n"  // 7: no rows: fine
      "  door-closed: SELECT ?d WHERE { ?d home:isOpen ?d }\n"                              // 8: fine, no rows
      "  door-handle: SELECT ?pt ?d WHERE { ?d home:handleReachableFrom ?pt }\n"            // 9: wrong types
      "  flying: SELECT ?x WHERE { ?x a home:Door }\n"                                      // 10: undeclared
      "  person-at: SELECT ?pt WHERE { home:person home:servedAt ?pt\n"                    // 11: malformed
      "  position: SELECT ?o ?pt WHERE { ?o home:inScene ?s ; home:atWaypoint ?pt }\n"     // 12: no item objects
      "  clamp-open: SELECT ?x WHERE { ?x a home:Robot }\n"                                 // 13: nullary, not ASK
      "functions:\n"
      "  door-opening-time: SELECT ?d ?t WHERE { ?r home:throughDoor ?d ; home:driveTime ?t }\n"  // 15: twice
      "  drive-time: SELECT ?a ?b ?l WHERE { ?r home:from ?a ; home:to ?b ; home:length ?l }\n"  // 16: not whole
      "  total-cost: SELECT ?x WHERE { ?x a home:Door }\n";                                 // 17: refused
  std::vector<Diagnostic> ds = errors_of(yaml);
  std::string all = dump(ds);
  EXPECT_TRUE(has(ds, 4, 3, "no type 'robot'")) << all;
  EXPECT_TRUE(has(ds, 6, 14, "takes 1 argument(s)")) << all;
  EXPECT_TRUE(has(ds, 9, 16, "names 'pt3' of type point2d, but argument 1 is of type door")) << all;
  EXPECT_TRUE(has(ds, 10, 3, "no predicate 'flying'")) << all;
  // The '}' is missing: the error is where the query ends.
  EXPECT_TRUE(has(ds, 11, 14 + static_cast<int>(std::string("SELECT ?pt WHERE { home:person home:servedAt ?pt").size()),
                  "SPARQL")) << all;
  EXPECT_TRUE(has(ds, 12, 13, "'migralgine', which is not an object of the problem")) << all;
  EXPECT_TRUE(has(ds, 13, 15, "should be an ASK query")) << all;
  EXPECT_TRUE(has(ds, 15, 22, "a second value for the same arguments")) << all;
  EXPECT_TRUE(has(ds, 16, 15, "should be a non-negative whole number")) << all;
  EXPECT_TRUE(has(ds, 16, 15, "more problem(s) in its rows, not listed")) << all;  // 5 rows listed, then counted
  EXPECT_TRUE(has(ds, 17, 3, "total-cost")) << all;
  // The row is named with its values.
  EXPECT_NE(all.find("(?o = home:migralgine, ?pt = home:pt2)"), std::string::npos) << all;
}

TEST(Binding, MalformedQueryInABlockAtItsFilePosition) {
  std::string yaml =
      "predicates:\n"
      "  door-open: |\n"
      "    SELECT ?d WHERE {\n"
      "      ?d a home:Door ; home:isOpen true ]\n"  // line 4: the ']' at column 41
      "    }\n";
  std::vector<Diagnostic> ds = errors_of(yaml);
  ASSERT_EQ(ds.size(), 1u) << dump(ds);
  EXPECT_TRUE(has(ds, 4, 41, "unexpected ']'")) << dump(ds);
}

TEST(Binding, BadBindingFilesAreRefusedAtTheirPosition) {
  auto parse_errors = [](const std::string& yaml) {
    try {
      parse_binding(yaml, "bad.yaml");
    } catch (const InputError& e) {
      return e.diagnostics();
    }
    return std::vector<Diagnostic>{};
  };
  std::vector<Diagnostic> ds = parse_errors("objects:\n  point2D: [a, b]\nqueries:\n  x: y\n");
  std::string all = dump(ds);
  EXPECT_TRUE(has(ds, 2, 12, "should be the text of a SPARQL query")) << all;
  EXPECT_TRUE(has(ds, 3, 1, "unknown section 'queries'")) << all;
  ds = parse_errors("predicates:\n  path: ASK {}\n  path: ASK {}\n");
  EXPECT_TRUE(has(ds, 3, 3, "'path' is given twice")) << dump(ds);
  ds = parse_errors("objects: {point2D: \"SELECT\"\n");  // unclosed flow mapping
  ASSERT_EQ(ds.size(), 1u);
  EXPECT_NE(ds[0].message.find("YAML"), std::string::npos);
  ds = parse_errors("- just\n- a list\n");
  EXPECT_TRUE(has(ds, 1, 1, "a binding file is a YAML mapping")) << dump(ds);
  EXPECT_THROW(load_binding(kSource + "/no/such/binding.yaml"), InputError);
}

TEST(Binding, AnotherDomainWithConstants) {
  // A domain that is not SAM's: a constant, other predicates and arities. The constant comes
  // first among the objects, and a row may name it.
  pddl::Domain d = pddl::parse_domain(
      "(define (domain tray) (:requirements :strips :typing :action-costs)\n"
      " (:types place door thing)\n (:constants home-base - place)\n"
      " (:predicates (at ?p - place) (shut ?d - door) (dock ?p - place) (free))\n"
      " (:functions (cost ?a ?b - place) (total-cost))\n"
      " (:action go :parameters (?a ?b - place) :precondition (at ?a) :effect (and (at ?b) (not (at ?a)))))",
      "tray.pddl");
  std::string yaml =
      "objects:\n"
      "  place: SELECT ?x WHERE { ?x a home:Waypoint }\n"
      "  door: SELECT ?x WHERE { ?x a home:Door }\n"
      "predicates:\n"
      "  at: SELECT ?p WHERE { home:robot home:atWaypoint ?p }\n"
      "  shut: SELECT ?d WHERE { ?d home:isOpen false }\n"
      "  dock: SELECT ?p WHERE { BIND (home:home-base AS ?p) }\n"
      "  free: ASK { FILTER NOT (EXISTS { home:robot home:holds ?o }) }\n";
  HomeGraph g = HomeGraph::from_world(apartment(), routes());
  g.set_door_open("hall-door", false);
  pddl::Problem p;
  try {
    p = bind(d, g, parse_binding(yaml, "tray.yaml"));
  } catch (const InputError& e) {
    // Rasqal reads no EXISTS: the ASK of `free` is refused at its position, the rest is bound.
    ASSERT_EQ(e.diagnostics().size(), 1u) << e.format();
    EXPECT_EQ(e.diagnostics()[0].where.line, 8);
    EXPECT_EQ(e.diagnostics()[0].where.column, 22);  // NOT
    yaml.resize(yaml.find("  free:"));
    yaml += "  free: ASK { home:robot a home:Robot OPTIONAL { home:robot home:holds ?o } FILTER (!BOUND(?o)) }\n";
    p = bind(d, g, parse_binding(yaml, "tray.yaml"));
  }
  ASSERT_GE(p.objects.size(), 1u + apartment().waypoints.size() + apartment().doors.size());
  EXPECT_EQ(p.objects[0].name, "home-base");
  std::set<std::string> init;
  for (const auto& a : p.init) init.insert(pddl::to_string(d, p, a));
  EXPECT_EQ(init, (std::set<std::string>{"(at pt1)", "(shut hall-door)", "(dock home-base)", "(free)"}));
  EXPECT_EQ(p.domain_name, "tray");
}

}  // namespace
}  // namespace midas::world
