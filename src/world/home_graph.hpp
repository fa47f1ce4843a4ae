#pragma once
// The home as an RDF graph (Redland, in memory): rooms, doors and their state, scenes, items, the
// person, the robot, the waypoints and the routes between them, in the vocabulary of
// docs/home-graph.md (namespace urn:midas:home#). Built from a world model (world.yaml) with its
// routes computed once from the map, or read from Turtle. SPARQL queries read it (the binding,
// binding.hpp, turns their rows into a PDDL problem); the supervisor writes what the robot observes
// through the named updates below, never through a fact built as text.
//
// A HomeGraph owns its Redland world, storage and model: graphs are independent and may be used
// from different threads, one thread per graph at a time.
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "common/diagnostic.hpp"
#include "world/connectivity.hpp"
#include "world/world_model.hpp"

namespace midas::world {

// The vocabulary's namespace. It names no host: nothing here is ever fetched.
inline constexpr std::string_view kHomeNamespace = "urn:midas:home#";

// One value of a query's row.
struct GraphTerm {
  enum class Kind { Unbound, Iri, Literal, Blank };
  Kind kind = Kind::Unbound;
  std::string iri;       // an IRI's full text
  std::string name;      // an IRI's local name (after the home namespace, else after its last # / :),
                         // a literal's lexical form, a blank node's label
  std::string datatype;  // a literal's datatype IRI (xsd:string for a plain literal)
  std::string language;  // a literal's language tag, if any

  // The literal's value when it is a whole number: an xsd:integer (or a type derived from it), or an
  // xsd:decimal, xsd:double or xsd:float whose value is integral. Nullopt otherwise.
  std::optional<std::int64_t> integer() const;
  // The term as a table shows it: home:w1, "15"^^xsd:integer, "abc", _:b1, or empty when unbound.
  std::string text() const;
};

struct QueryResult {
  std::vector<std::string> variables;        // in SELECT order, without '?'
  std::vector<std::vector<GraphTerm>> rows;  // each as long as `variables`
  bool is_boolean = false;                   // an ASK query: no variables, `answer` says
  bool answer = false;
};

class HomeGraph {
 public:
  // An empty graph.
  HomeGraph();
  ~HomeGraph();
  HomeGraph(HomeGraph&&) noexcept;
  HomeGraph& operator=(HomeGraph&&) noexcept;

  // The world model's home with the routes of `connectivity` (world::connect_waypoints: the
  // supervisor's, computed once with every door open, so that a closed door is a fact of the state,
  // not a change of the routes).
  static HomeGraph from_world(const World& world, const Connectivity& connectivity);
  // The same, with the routes planned here with every door open.
  static HomeGraph from_world(const World& world);
  // A home written in Turtle. Syntax errors and triples that do not fit the vocabulary (an unknown
  // class or property of the home namespace, a reference to something of the wrong kind or that is
  // not declared, a value of the wrong datatype) are reported together as InputError at
  // `file`:line:col.
  static HomeGraph from_turtle(std::string_view text, const std::string& file);
  static HomeGraph from_turtle_file(const std::string& path);

  // Runs a SPARQL SELECT or ASK query. The prefixes home:, rdf:, rdfs: and xsd: are declared. A
  // malformed query throws InputError at `name`:line:col (positions in `sparql`); an update or a
  // CONSTRUCT/DESCRIBE query is refused.
  QueryResult query(std::string_view sparql, const std::string& name = "query") const;

  // The graph as Turtle, with the home: prefix (what `midas world turtle` writes; from_turtle reads
  // it back).
  std::string turtle() const;
  std::size_t size() const;  // the number of triples

  // ---- Updates: what the robot observes, written by name. Each throws std::invalid_argument when
  // it names something the graph does not hold (a door, waypoint, item, ...) as that kind.

  // A door reported open or closed (a sensor, or the base that met it).
  void set_door_open(std::string_view door, bool open);
  // Whether the door can be opened as now believed: the world file's `openable`, or not once it
  // was found stuck (its motor ran, or the arm pulled, and it did not move); a door that cannot
  // be opened has its handle reachable from no waypoint.
  void set_door_openable(const World& world, std::string_view door, bool openable);
  // The base stands at a waypoint (any virtual waypoint is dropped with its links).
  void set_base_at(std::string_view waypoint);
  // The base stopped between two waypoints: a virtual waypoint (VirtualWaypoint::name) linked to the
  // ends by `links` (from it), with the doors whose handle it reaches. Replaces any earlier one.
  void set_base_between(const VirtualWaypoint& here);
  // The arm's pose: a position (PDDL point3D) and rotation (rotation3D) the graph knows.
  void set_arm_pose(std::string_view position, std::string_view rotation);
  // The gripper open or closed.
  void set_gripper_open(bool open);
  // The gripper holds this item (taken from wherever it lay), or nothing when `item` is empty.
  void set_holding(std::string_view item);
  // An item lies at a waypoint, on a scene when `scene` is not empty (the scene's waypoint).
  void set_item_at(std::string_view item, std::string_view waypoint, std::string_view scene = {});
  // The person has taken the item.
  void set_item_with_person(std::string_view item);
  // The item was looked for where the graph says it lies and not found: it lies nowhere known.
  void set_item_lost(std::string_view item);

  struct Impl;

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace midas::world
