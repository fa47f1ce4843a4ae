// The home graph: typed answers to SPARQL, malformed queries at their line:col, Turtle read back to
// the same problem, and Turtle that is malformed or names unknown things refused at file:line:col.
#include <gtest/gtest.h>

#include <set>

#include "common/files.hpp"
#include "pddl/parser.hpp"
#include "world/binding.hpp"
#include "world/home_graph.hpp"
#include "world/world_file.hpp"

namespace midas::world {
namespace {

const std::string kSource = MIDAS_SOURCE_DIR;

const World& apartment() {
  static const World w = load_world(kSource + "/examples/sam/world.yaml");
  return w;
}

const HomeGraph& sam_graph() {
  static const HomeGraph g = HomeGraph::from_world(apartment());
  return g;
}

// Runs a query expected to fail and gives its one diagnostic.
Diagnostic query_error(const std::string& sparql) {
  try {
    sam_graph().query(sparql, "q");
  } catch (const InputError& e) {
    EXPECT_EQ(e.diagnostics().size(), 1u);
    return e.diagnostics().at(0);
  }
  ADD_FAILURE() << "no error for: " << sparql;
  return {};
}

TEST(HomeGraph, AnswersWithTypedTerms) {
  QueryResult r = sam_graph().query(
      "SELECT ?d ?t ?open ?s WHERE { ?d a home:Door ; home:openingTime ?t ; home:isOpen ?open .\n"
      "  OPTIONAL { ?d home:hasSensor ?s . FILTER (?s = true) } } ORDER BY ?d");
  ASSERT_EQ(r.variables, (std::vector<std::string>{"d", "t", "open", "s"}));
  ASSERT_EQ(r.rows.size(), apartment().doors.size());
  const auto& first = r.rows.front();
  EXPECT_EQ(first[0].kind, GraphTerm::Kind::Iri);
  EXPECT_EQ(first[0].name, "bathroom-door");  // ORDER BY: the first by IRI
  EXPECT_EQ(first[0].iri, "urn:midas:home#bathroom-door");
  EXPECT_EQ(first[1].kind, GraphTerm::Kind::Literal);
  EXPECT_EQ(first[1].datatype, "http://www.w3.org/2001/XMLSchema#integer");
  EXPECT_EQ(first[1].integer(), 15);
  EXPECT_EQ(first[2].text(), "\"true\"^^xsd:boolean");
  EXPECT_EQ(first[2].integer(), std::nullopt);
  EXPECT_EQ(first[3].kind, GraphTerm::Kind::Unbound);  // no door of SAM's has a sensor
  EXPECT_EQ(first[0].text(), "home:bathroom-door");
}

TEST(HomeGraph, WaypointCoordinatesAreDoubles) {
  QueryResult r = sam_graph().query("SELECT ?x ?y WHERE { home:pt2 home:x ?x ; home:y ?y }");
  ASSERT_EQ(r.rows.size(), 1u);
  EXPECT_EQ(r.rows[0][0].datatype, "http://www.w3.org/2001/XMLSchema#double");
  EXPECT_DOUBLE_EQ(std::stod(r.rows[0][0].name), 2.4);
  EXPECT_DOUBLE_EQ(std::stod(r.rows[0][1].name), 5.6);
}

TEST(HomeGraph, AskAndEmptyAnswers) {
  QueryResult yes = sam_graph().query("ASK { home:robot home:atWaypoint home:pt1 }");
  EXPECT_TRUE(yes.is_boolean);
  EXPECT_TRUE(yes.answer);
  EXPECT_FALSE(sam_graph().query("ASK { home:robot home:atWaypoint home:pt5 }").answer);
  QueryResult none = sam_graph().query("SELECT ?a ?b WHERE { ?a home:holds ?b }");
  EXPECT_TRUE(none.rows.empty());
  EXPECT_EQ(none.variables, (std::vector<std::string>{"a", "b"}));  // named even without rows
}

TEST(HomeGraph, RoutesFromTheMap) {
  // Each route of the path graph, both ways, with its drive time and the door it crosses.
  QueryResult r = sam_graph().query(
      "SELECT ?t ?d WHERE { ?r home:from home:pt3 ; home:to home:pt9 ; home:driveTime ?t ; home:throughDoor ?d }");
  ASSERT_EQ(r.rows.size(), 1u);
  EXPECT_EQ(r.rows[0][1].name, "hall-door");
  EXPECT_GT(r.rows[0][0].integer().value_or(0), 0);
  QueryResult back = sam_graph().query("SELECT ?t WHERE { ?r home:from home:pt9 ; home:to home:pt3 ; home:driveTime ?t }");
  ASSERT_EQ(back.rows.size(), 1u);
  EXPECT_EQ(back.rows[0][0].integer(), r.rows[0][0].integer());
}

TEST(HomeGraph, TheArmsNamedPosesFromTheList) {
  // Another arm than SAM's: its poses, as the world file lists them, with their roles.
  World w = apartment();
  w.robot.arm.poses = {{"folded", {"ptf", "rotf", {0.1, 0, 0.3}, {}}, {}},
                       {"pour", {"ptp", "rotp", {0.4, 0, 0.6}, {0, 0, 1.25}}, {}}};
  w.robot.arm.start = "pour";
  w.robot.arm.person_takes = "";
  HomeGraph g = HomeGraph::from_world(w);
  QueryResult r = g.query(
      "SELECT ?name ?pt ?r ?z ?yaw WHERE { home:robot home:hasPose ?p . ?p a home:ArmPose ; home:label ?name ;\n"
      "  home:posePosition ?pt ; home:poseRotation ?r . ?pt home:z ?z . ?r home:yaw ?yaw } ORDER BY ?name");
  ASSERT_EQ(r.rows.size(), 2u);
  EXPECT_EQ(r.rows[1][0].name, "pour");
  EXPECT_EQ(r.rows[1][1].name, "ptp");
  EXPECT_EQ(r.rows[1][2].name, "rotp");
  EXPECT_DOUBLE_EQ(std::stod(r.rows[1][3].name), 0.6);
  EXPECT_DOUBLE_EQ(std::stod(r.rows[1][4].name), 1.25);
  EXPECT_TRUE(g.query("ASK { home:pose.pour home:posePosition home:ptp ; home:role \"start\"^^xsd:string }").answer);
  EXPECT_TRUE(g.query("ASK { home:robot home:armPosition home:ptp ; home:armRotation home:rotp }").answer);  // it starts there
  EXPECT_FALSE(g.query("ASK { ?p home:role \"person_takes\"^^xsd:string }").answer);
  EXPECT_FALSE(g.query("ASK { ?p home:posePosition home:ptrh }").answer);  // none of SAM's
}

TEST(HomeGraph, MalformedQueriesAtTheirPosition) {
  Diagnostic d = query_error("SELECT ?d\nWHERE { ?d a home:Door ] }");
  EXPECT_EQ(d.where.file, "q");
  EXPECT_EQ(d.where.line, 2);
  EXPECT_EQ(d.where.column, 24);  // the ']'
  EXPECT_NE(d.message.find("unexpected ']'"), std::string::npos) << d.message;

  d = query_error("SELECT ?d WHERE { ?d a home:Door ");  // ends too early: where it ends
  EXPECT_EQ(d.where.line, 1);
  EXPECT_EQ(d.where.column, 33);

  d = query_error("SELECT ?d WHERE { ?d a foo:Door }");  // undeclared prefix: at the name
  EXPECT_EQ(d.where.line, 1);
  EXPECT_EQ(d.where.column, 24);
  EXPECT_NE(d.message.find("foo:Door"), std::string::npos) << d.message;

  d = query_error("SELECT ?d WHERE { ?d a home:Door } GARBAGE");
  EXPECT_EQ(d.where.column, 36);

  d = query_error("ASK { FILTER NOT (EXISTS { home:robot home:holds ?o }) }");  // an unread keyword: at its start
  EXPECT_EQ(d.where.column, 14);

  d = query_error("CONSTRUCT { ?s ?p ?o } WHERE { ?s ?p ?o }");
  EXPECT_NE(d.message.find("only SELECT and ASK"), std::string::npos) << d.message;

  // A remote service is not reached: there is no network in the graph.
  d = query_error("SELECT * WHERE { SERVICE <http://127.0.0.1:9/> { ?s ?p ?o } }");
  EXPECT_NE(d.message.find("SPARQL"), std::string::npos);
  // The graph answers again after errors.
  EXPECT_TRUE(sam_graph().query("ASK { home:robot a home:Robot }").answer);
}

TEST(HomeGraph, ThingsMayNotTakeTheRobotsName) {
  World w = apartment();
  w.items[0].name = "robot";
  EXPECT_THROW(HomeGraph::from_world(w), InputError);
}

// ---- Turtle

std::set<std::string> init_of(const HomeGraph& g) {
  static const pddl::Domain d = pddl::parse_domain(read_file(kSource + "/examples/sam/domain.pddl"), "domain.pddl");
  static const Binding b = load_binding(kSource + "/examples/sam/binding.yaml");
  pddl::Problem p = bind(d, g, b);
  std::set<std::string> out;
  for (const auto& a : p.init) out.insert(pddl::to_string(d, p, a));
  for (const auto& o : p.objects) out.insert(o.name + " - " + d.types[o.types.at(0)].name);
  for (const auto& [fv, v] : p.function_values) {
    std::string s = "(" + d.functions[fv.function].name;
    for (int o : fv.args) s += " " + p.objects[o].name;
    out.insert(s + ") = " + std::to_string(v));
  }
  return out;
}

TEST(HomeGraphTurtle, WrittenAndReadBackBindsTheSameProblem) {
  std::string ttl = sam_graph().turtle();
  HomeGraph back = HomeGraph::from_turtle(ttl, "sam.ttl");
  EXPECT_EQ(back.size(), sam_graph().size());
  std::set<std::string> want = init_of(sam_graph());
  EXPECT_EQ(init_of(back), want);
  EXPECT_TRUE(want.count("(mobile-base pt1 abm)"));
  // Types survive: a coordinate is still a double, a time still an integer.
  QueryResult r = back.query("SELECT ?x ?t WHERE { home:pt1 home:x ?x . home:kitchen-door home:openingTime ?t }");
  ASSERT_EQ(r.rows.size(), 1u);
  EXPECT_EQ(r.rows[0][0].datatype, "http://www.w3.org/2001/XMLSchema#double");
  EXPECT_EQ(r.rows[0][1].integer(), 15);
}

const char* kTiny =
    "@prefix home: <urn:midas:home#> .\n"                                  // 1
    "home:hall a home:Room .\n"                                            // 2
    "home:pt1 a home:Waypoint ; home:x 1.0 ; home:y 2.5e0 ; home:inRoom home:hall .\n"  // 3
    "home:robot a home:Robot ; home:atWaypoint home:pt1 ; home:gripperOpen false .\n";  // 4

TEST(HomeGraphTurtle, ASmallHomeWrittenByHand) {
  HomeGraph g = HomeGraph::from_turtle(kTiny, "tiny.ttl");
  EXPECT_EQ(g.size(), 8u);
  EXPECT_TRUE(g.query("ASK { home:robot home:atWaypoint home:pt1 }").answer);
  g.set_base_at("pt1");
  EXPECT_THROW(g.set_door_open("pt1", true), std::invalid_argument);
}

std::vector<Diagnostic> turtle_errors(const std::string& text) {
  try {
    HomeGraph::from_turtle(text, "bad.ttl");
  } catch (const InputError& e) {
    return e.diagnostics();
  }
  return {};
}

std::string dump(const std::vector<Diagnostic>& ds) {
  std::string s;
  for (const auto& d : ds) s += format_diagnostic(d) + "\n";
  return s;
}

bool has(const std::vector<Diagnostic>& ds, int line, int col, const std::string& part) {
  for (const auto& d : ds)
    if (d.where.file == "bad.ttl" && d.where.line == line && d.where.column == col &&
        d.message.find(part) != std::string::npos)
      return true;
  return false;
}

TEST(HomeGraphTurtle, SyntaxErrorAtLineAndColumn) {
  std::string text = std::string(kTiny) + "home:pt2 a home:Waypoint ; home:x 3.0 ] .\n";  // 5
  std::vector<Diagnostic> ds = turtle_errors(text);
  ASSERT_EQ(ds.size(), 1u) << dump(ds);
  EXPECT_EQ(ds[0].where.file, "bad.ttl");
  EXPECT_EQ(ds[0].where.line, 5);
  EXPECT_EQ(ds[0].where.column, 39) << dump(ds);  // the ']'
  EXPECT_NE(ds[0].message.find("Turtle"), std::string::npos);
}

TEST(HomeGraphTurtle, UnknownThingsAreListedTogether) {
  std::string text = std::string(kTiny) +
                     "home:pt2 a home:Waypiont .\n"                          // 5: unknown class
                     "home:pt1 home:colour \"red\" .\n"                      // 6: unknown property
                     "home:hall home:atWaypoint home:pt1 .\n"                // 7: a room has no waypoint
                     "home:robot home:holds home:teapot .\n"                 // 8: undeclared item
                     "home:robot home:startsAt home:hall .\n"                // 9: a room, not a waypoint
                     "home:pt1 home:theta \"north\" .\n"                     // 10: not a double
                     "home:robot home:gripperOpen true .\n"                  // 11: a second value
                     "home:kitchen-door a home:Door ; home:openingTime 2.5 .\n";  // 12: not an integer
  std::vector<Diagnostic> ds = turtle_errors(text);
  std::string all = dump(ds);
  EXPECT_TRUE(has(ds, 5, 12, "unknown class home:Waypiont")) << all;
  EXPECT_TRUE(has(ds, 6, 10, "unknown property home:colour")) << all;
  EXPECT_TRUE(has(ds, 7, 11, "home:atWaypoint is said of home:hall, which is a home:Room")) << all;
  EXPECT_TRUE(has(ds, 8, 23, "home:holds names home:teapot, which is not declared a home:Item")) << all;
  EXPECT_TRUE(has(ds, 9, 26, "names home:hall, which is not a home:Waypoint")) << all;
  EXPECT_TRUE(has(ds, 10, 22, "home:theta takes an xsd:double")) << all;
  EXPECT_TRUE(has(ds, 11, 12, "home:robot has a second home:gripperOpen")) << all;
  EXPECT_TRUE(has(ds, 12, 50, "home:openingTime takes an xsd:integer")) << all;
  EXPECT_EQ(ds.size(), 8u) << all;
}

TEST(HomeGraphTurtle, FileThatCannotBeRead) {
  EXPECT_THROW(HomeGraph::from_turtle_file(kSource + "/no/such/world.ttl"), InputError);
}

}  // namespace
}  // namespace midas::world
