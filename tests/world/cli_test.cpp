// `midas world show|problem|check` as a user runs them: pictures that are valid SVG and PNG, the
// problem on stdout or in a file, exit 2 with a located diagnostic for bad input.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>

#include "common/files.hpp"
#include "../support/cli_test.hpp"

namespace {

namespace fs = std::filesystem;

using Result = midas::testing::CliResult;
class WorldCli : public midas::testing::CliTest {};

const std::string kWorld = "examples/sam/world.yaml";

std::uint32_t big_endian(const std::string& s, std::size_t at) {
  std::uint32_t v = 0;
  for (std::size_t i = 0; i < 4; ++i) v = v << 8 | static_cast<unsigned char>(s.at(at + i));
  return v;
}

TEST_F(WorldCli, ShowWritesAnSvg) {
  Result r = midas("world show " + kWorld + " -o " + file("map.svg") + " --route pt1,pt5");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find("route pt1 -> pt5"), std::string::npos) << r.err;
  std::string svg = midas::read_file(file("map.svg"));
  EXPECT_EQ(svg.rfind("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"780\" height=\"540\"", 0), 0u);
  EXPECT_EQ(svg.substr(svg.size() - 7), "</svg>\n");
  for (const char* text : {">pt1</text>", ">pt5</text>", ">kitchen</text>", ">table</text>", "migralgine</text>"})
    EXPECT_NE(svg.find(text), std::string::npos) << text;
  EXPECT_NE(svg.find("stroke=\"#ff7800\""), std::string::npos);  // the route
  EXPECT_NE(svg.find("fill=\"#28aa3c\""), std::string::npos);    // open doors
  EXPECT_EQ(svg.find("fill=\"#8c501e\""), std::string::npos);    // and no closed one
  // The robot drawn where it is told (a circle of its radius, 0.35 m = 21 px, at (5, 4)).
  ASSERT_EQ(midas("world show " + kWorld + " -o " + file("moved.svg") + " --robot 5,4,0").status, 0);
  EXPECT_NE(midas::read_file(file("moved.svg")).find("<circle cx=\"330.0\" cy=\"270.0\" r=\"21.0\" fill=\"#008c8c\"/>"),
            std::string::npos);
  // Closing a door turns it brown. xmllint, if installed, would be the judge; count tags here.
  ASSERT_EQ(midas("world show " + kWorld + " -o " + file("shut.svg") + " --close living-door").status, 0);
  std::string shut = midas::read_file(file("shut.svg"));
  EXPECT_NE(shut.find("fill=\"#8c501e\""), std::string::npos);
  std::size_t opened = 0, closed = 0;
  for (std::size_t at = 0; (at = shut.find('<', at)) != std::string::npos; ++at)
    if (shut.compare(at, 2, "</") == 0) ++closed;
    else if (shut.compare(at, 2, "<?") != 0 && shut.find("/>", at) > shut.find('>', at)) ++opened;
  EXPECT_EQ(opened, closed);
}

TEST_F(WorldCli, ShowWritesAPng) {
  Result r = midas("world show " + kWorld + " -o " + file("map.png"));
  ASSERT_EQ(r.status, 0) << r.err;
  std::string png = midas::read_file(file("map.png"));
  ASSERT_GT(png.size(), 33u);
  EXPECT_EQ(png.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
  EXPECT_EQ(big_endian(png, 8), 13u);  // the IHDR chunk comes first
  EXPECT_EQ(png.substr(12, 4), "IHDR");
  EXPECT_EQ(big_endian(png, 16), 260u * 3);  // 3 pixels per cell
  EXPECT_EQ(big_endian(png, 20), 180u * 3);
  EXPECT_EQ(png.substr(png.size() - 8, 4), "IEND");
}

TEST_F(WorldCli, ShowRefusesBadOptions) {
  Result r = midas("world show " + kWorld + " -o " + file("map.gif"));
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("--output: error: the picture's file name should end in .svg or .png"), std::string::npos) << r.err;
  r = midas("world show " + kWorld + " -o " + file("map.svg") + " --route pt1,pt42");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("--route: error: unknown waypoint 'pt42' (known waypoints: pt1, pt2"), std::string::npos) << r.err;
  r = midas("world show " + kWorld + " -o " + file("map.svg") + " --robot 1,2");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("--robot: error: give the robot's pose as X,Y,THETA"), std::string::npos) << r.err;
  r = midas("world show " + kWorld + " -o " + file("map.svg") + " --route pt1,pt8 --close bathroom-door");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("no route from pt1 to pt8"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(file("map.svg")));
}

TEST_F(WorldCli, ProblemPrintsOrWritesAProblemThatPlans) {
  Result r = midas("world problem " + kWorld + " --goal 'bring migralgine to the person'");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("(define (problem bring-migralgine-to-the-person)"), std::string::npos);
  EXPECT_NE(r.out.find("(:goal (and (position migralgine pt5)))"), std::string::npos) << r.out;
  ASSERT_EQ(midas("world problem " + kWorld + " --goal 'bring migralgine to the person' -o " + file("p.pddl")).status, 0);
  EXPECT_EQ(midas::read_file(file("p.pddl")), r.out);
  Result plan = midas("plan examples/sam/domain.pddl " + file("p.pddl"));
  EXPECT_EQ(plan.status, 0) << plan.err;
  EXPECT_NE(plan.out.find("(move-mobile-base pt3 pt4 ptrt rotrt abm)"), std::string::npos) << plan.out;
  EXPECT_NE(plan.err.find("14 actions"), std::string::npos) << plan.err;
}

TEST_F(WorldCli, ProblemRefusesABadGoalWithExit2) {
  Result r = midas("world problem " + kWorld + " --goal 'bring aspirin to me' -o " + file("p.pddl"));
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err, "goal:1:7: error: I do not know 'aspirin'. I know the book, the glass of water and the migraine tablets.\n"
                   "  bring aspirin to me\n        ^\n");
  EXPECT_FALSE(fs::exists(file("p.pddl")));
  r = midas("world problem " + kWorld + " --goal 'bring migralgine to me' --close front-door");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("--close: error: unknown door 'front-door' (known doors: kitchen-door"), std::string::npos) << r.err;
}

TEST_F(WorldCli, WorldFileErrorsShowTheLine) {
  std::string bad = file("world.yaml");
  std::string text = midas::read_file(std::string(MIDAS_SOURCE_DIR) + "/" + kWorld);
  text.replace(text.find("  start: pt1"), 12, "  start: pt0");
  text.replace(text.find("map: map.yaml"), 13, "map: " + std::string(MIDAS_SOURCE_DIR) + "/examples/sam/map.yaml");
  midas::write_file_atomically(bad, text);
  Result r = midas("world check " + bad);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find(bad + ":8:10: error: unknown waypoint 'pt0' (known: pt1, pt2"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("\n    start: pt0\n           ^"), std::string::npos) << r.err;
}

TEST_F(WorldCli, CheckReportsPathsAndUnreachablePairs) {
  Result r = midas("world check " + kWorld);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("9 waypoints, 6 rooms, 6 doors (closed: none)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("  pt3 - pt4: "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("  pt2 - pt4 passes pt3"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("unreachable pairs (0)"), std::string::npos) << r.out;
  r = midas("world check " + kWorld + " --close bathroom-door");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("closed: bathroom-door"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("unreachable pairs (8):\n  pt1 - pt8\n"), std::string::npos) << r.out;
}

// The example's book lies deep on the shelf: check says the base moves closer to it.
TEST_F(WorldCli, CheckReportsItemsOutOfTheArmsReach) {
  Result r = midas("world check " + kWorld);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("out of the arm's reach (0.80 m) from pt6: book, 0.95 m away; the base moves 0.2"), std::string::npos)
      << r.out;
  EXPECT_EQ(r.out.find("migralgine, "), std::string::npos) << r.out;  // within reach
}

// The world file's faults: listed by check, and a bad one named at its line and column.
TEST_F(WorldCli, CheckReportsTheWorldFilesFaults) {
  std::string world = file("world.yaml");
  std::string text = midas::read_file(std::string(MIDAS_SOURCE_DIR) + "/" + kWorld);
  text.replace(text.find("map: map.yaml"), 13, "map: " + std::string(MIDAS_SOURCE_DIR) + "/examples/sam/map.yaml");
  int line = static_cast<int>(std::count(text.begin(), text.end(), '\n')) + 1;
  midas::write_file_atomically(world, text + "faults:\n  - door-closed=hall-door@12\n  - arm-fails\n");
  Result r = midas("world check " + world);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("faults injected in every run (2): door-closed=hall-door@12, arm-fails"), std::string::npos) << r.out;
  midas::write_file_atomically(world, text + "faults:\n  - arm-fails\n  - door-closed=garage@12\n");
  r = midas("world check " + world);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find(world + ":" + std::to_string(line + 2) + ":5: error: fault 'door-closed=garage@12': unknown door "
                                                                "'garage' (known: kitchen-door, "),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("\n    - door-closed=garage@12\n      ^"), std::string::npos) << r.err;
  EXPECT_EQ(r.out, "");  // nothing half-written
}

// ---- midas world query / turtle: the home graph (docs/home-graph.md).

TEST_F(WorldCli, QueryAnswersAsATable) {
  Result r = midas("world query examples/sam 'SELECT ?d ?t WHERE { ?d a home:Door ; home:openingTime ?t } ORDER BY ?d'");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out.rfind("?d                     ?t\nhome:bathroom-door     \"15\"^^xsd:integer\n", 0), 0u) << r.out;
  EXPECT_NE(r.out.find("home:living-door       \"15\"^^xsd:integer\n"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.substr(r.out.size() - 7), "6 rows\n");
  r = midas("world query examples/sam/world.yaml 'ASK { home:robot home:atWaypoint home:pt1 }'");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out, "yes\n");
}

TEST_F(WorldCli, MalformedQueryExits2WithItsPosition) {
  Result r = midas("world query examples/sam 'SELECT ?d WHERE { ?d a home:Door ] }'");
  EXPECT_EQ(r.status, 2);
  EXPECT_TRUE(r.out.empty());
  EXPECT_EQ(r.err.rfind("query:1:34: error: SPARQL: syntax error, unexpected ']'", 0), 0u) << r.err;
  EXPECT_NE(r.err.find("\n  SELECT ?d WHERE { ?d a home:Door ] }\n"), std::string::npos) << r.err;  // the line, then the caret
  r = midas("world query examples/sam 'SELECT ?d WHERE { ?d a nope:Door }'");
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err.rfind("query:1:24: error:", 0), 0u) << r.err;
}

TEST_F(WorldCli, TurtleIsReadBackByQuery) {
  Result r = midas("world turtle examples/sam -o " + file("world.ttl"));
  ASSERT_EQ(r.status, 0) << r.err;
  std::string ttl = midas::read_file(file("world.ttl"));
  EXPECT_NE(ttl.find("@prefix home: <urn:midas:home#> ."), std::string::npos);
  // A package directory with a world.ttl is read from it.
  fs::create_directories(dir_ / "pkg");
  midas::write_file_atomically((dir_ / "pkg" / "world.ttl").string(), ttl + "home:pt1 home:comment \"the dock\" .\n");
  r = midas("world query " + (dir_ / "pkg").string() + " 'SELECT ?c WHERE { home:pt1 home:comment ?c }'");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("\"the dock\""), std::string::npos) << r.out;
  // A Turtle home that names an unknown thing: exit 2, file:line:col.
  midas::write_file_atomically((dir_ / "pkg" / "world.ttl").string(),
                               "@prefix home: <urn:midas:home#> .\nhome:pt1 a home:Waypoint ; home:inRoom home:attic .\n");
  r = midas("world query " + (dir_ / "pkg").string() + " 'ASK { ?s ?p ?o }'");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("world.ttl:2:40: error: home:inRoom names home:attic, which is not declared a home:Room"),
            std::string::npos) << r.err;
}

}  // namespace
