#include "world/home_graph.hpp"

#include <redland.h>

#include <algorithm>
#include <cctype>
#include <map>
#include <set>
#include <charconv>
#include <functional>
#include <cmath>
#include <stdexcept>
#include <unordered_map>

#include "common/files.hpp"
#include "world/home_vocabulary.hpp"

namespace midas::world {
namespace {

constexpr std::string_view kXsd = "http://www.w3.org/2001/XMLSchema#";
constexpr std::string_view kRdfType = "http://www.w3.org/1999/02/22-rdf-syntax-ns#type";
// Declared for every query on its first line, so that line numbers stay the query's own.
constexpr std::string_view kQueryPrefixes =
    "PREFIX home: <urn:midas:home#> PREFIX rdf: <http://www.w3.org/1999/02/22-rdf-syntax-ns#> "
    "PREFIX rdfs: <http://www.w3.org/2000/01/rdf-schema#> PREFIX xsd: <http://www.w3.org/2001/XMLSchema#> ";

const unsigned char* u(const std::string& s) { return reinterpret_cast<const unsigned char*>(s.c_str()); }
std::string str(const unsigned char* s) { return s ? reinterpret_cast<const char*>(s) : ""; }

std::string home_iri(std::string_view local) { return std::string(kHomeNamespace) + std::string(local); }

std::string local_name(const std::string& iri) {
  if (iri.rfind(kHomeNamespace, 0) == 0) return iri.substr(kHomeNamespace.size());
  std::size_t at = iri.find_last_of("#/:");
  return at == std::string::npos ? iri : iri.substr(at + 1);
}

// The shortest text that reads back as the same double, with an exponent, so that Turtle (which
// writes a number bare) reads it back as an xsd:double, not an integer or decimal: 5.3e0, 1e0.
std::string number(double v) {
  char buf[40];
  auto r = std::to_chars(buf, buf + sizeof buf - 3, v);
  std::string s(buf, r.ptr);
  if (s.find_first_of("eEn") == std::string::npos) s += "e0";  // (n: nan and inf are left as they are)
  return s;
}

struct LoggedError {
  std::string message;
  int line = -1;
  int column = -1;
};

}  // namespace

struct HomeGraph::Impl {
  librdf_world* world = nullptr;
  librdf_storage* storage = nullptr;
  librdf_model* model = nullptr;
  std::vector<LoggedError> errors;  // what Redland, rasqal and raptor reported since the last clear
  // Queries that ran, by their text (prefixes included), prepared for the next run: a binding
  // runs the same queries at every plan and replan.
  static constexpr std::size_t kPreparedQueries = 256;
  std::unordered_map<std::string, librdf_query*> prepared;

  Impl() {
    world = librdf_new_world();
    if (!world) throw std::runtime_error("home graph: cannot create a Redland world");
    librdf_world_set_logger(world, this, &Impl::log);
    librdf_world_open(world);
    // Balanced trees in memory, indexed by subject, predicate and object: a triple pattern is a
    // look-up. (The "hashes" storage encodes each triple and decodes it on every match, interning
    // its IRIs again: 8 times slower on SAM's binding; the "memory" list scans: 6 times slower.)
    storage = librdf_new_storage(world, "trees", "home", nullptr);
    if (storage) model = librdf_new_model(world, storage, nullptr);
    if (!model) {
      release();
      throw std::runtime_error("home graph: cannot create an in-memory Redland model");
    }
  }
  ~Impl() { release(); }
  void release() {
    for (auto& [text, q] : prepared) librdf_free_query(q);
    prepared.clear();
    if (model) librdf_free_model(model);
    if (storage) librdf_free_storage(storage);
    if (world) librdf_free_world(world);
    model = nullptr, storage = nullptr, world = nullptr;
  }

  static int log(void* self, librdf_log_message* m) {
    if (librdf_log_message_level(m) < LIBRDF_LOG_ERROR) return 1;  // warnings: not ours to print
    LoggedError e;
    if (const char* text = librdf_log_message_message(m)) e.message = text;
    if (raptor_locator* l = librdf_log_message_locator(m)) {
      e.line = raptor_locator_line(l);
      e.column = raptor_locator_column(l);
    }
    static_cast<Impl*>(self)->errors.push_back(std::move(e));
    return 1;
  }

  librdf_node* node(const std::string& iri) const { return librdf_new_node_from_uri_string(world, u(iri)); }
  librdf_node* home(std::string_view local) const { return node(home_iri(local)); }
  librdf_node* literal(const std::string& lexical, std::string_view datatype) const {
    librdf_uri* dt = librdf_new_uri(world, u(std::string(kXsd) + std::string(datatype)));
    librdf_node* n = librdf_new_node_from_typed_literal(world, u(lexical), nullptr, dt);
    librdf_free_uri(dt);
    return n;
  }
  librdf_node* boolean(bool v) const { return literal(v ? "true" : "false", "boolean"); }
  librdf_node* integer(long long v) const { return literal(std::to_string(v), "integer"); }
  librdf_node* real(double v) const { return literal(number(v), "double"); }
  librdf_node* text(const std::string& v) const { return literal(v, "string"); }

  // Adds a triple; the nodes become the model's.
  void add(librdf_node* s, librdf_node* p, librdf_node* o) {
    if (!s || !p || !o || librdf_model_add(model, s, p, o) != 0)
      throw std::runtime_error("home graph: cannot add a triple (out of memory?)");
  }
  void add(std::string_view s, std::string_view p, librdf_node* o) { add(home(s), home(p), o); }
  void link(std::string_view s, std::string_view p, std::string_view o) { add(home(s), home(p), home(o)); }
  void type(std::string_view s, std::string_view cls) { add(home(s), node(std::string(kRdfType)), home(cls)); }

  // Removes every triple (s p *) or, with `o`, (s p o). Nodes are borrowed.
  void remove(librdf_node* s, librdf_node* p, librdf_node* o = nullptr) {
    auto copy = [](librdf_node* n) { return n ? librdf_new_node_from_node(n) : nullptr; };
    librdf_statement* pattern = librdf_new_statement_from_nodes(world, copy(s), copy(p), copy(o));
    std::vector<librdf_statement*> found;
    librdf_stream* st = librdf_model_find_statements(model, pattern);
    for (; st && !librdf_stream_end(st); librdf_stream_next(st))
      found.push_back(librdf_new_statement_from_statement(librdf_stream_get_object(st)));
    if (st) librdf_free_stream(st);
    for (librdf_statement* f : found) {
      librdf_model_remove_statement(model, f);
      librdf_free_statement(f);
    }
    librdf_free_statement(pattern);
  }
  void remove(std::string_view s, std::string_view p) {
    librdf_node* sn = home(s);
    librdf_node* pn = home(p);
    remove(sn, pn);
    librdf_free_node(sn);
    librdf_free_node(pn);
  }
  // Every subject of (* p o), by full IRI.
  std::vector<std::string> subjects(librdf_node* p, librdf_node* o) const {
    std::vector<std::string> out;
    librdf_iterator* it = librdf_model_get_sources(model, p, o);
    for (; it && !librdf_iterator_end(it); librdf_iterator_next(it))
      if (librdf_node* n = static_cast<librdf_node*>(librdf_iterator_get_object(it)); n && librdf_node_is_resource(n))
        out.push_back(str(librdf_uri_as_string(librdf_node_get_uri(n))));
    if (it) librdf_free_iterator(it);
    return out;
  }

  // Whether the graph holds (s p o), by a pattern search (librdf_model_contains_statement said no
  // for every triple of the hashes storage).
  bool holds(librdf_node* s, librdf_node* p, librdf_node* o) const {
    librdf_statement* pattern = librdf_new_statement_from_nodes(world, s, p, o);
    if (!pattern) return false;
    librdf_stream* st = librdf_model_find_statements(model, pattern);
    bool yes = st && !librdf_stream_end(st);
    if (st) librdf_free_stream(st);
    librdf_free_statement(pattern);
    return yes;
  }
  bool is_a(std::string_view thing, std::string_view cls) const {
    return holds(home(thing), node(std::string(kRdfType)), home(cls));
  }
  void require(std::string_view thing, std::string_view cls, const char* what) const {
    if (!is_a(thing, cls))
      throw std::invalid_argument("home graph: '" + std::string(thing) + "' is not a " + what + " of the home");
  }
};

// ---- GraphTerm --------------------------------------------------------------------------------

std::optional<std::int64_t> GraphTerm::integer() const {
  if (kind != Kind::Literal) return std::nullopt;
  static const char* whole[] = {"integer", "long", "int", "short", "byte", "nonNegativeInteger", "positiveInteger",
                                "unsignedLong", "unsignedInt", "unsignedShort", "unsignedByte",
                                "nonPositiveInteger", "negativeInteger"};
  std::string_view dt = datatype;
  if (dt.rfind(kXsd, 0) != 0) return std::nullopt;
  dt.remove_prefix(kXsd.size());
  std::string_view v = name;
  while (!v.empty() && v.front() == ' ') v.remove_prefix(1);
  while (!v.empty() && v.back() == ' ') v.remove_suffix(1);
  if (!v.empty() && v.front() == '+') v.remove_prefix(1);
  for (const char* w : whole)
    if (dt == w) {
      std::int64_t out = 0;
      auto r = std::from_chars(v.data(), v.data() + v.size(), out);
      if (r.ec != std::errc() || r.ptr != v.data() + v.size()) return std::nullopt;
      return out;
    }
  if (dt == "decimal" || dt == "double" || dt == "float") {
    double d = 0;
    auto r = std::from_chars(v.data(), v.data() + v.size(), d);
    if (r.ec != std::errc() || r.ptr != v.data() + v.size() || !std::isfinite(d) || d != std::floor(d) ||
        std::fabs(d) > 9.0e15)
      return std::nullopt;
    return static_cast<std::int64_t>(d);
  }
  return std::nullopt;
}

std::string GraphTerm::text() const {
  switch (kind) {
    case Kind::Unbound: return "";
    case Kind::Iri: return iri.rfind(kHomeNamespace, 0) == 0 ? "home:" + name : "<" + iri + ">";
    case Kind::Blank: return "_:" + name;
    case Kind::Literal: break;
  }
  std::string out = "\"" + name + "\"";
  if (!language.empty()) return out + "@" + language;
  if (datatype == std::string(kXsd) + "string") return out;
  if (datatype.rfind(kXsd, 0) == 0) return out + "^^xsd:" + datatype.substr(kXsd.size());
  return out + "^^<" + datatype + ">";
}

// ---- HomeGraph --------------------------------------------------------------------------------

HomeGraph::HomeGraph() : impl_(std::make_unique<Impl>()) {}
HomeGraph::~HomeGraph() = default;
HomeGraph::HomeGraph(HomeGraph&&) noexcept = default;
HomeGraph& HomeGraph::operator=(HomeGraph&&) noexcept = default;

std::size_t HomeGraph::size() const {
  int n = librdf_model_size(impl_->model);
  return n < 0 ? 0 : static_cast<std::size_t>(n);
}

HomeGraph HomeGraph::from_world(const World& world) {
  RoutePlanner planner(world);
  return from_world(world, connect_waypoints(world, planner, std::set<std::string>{}));
}

HomeGraph HomeGraph::from_world(const World& w, const Connectivity& c) {
  // The robot and the person have IRIs of their own: a thing of the world file may not take them.
  std::vector<Diagnostic> clashes;
  auto reserved = [&](const std::string& name, const SourceLocation& where) {
    if (name == vocabulary::kRobot || name == vocabulary::kPerson)
      clashes.push_back({where, "the name '" + name + "' is the home graph's own (docs/home-graph.md): rename it"});
  };
  for (const Waypoint& p : w.waypoints) reserved(p.name, p.where);
  for (const Room& r : w.rooms) reserved(r.name, r.where);
  for (const Door& d : w.doors) reserved(d.name, d.where);
  for (const Scene& s : w.scenes) reserved(s.name, s.where);
  for (const Item& it : w.items) reserved(it.name, it.where);
  if (!clashes.empty()) throw InputError(std::move(clashes));

  HomeGraph g;
  Impl& m = *g.impl_;
  using namespace vocabulary;
  for (const Room& r : w.rooms) m.type(r.name, kRoom);
  for (const Waypoint& p : w.waypoints) {
    m.type(p.name, kWaypoint);
    m.add(p.name, kX, m.real(p.pose.at.x));
    m.add(p.name, kY, m.real(p.pose.at.y));
    m.add(p.name, kTheta, m.real(p.pose.theta));
    if (!p.room.empty()) m.link(p.name, kInRoom, p.room);
  }
  for (const Door& d : w.doors) {
    m.type(d.name, kDoor);
    for (const std::string& r : d.rooms) m.link(d.name, kJoins, r);
    m.add(d.name, kIsOpen, m.boolean(d.open));
    m.add(d.name, kHasSensor, m.boolean(d.sensor));
    m.add(d.name, kOpenable, m.boolean(d.openable));
    m.add(d.name, kHandleReach, m.real(d.handle_reach_m));
    // Action costs are whole numbers: the opening time in seconds, rounded up.
    m.add(d.name, kOpeningTime, m.integer(static_cast<long long>(std::ceil(d.opening_time_s - 1e-9))));
    for (const Waypoint& p : w.waypoints)
      if (reaches_handle(d, p.pose.at)) m.link(d.name, kHandleReachableFrom, p.name);
  }
  // Arm positions and rotations, each once (the loader checked that a shared name has one value).
  std::set<std::string> positions, rotations;
  auto pose = [&](const ArmPose& a) {
    if (!a.position.empty() && positions.insert(a.position).second) {
      m.type(a.position, kArmPosition);
      m.add(a.position, kX, m.real(a.xyz.x));
      m.add(a.position, kY, m.real(a.xyz.y));
      m.add(a.position, kZ, m.real(a.xyz.z));
    }
    if (!a.rotation.empty() && rotations.insert(a.rotation).second) {
      m.type(a.rotation, kArmRotation);
      m.add(a.rotation, kRoll, m.real(a.rpy.x));
      m.add(a.rotation, kPitch, m.real(a.rpy.y));
      m.add(a.rotation, kYaw, m.real(a.rpy.z));
    }
  };
  const ArmPoses& arm = w.robot.arm;
  for (const NamedArmPose& a : arm.poses) pose(a.pose);
  for (const Scene& s : w.scenes) {
    m.type(s.name, kScene);
    m.link(s.name, kAtWaypoint, s.waypoint);
    if (!s.room.empty()) m.link(s.name, kInRoom, s.room);
    pose(s.approach);
    m.link(s.name, kApproachPosition, s.approach.position);
    m.link(s.name, kApproachRotation, s.approach.rotation);
  }
  for (const Item& it : w.items) {
    m.type(it.name, kItem);
    m.add(it.name, kLabel, m.text(it.label.empty() ? it.name : it.label));
    if (!it.icon.empty()) m.add(it.name, kIcon, m.text(it.icon));
    pose(it.approach);
    m.link(it.name, kApproachPosition, it.approach.position);
    m.link(it.name, kApproachRotation, it.approach.rotation);
    if (!it.scene.empty()) m.link(it.name, kInScene, it.scene);
    if (!it.waypoint.empty()) m.link(it.name, kAtWaypoint, it.waypoint);
  }
  m.type(kPerson, kPersonClass);
  if (!w.person.name.empty()) m.add(kPerson, kLabel, m.text(w.person.name));
  if (!w.person.waypoint.empty()) m.link(kPerson, kServedAt, w.person.waypoint);

  const Robot& r = w.robot;
  m.type(kRobot, kRobotClass);
  m.link(kRobot, kStartsAt, r.start);
  m.link(kRobot, kAtWaypoint, r.start);
  if (!r.heading.empty()) {  // a domain without angles has none
    m.type(r.heading, kHeading);
    m.link(kRobot, kHeadingOf, r.heading);
  }
  m.add(kRobot, kSpeed, m.real(r.speed_m_s));
  m.add(kRobot, kReach, m.real(arm.reach_m));
  if (const ArmPose* start = arm.start_pose()) {
    m.link(kRobot, kCurrentArmPosition, start->position);
    m.link(kRobot, kCurrentArmRotation, start->rotation);
  }
  // The named poses, each with its roles (world.yaml's robot.arm.roles).
  for (const NamedArmPose& a : arm.poses) {
    std::string iri = pose_name(a.name);
    m.type(iri, kArmPose);
    m.add(iri, kLabel, m.text(a.name));
    m.link(iri, kPosePosition, a.pose.position);
    m.link(iri, kPoseRotation, a.pose.rotation);
    m.link(kRobot, kHasPose, iri);
    if (a.name == arm.start) m.add(iri, kRole, m.text("start"));
    if (a.name == arm.person_takes) m.add(iri, kRole, m.text("person_takes"));
  }
  m.add(kRobot, kGripperOpen, m.boolean(false));  // closed: empty, or on the item it holds
  if (!r.holding.empty()) m.link(kRobot, kHolds, r.holding);

  for (const Connection& p : c.paths) {
    std::string route = route_name(p.from, p.to);
    m.type(route, kRoute);
    m.link(route, kFrom, p.from);
    m.link(route, kTo, p.to);
    m.add(route, kLength, m.real(p.length_m));
    m.add(route, kDriveTime, m.integer(p.drive_time_s));
    if (!p.doors.empty()) m.link(route, kThroughDoor, p.doors.front());
  }
  return g;
}

// ---- Turtle ----------------------------------------------------------------------------------

namespace {

struct LineCol {
  int line = 1;
  int column = 1;
};

LineCol position_of(std::string_view text, std::size_t offset) {
  LineCol p;
  for (std::size_t i = 0; i < offset && i < text.size(); ++i) {
    if (text[i] == '\n') ++p.line, p.column = 1;
    else if ((static_cast<unsigned char>(text[i]) & 0xC0) != 0x80) ++p.column;  // count characters, not bytes
  }
  return p;
}

std::size_t line_start(std::string_view text, int line) {
  std::size_t at = 0;
  for (int l = 1; l < line && at < text.size(); ++l) {
    std::size_t nl = text.find('\n', at);
    if (nl == std::string_view::npos) return text.size();
    at = nl + 1;
  }
  return at;
}

// The smallest cut in [from, to] for which `fails` holds, when it holds at `to`: parsers fail on
// the same token in every prefix of the text that holds it, so `fails` is false, then true.
std::optional<std::size_t> shortest_failing(std::size_t from, std::size_t to,
                                            const std::function<bool(std::size_t)>& fails) {
  if (from > to || !fails(to)) return std::nullopt;
  while (from < to) {
    std::size_t mid = from + (to - from) / 2;
    if (fails(mid)) to = mid;
    else from = mid + 1;
  }
  return to;
}

}  // namespace

namespace {

// A triple as read, with the line raptor was on when it gave it.
struct ReadTriple {
  std::string subject;    // IRI, or "_:" + blank label
  std::string predicate;  // IRI
  GraphTerm object;
  int line = 0;
};

std::string term_key(const raptor_term* t) {
  if (!t) return "";
  if (t->type == RAPTOR_TERM_TYPE_URI) return str(raptor_uri_as_string(t->value.uri));
  if (t->type == RAPTOR_TERM_TYPE_BLANK) return "_:" + str(t->value.blank.string);
  return "";
}

GraphTerm graph_term(const raptor_term* t) {
  GraphTerm g;
  if (!t) return g;
  if (t->type == RAPTOR_TERM_TYPE_URI) {
    g.kind = GraphTerm::Kind::Iri;
    g.iri = str(raptor_uri_as_string(t->value.uri));
    g.name = local_name(g.iri);
  } else if (t->type == RAPTOR_TERM_TYPE_BLANK) {
    g.kind = GraphTerm::Kind::Blank;
    g.name = str(t->value.blank.string);
  } else if (t->type == RAPTOR_TERM_TYPE_LITERAL) {
    g.kind = GraphTerm::Kind::Literal;
    g.name.assign(reinterpret_cast<const char*>(t->value.literal.string), t->value.literal.string_len);
    g.language = t->value.literal.language ? str(t->value.literal.language) : "";
    g.datatype = t->value.literal.datatype ? str(raptor_uri_as_string(t->value.literal.datatype))
                 : g.language.empty()      ? std::string(kXsd) + "string"
                                           : "http://www.w3.org/1999/02/22-rdf-syntax-ns#langString";
  }
  return g;
}

struct TurtleRead {
  HomeGraph::Impl* graph = nullptr;
  raptor_parser* parser = nullptr;
  std::vector<ReadTriple> triples;
  bool keep = true;  // false: a trial parse, only its errors matter
  bool failed = false;
};

void on_statement(void* data, raptor_statement* st) {
  auto* r = static_cast<TurtleRead*>(data);
  if (!r->keep) return;
  ReadTriple t{term_key(st->subject), term_key(st->predicate), graph_term(st->object), 0};
  if (raptor_locator* l = raptor_parser_get_locator(r->parser)) t.line = raptor_locator_line(l);
  r->triples.push_back(std::move(t));
  if (librdf_model_add_statement(r->graph->model, st) != 0) r->failed = true;
}

// Parses `text` into the graph (unless `keep` is false); true when raptor reported no error.
bool parse_turtle(HomeGraph::Impl& m, std::string_view text, TurtleRead& r) {
  raptor_world* rw = librdf_world_get_raptor(m.world);
  r.graph = &m;
  r.parser = raptor_new_parser(rw, "turtle");
  if (!r.parser) throw std::runtime_error("home graph: no Turtle parser");
  raptor_parser_set_statement_handler(r.parser, &r, &on_statement);
  raptor_uri* base = raptor_new_uri(rw, u(std::string(kHomeNamespace)));
  m.errors.clear();
  raptor_parser_parse_start(r.parser, base);
  raptor_parser_parse_chunk(r.parser, reinterpret_cast<const unsigned char*>(text.data()), text.size(), 1);
  raptor_free_uri(base);
  raptor_free_parser(r.parser);
  r.parser = nullptr;
  return m.errors.empty();
}

// The column of `needle` on line `line` of `text` (its first, or with `last` its last, occurrence),
// or 1.
int column_on_line(std::string_view text, int line, std::string_view needle, bool last) {
  std::size_t from = line_start(text, line);
  std::size_t to = std::min(text.find('\n', from), text.size());
  std::string_view l = text.substr(from, to - from);
  std::size_t at = needle.empty() ? std::string_view::npos : last ? l.rfind(needle) : l.find(needle);
  if (at == std::string_view::npos) return 1;
  // A local name is shown from the start of its prefixed name (home:w1).
  auto name_char = [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '-' || c == '_' || c == ':';
  };
  if (at > 0 && l[at - 1] == ':')
    while (at > 0 && name_char(l[at - 1])) --at;
  return position_of(l, at).column;
}

std::string shown(const std::string& iri) {
  return iri.rfind(kHomeNamespace, 0) == 0 ? "home:" + local_name(iri) : "<" + iri + ">";
}

}  // namespace

HomeGraph HomeGraph::from_turtle_file(const std::string& path) { return from_turtle(read_file(path), path); }

HomeGraph HomeGraph::from_turtle(std::string_view text, const std::string& file) {
  HomeGraph g;
  Impl& m = *g.impl_;
  TurtleRead read;
  if (!parse_turtle(m, text, read) || read.failed) {
    LoggedError first = m.errors.empty() ? LoggedError{"cannot store the triples", -1, -1} : m.errors.front();
    int line = first.line > 0 ? first.line : 1, column = first.column > 0 ? first.column : 0;
    if (column == 0 && first.line > 0) {
      // Raptor gives the line, not the column: the error is at the end of the shortest prefix of
      // the line that fails with the same message.
      // A parser fails on the same token in every prefix that holds it, so the search halves.
      std::size_t from = line_start(text, line), to = std::min(text.find('\n', from), text.size());
      HomeGraph trial;
      auto same = [&](std::size_t cut) {
        TurtleRead t;
        t.keep = false;
        return !parse_turtle(*trial.impl_, text.substr(0, cut), t) && trial.impl_->errors.front().message == first.message &&
               trial.impl_->errors.front().line == line;
      };
      std::optional<std::size_t> cut = shortest_failing(from + 1, to, same);
      if (cut) column = position_of(text.substr(from), *cut - 1 - from).column;
    }
    throw InputError(Diagnostic{SourceLocation{file, line, std::max(column, 1)}, "Turtle: " + first.message});
  }
  m.errors.clear();

  // The vocabulary's rules (home_vocabulary.hpp): classes, properties, what they join.
  std::map<std::string, std::set<std::string>> classes;  // subject -> its home: classes
  const std::string type_iri(kRdfType);
  for (const ReadTriple& t : read.triples)
    if (t.predicate == type_iri && t.object.kind == GraphTerm::Kind::Iri && t.object.iri.rfind(kHomeNamespace, 0) == 0)
      classes[t.subject].insert(t.object.name);
  std::vector<Diagnostic> errors;
  auto report = [&](int line, std::string_view needle, bool last, std::string message) {
    errors.push_back({SourceLocation{file, line, column_on_line(text, line, needle, last)}, std::move(message)});
  };
  auto known_classes = [] {
    std::string s;
    for (const char* c : vocabulary::kClasses) s += (s.empty() ? "home:" : ", home:") + std::string(c);
    return s;
  };
  std::map<std::pair<std::string, std::string>, int> values;  // (subject, property) -> how many
  for (const ReadTriple& t : read.triples) {
    if (t.predicate == type_iri) {
      if (t.object.kind == GraphTerm::Kind::Iri && t.object.iri.rfind(kHomeNamespace, 0) == 0) {
        bool known = false;
        for (const char* c : vocabulary::kClasses) known = known || t.object.name == c;
        if (!known)
          report(t.line, t.object.name, true, "unknown class home:" + t.object.name + " (the vocabulary's: " + known_classes() + ")");
      }
      continue;
    }
    if (t.predicate.rfind(kHomeNamespace, 0) != 0) continue;  // rdfs:label and the like: not ours to judge
    std::string prop = local_name(t.predicate);
    const vocabulary::PropertySpec* spec = nullptr;
    for (const auto& p : vocabulary::kProperties)
      if (prop == p.name) spec = &p;
    if (!spec) {
      report(t.line, prop, false, "unknown property home:" + prop + " (docs/home-graph.md lists the vocabulary)");
      continue;
    }
    // The subject must be declared as one of the classes the property applies to.
    const std::set<std::string>& mine = classes[t.subject];
    std::string subject_name = t.subject.rfind("_:", 0) == 0 ? t.subject : local_name(t.subject);
    bool fits = false;
    std::string allowed = spec->subjects;
    for (std::size_t at = 0; at <= allowed.size();) {
      std::size_t bar = std::min(allowed.find('|', at), allowed.size());
      fits = fits || mine.count(allowed.substr(at, bar - at)) > 0;
      at = bar + 1;
    }
    if (!fits) {
      std::string is;
      for (const std::string& c : mine) is += (is.empty() ? "home:" : ", home:") + c;
      std::string want = "home:" + allowed;
      for (std::size_t k = 0; (k = want.find('|', k)) != std::string::npos; k += 9) want.replace(k, 1, " or home:");
      report(t.line, prop, false,
             "home:" + prop + " is said of " + shown(t.subject) + ", which is " +
                 (is.empty() ? std::string("not declared (no 'a home:...')") : "a " + is) + "; it applies to " + want);
    }
    if (spec->single && ++values[{t.subject, prop}] == 2)
      report(t.line, prop, false, shown(t.subject) + " has a second home:" + prop + " (it takes one)");
    // The value: a thing of the right class, or a literal of the right datatype.
    const std::string value = spec->value;
    bool is_class = !value.empty() && value[0] >= 'A' && value[0] <= 'Z';
    if (is_class) {
      if (t.object.kind == GraphTerm::Kind::Literal) {
        report(t.line, t.object.name, true, "home:" + prop + " names a home:" + value + ", not the literal \"" + t.object.name + "\"");
      } else {
        std::string key = t.object.kind == GraphTerm::Kind::Blank ? "_:" + t.object.name : t.object.iri;
        auto it = classes.find(key);
        if (it == classes.end() || !it->second.count(value))
          report(t.line, t.object.name, true,
                 "home:" + prop + " names " + (t.object.kind == GraphTerm::Kind::Blank ? key : shown(key)) + ", which is " +
                     (it == classes.end() ? std::string("not declared") : "not") + " a home:" + value);
      }
      continue;
    }
    bool ok = t.object.kind == GraphTerm::Kind::Literal;
    std::string dt = ok && t.object.datatype.rfind(kXsd, 0) == 0 ? t.object.datatype.substr(kXsd.size()) : "";
    if (ok) {
      if (value == "double") ok = dt == "double" || dt == "decimal" || dt == "integer" || dt == "float";
      else if (value == "string") ok = dt == "string" || !t.object.language.empty();
      else ok = dt == value;
      if (ok && value == "boolean") ok = t.object.name == "true" || t.object.name == "false";
      if (ok && value == "integer") ok = t.object.integer().has_value();
    }
    if (!ok)
      report(t.line, t.object.kind == GraphTerm::Kind::Literal ? t.object.name : prop, true,
             "home:" + prop + " takes an xsd:" + value + " (" +
                 (value == "boolean" ? "true or false"
                  : value == "integer" ? "a whole number such as 15"
                  : value == "double"  ? "a number such as 1.5"
                                       : "text in quotes") +
                 "), not " + (t.object.kind == GraphTerm::Kind::Literal ? t.object.text() : "a thing"));
  }
  if (!errors.empty()) {
    std::stable_sort(errors.begin(), errors.end(), [](const Diagnostic& a, const Diagnostic& b) {
      return a.where.line != b.where.line ? a.where.line < b.where.line : a.where.column < b.where.column;
    });
    throw InputError(std::move(errors));
  }
  return g;
}

// ---- Queries ----------------------------------------------------------------------------------


QueryResult HomeGraph::query(std::string_view sparql, const std::string& name) const {
  Impl& m = *impl_;
  const std::string full = std::string(kQueryPrefixes) + std::string(sparql);
  auto fail = [&](std::size_t offset_in_full, const std::string& message) -> QueryResult {
    LineCol at = position_of(full, offset_in_full);
    if (at.line == 1) at.column = std::max(1, at.column - static_cast<int>(kQueryPrefixes.size()));
    throw InputError(Diagnostic{SourceLocation{name, at.line, at.column}, "SPARQL: " + message});
  };
  m.errors.clear();
  // A query run before is parsed and prepared once: rerunning it only executes it again.
  auto cached = m.prepared.find(full);
  librdf_query* q = cached != m.prepared.end() ? cached->second : librdf_new_query(m.world, "sparql", nullptr, u(full), nullptr);
  librdf_query_results* r = q ? librdf_query_execute(q, m.model) : nullptr;
  if (!r || !m.errors.empty()) {
    if (r) librdf_free_query_results(r);
    if (cached != m.prepared.end()) m.prepared.erase(cached);
    if (q) librdf_free_query(q);
    LoggedError first = m.errors.empty() ? LoggedError{"the query cannot be run", -1, -1} : m.errors.front();
    // A query that ends too early is wrong where it ends.
    if (first.message.find("$end") != std::string::npos) {
      std::size_t end = full.find_last_not_of(" \t\r\n");
      return fail(end == std::string::npos ? full.size() : end + 1, first.message);
    }
    // Rasqal gives the line of a syntax error but not its column: the error is at the end of the
    // shortest prefix of the query that fails with the same message.
    rasqal_world* rw = librdf_world_get_rasqal(m.world);
    std::size_t from = first.line > 0 ? line_start(full, first.line) : 0;
    std::size_t to = first.line > 0 ? std::min(full.find('\n', from), full.size()) : full.size();
    if (first.line > 0 && to < full.size()) ++to;
    auto same = [&](std::size_t cut) {
      m.errors.clear();
      rasqal_query* rq = rasqal_new_query(rw, "sparql", nullptr);
      if (!rq) return false;
      std::string prefix = full.substr(0, cut);
      int failed = rasqal_query_prepare(rq, u(prefix), nullptr);
      rasqal_free_query(rq);
      return failed && !m.errors.empty() && m.errors.front().message == first.message;
    };
    std::optional<std::size_t> cut = shortest_failing(std::max(from, kQueryPrefixes.size()) + 1, to, same);
    std::size_t found = cut ? *cut - 1 : std::string::npos;
    m.errors.clear();
    if (found == std::string::npos) found = first.line > 0 ? std::max(from, kQueryPrefixes.size()) : kQueryPrefixes.size();
    // A message that quotes the token it is about ('G', "foo:Door") points at its first character.
    std::size_t open = first.message.find_first_of("'\"");
    std::size_t close = open == std::string::npos ? open : first.message.find(first.message[open], open + 1);
    if (close != std::string::npos && close > open + 1) {
      std::string token = first.message.substr(open + 1, close - open - 1);
      if (found + 1 >= token.size() && full.compare(found + 1 - token.size(), token.size(), token) == 0)
        found = found + 1 - token.size();
    } else {
      // Otherwise at the start of the word it ends in ("unexpected NOT").
      auto word = [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; };
      while (found > kQueryPrefixes.size() && word(full[found]) && word(full[found - 1])) --found;
    }
    return fail(found, first.message);
  }
  QueryResult out;
  if (librdf_query_results_is_boolean(r)) {
    out.is_boolean = true;
    out.answer = librdf_query_results_get_boolean(r) > 0;
  } else if (librdf_query_results_is_bindings(r)) {
    int n = librdf_query_results_get_bindings_count(r);
    for (int i = 0; i < n; ++i) out.variables.push_back(str(reinterpret_cast<const unsigned char*>(
        librdf_query_results_get_binding_name(r, i))));
    if (n == 0) {
      // No rows: Redland then names no variables; rasqal's parse of the query does.
      if (rasqal_query* rq = rasqal_new_query(librdf_world_get_rasqal(m.world), "sparql", nullptr)) {
        if (rasqal_query_prepare(rq, u(full), nullptr) == 0)
          if (raptor_sequence* vars = rasqal_query_get_bound_variable_sequence(rq))
            for (int i = 0; i < raptor_sequence_size(vars); ++i)
              if (auto* v = static_cast<rasqal_variable*>(raptor_sequence_get_at(vars, i)))
                out.variables.push_back(str(v->name));
        rasqal_free_query(rq);
      }
      m.errors.clear();
    }
    while (!librdf_query_results_finished(r)) {
      std::vector<GraphTerm> row(static_cast<std::size_t>(n));
      for (int i = 0; i < n; ++i) {
        librdf_node* v = librdf_query_results_get_binding_value(r, i);
        if (!v) continue;
        GraphTerm& t = row[static_cast<std::size_t>(i)];
        if (librdf_node_is_resource(v)) {
          t.kind = GraphTerm::Kind::Iri;
          t.iri = str(librdf_uri_as_string(librdf_node_get_uri(v)));
          t.name = local_name(t.iri);
        } else if (librdf_node_is_literal(v)) {
          t.kind = GraphTerm::Kind::Literal;
          size_t len = 0;
          const unsigned char* value = librdf_node_get_literal_value_as_counted_string(v, &len);
          t.name.assign(reinterpret_cast<const char*>(value), len);
          librdf_uri* dt = librdf_node_get_literal_value_datatype_uri(v);
          const char* lang = librdf_node_get_literal_value_language(v);
          t.language = lang ? lang : "";
          t.datatype = dt ? str(librdf_uri_as_string(dt))
                          : t.language.empty() ? std::string(kXsd) + "string"
                                               : "http://www.w3.org/1999/02/22-rdf-syntax-ns#langString";
        } else {
          t.kind = GraphTerm::Kind::Blank;
          t.name = str(librdf_node_get_blank_identifier(v));
        }
        librdf_free_node(v);
      }
      out.rows.push_back(std::move(row));
      librdf_query_results_next(r);
    }
  } else {
    librdf_free_query_results(r);
    if (cached != m.prepared.end()) m.prepared.erase(cached);
    librdf_free_query(q);
    return fail(kQueryPrefixes.size(), "only SELECT and ASK queries are answered (this one builds a graph)");
  }
  librdf_free_query_results(r);
  if (cached == m.prepared.end()) {
    if (m.prepared.size() < Impl::kPreparedQueries) m.prepared.emplace(full, q);
    else librdf_free_query(q);
  }
  m.errors.clear();
  return out;
}

std::string HomeGraph::turtle() const {
  Impl& m = *impl_;
  librdf_serializer* s = librdf_new_serializer(m.world, "turtle", nullptr, nullptr);
  if (!s) throw std::runtime_error("home graph: no Turtle serializer");
  librdf_uri* ns = librdf_new_uri(m.world, u(std::string(kHomeNamespace)));
  librdf_serializer_set_namespace(s, ns, "home");
  librdf_uri* xsd = librdf_new_uri(m.world, u(std::string(kXsd)));
  librdf_serializer_set_namespace(s, xsd, "xsd");
  unsigned char* text = librdf_serializer_serialize_model_to_string(s, nullptr, m.model);
  std::string out = str(text);
  if (text) librdf_free_memory(text);
  librdf_free_uri(xsd);
  librdf_free_uri(ns);
  librdf_free_serializer(s);
  return out;
}

// ---- Updates ----------------------------------------------------------------------------------

void HomeGraph::set_door_open(std::string_view door, bool open) {
  using namespace vocabulary;
  impl_->require(door, kDoor, "door");
  impl_->remove(door, kIsOpen);
  impl_->add(door, kIsOpen, impl_->boolean(open));
}

void HomeGraph::set_door_openable(const World& world, std::string_view door, bool openable) {
  using namespace vocabulary;
  impl_->require(door, kDoor, "door");
  const Door* d = world.door(door);
  const bool can = openable && d && d->openable;
  impl_->remove(door, kOpenable);
  impl_->add(door, kOpenable, impl_->boolean(can));
  impl_->remove(door, kHandleReachableFrom);
  if (can)
    for (const Waypoint& p : world.waypoints)
      if (reaches_handle(*d, p.pose.at)) impl_->link(door, kHandleReachableFrom, p.name);
}

namespace {
// Drops the virtual waypoints (home:isVirtual true) with their routes and handle links.
void drop_virtual(HomeGraph::Impl& m) {
  using namespace vocabulary;
  librdf_node* virt = m.home(kIsVirtual);
  librdf_node* yes = m.boolean(true);
  std::vector<std::string> gone = m.subjects(virt, yes);
  librdf_free_node(virt);
  librdf_free_node(yes);
  for (const std::string& iri : gone) {
    librdf_node* wp = m.node(iri);
    for (const char* p : {kFrom, kTo}) {
      librdf_node* pn = m.home(p);
      for (const std::string& route : m.subjects(pn, wp)) {
        librdf_node* rn = m.node(route);
        m.remove(rn, nullptr);
        librdf_free_node(rn);
      }
      librdf_free_node(pn);
    }
    librdf_node* handle = m.home(kHandleReachableFrom);
    for (const std::string& door : m.subjects(handle, wp)) {
      librdf_node* dn = m.node(door);
      m.remove(dn, handle, wp);
      librdf_free_node(dn);
    }
    librdf_free_node(handle);
    m.remove(wp, nullptr);
    librdf_free_node(wp);
  }
}
}  // namespace

void HomeGraph::set_base_at(std::string_view waypoint) {
  using namespace vocabulary;
  Impl& m = *impl_;
  m.require(waypoint, kWaypoint, "waypoint");
  // At a waypoint of the map, the virtual one the base stopped on is gone.
  if (!m.holds(m.home(waypoint), m.home(kIsVirtual), m.boolean(true))) drop_virtual(m);
  m.remove(kRobot, kAtWaypoint);
  m.link(kRobot, kAtWaypoint, waypoint);
}

void HomeGraph::set_base_between(const VirtualWaypoint& here) {
  using namespace vocabulary;
  Impl& m = *impl_;
  if (here.name.empty() || here.name == kRobot || here.name == kPerson ||
      here.name.find_first_of(" .<>\"{}|^`\\") != std::string::npos)
    throw std::invalid_argument("home graph: '" + here.name + "' cannot name a virtual waypoint");
  for (const Connection& l : here.links) {
    if (l.from != here.name && l.to != here.name)
      throw std::invalid_argument("home graph: a link of the virtual waypoint '" + here.name + "' goes from " +
                                  l.from + " to " + l.to);
    const std::string& other = l.from == here.name ? l.to : l.from;
    m.require(other, kWaypoint, "waypoint");
    for (const std::string& d : l.doors) m.require(d, kDoor, "door");
  }
  for (const std::string& d : here.handles) m.require(d, kDoor, "door");
  drop_virtual(m);
  if (m.is_a(here.name, kWaypoint))
    throw std::invalid_argument("home graph: the virtual waypoint's name '" + here.name + "' is a waypoint's");
  m.type(here.name, kWaypoint);
  m.add(here.name, kIsVirtual, m.boolean(true));
  for (const Connection& l : here.links) {
    std::string route = route_name(l.from, l.to);
    m.type(route, kRoute);
    m.link(route, kFrom, l.from);
    m.link(route, kTo, l.to);
    m.add(route, kLength, m.real(l.length_m));
    m.add(route, kDriveTime, m.integer(l.drive_time_s));
    if (!l.doors.empty()) m.link(route, kThroughDoor, l.doors.front());
  }
  for (const std::string& d : here.handles) m.link(d, kHandleReachableFrom, here.name);
  m.remove(kRobot, kAtWaypoint);
  m.link(kRobot, kAtWaypoint, here.name);
}

void HomeGraph::set_arm_pose(std::string_view position, std::string_view rotation) {
  using namespace vocabulary;
  impl_->require(position, kArmPosition, "arm position");
  impl_->require(rotation, kArmRotation, "arm rotation");
  impl_->remove(kRobot, kCurrentArmPosition);
  impl_->remove(kRobot, kCurrentArmRotation);
  impl_->link(kRobot, kCurrentArmPosition, position);
  impl_->link(kRobot, kCurrentArmRotation, rotation);
}

void HomeGraph::set_gripper_open(bool open) {
  using namespace vocabulary;
  impl_->remove(kRobot, kGripperOpen);
  impl_->add(kRobot, kGripperOpen, impl_->boolean(open));
}

namespace {
// Takes the item from wherever it lies: its scene, its waypoint, the gripper, the person's hand.
void unplace(HomeGraph::Impl& m, std::string_view item) {
  using namespace vocabulary;
  m.remove(item, kInScene);
  m.remove(item, kAtWaypoint);
  librdf_node* it = m.home(item);
  librdf_node* holds = m.home(kHolds);
  for (const char* who : {kRobot, kPerson}) {
    librdf_node* w = m.home(who);
    m.remove(w, holds, it);
    librdf_free_node(w);
  }
  librdf_free_node(holds);
  librdf_free_node(it);
}
}  // namespace

void HomeGraph::set_holding(std::string_view item) {
  using namespace vocabulary;
  if (!item.empty()) impl_->require(item, kItem, "item");
  impl_->remove(kRobot, kHolds);
  if (item.empty()) return;
  unplace(*impl_, item);
  impl_->link(kRobot, kHolds, item);
}

void HomeGraph::set_item_at(std::string_view item, std::string_view waypoint, std::string_view scene) {
  using namespace vocabulary;
  impl_->require(item, kItem, "item");
  impl_->require(waypoint, kWaypoint, "waypoint");
  if (!scene.empty()) impl_->require(scene, kScene, "scene");
  unplace(*impl_, item);
  impl_->link(item, kAtWaypoint, waypoint);
  if (!scene.empty()) impl_->link(item, kInScene, scene);
}

void HomeGraph::set_item_with_person(std::string_view item) {
  using namespace vocabulary;
  impl_->require(item, kItem, "item");
  unplace(*impl_, item);
  impl_->link(kPerson, kHolds, item);
}

void HomeGraph::set_item_lost(std::string_view item) {
  impl_->require(item, vocabulary::kItem, "item");
  unplace(*impl_, item);
}

}  // namespace midas::world
