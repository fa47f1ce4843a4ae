#pragma once
// Small planning tasks whose optimal costs are known by hand, for the planner's tests.
#include <string>
#include <utility>
#include <vector>

#include "common/files.hpp"
#include "pddl/parser.hpp"

namespace midas::fixtures {

struct PddlPair {
  pddl::Domain domain;
  pddl::Problem problem;
};

inline PddlPair parse_pair(const std::string& domain, const std::string& problem) {
  PddlPair p{pddl::parse_domain(domain, "domain.pddl"), {}};
  p.problem = pddl::parse_problem(p.domain, problem, "problem.pddl");
  return p;
}

inline PddlPair sam() {
  std::string dir = std::string(MIDAS_SOURCE_DIR) + "/examples/sam/";
  return parse_pair(read_file(dir + "domain.pddl"), read_file(dir + "problem.pddl"));
}

// Four-operator blocksworld; the Sussman anomaly needs 6 actions.
inline const char* kBlocksDomain = R"(
(define (domain blocks) (:requirements :strips)
  (:predicates (on ?x ?y) (ontable ?x) (clear ?x) (handempty) (holding ?x))
  (:action pick-up :parameters (?x) :precondition (and (clear ?x) (ontable ?x) (handempty))
    :effect (and (not (ontable ?x)) (not (clear ?x)) (not (handempty)) (holding ?x)))
  (:action put-down :parameters (?x) :precondition (holding ?x)
    :effect (and (not (holding ?x)) (clear ?x) (handempty) (ontable ?x)))
  (:action stack :parameters (?x ?y) :precondition (and (holding ?x) (clear ?y))
    :effect (and (not (holding ?x)) (not (clear ?y)) (clear ?x) (handempty) (on ?x ?y)))
  (:action unstack :parameters (?x ?y) :precondition (and (on ?x ?y) (clear ?x) (handempty))
    :effect (and (holding ?x) (clear ?y) (not (clear ?x)) (not (handempty)) (not (on ?x ?y)))))
)";
inline const char* kSussman = R"(
(define (problem sussman) (:domain blocks) (:objects a b c)
  (:init (on c a) (ontable a) (ontable b) (clear c) (clear b) (handempty))
  (:goal (and (on a b) (on b c))))
)";

// A road map where the direct road is long: the cheapest plan (cost 3) takes three drives,
// the shortest (one drive) costs 10.
inline const char* kRoadsDomain = R"(
(define (domain roads) (:requirements :typing :action-costs)
  (:types place)
  (:predicates (at ?p - place) (road ?a ?b - place))
  (:functions (length ?a ?b - place) - number (total-cost) - number)
  (:action drive :parameters (?a ?b - place) :precondition (and (at ?a) (road ?a ?b))
    :effect (and (not (at ?a)) (at ?b) (increase (total-cost) (length ?a ?b)))))
)";
inline const char* kRoadsProblem = R"(
(define (problem detour) (:domain roads) (:objects a b c d e - place)
  (:init (at a) (road a b) (road a c) (road c d) (road d b) (road b e)
         (= (length a b) 10) (= (length a c) 1) (= (length c d) 1) (= (length d b) 1) (= (length b e) 0)
         (= (total-cost) 0))
  (:goal (at b)) (:metric minimize (total-cost)))
)";

// Relaxed-reachable but truly unsolvable: both goals need the one token.
inline const char* kTokenDomain = R"(
(define (domain token) (:requirements :strips)
  (:predicates (token) (left) (right))
  (:action go-left :precondition (token) :effect (and (not (token)) (left)))
  (:action go-right :precondition (token) :effect (and (not (token)) (right))))
)";
inline const char* kTokenProblem = "(define (problem both) (:domain token) (:init (token)) (:goal (and (left) (right))))";

// Negative preconditions: a lamp may be switched on only while it is off, and the goal wants it
// toggled on, off, on: (on) and (not (seen-off)) cannot both be initially true.
inline const char* kLampDomain = R"(
(define (domain lamp) (:requirements :strips :negative-preconditions)
  (:predicates (on) (was-off) (done))
  (:action switch-on :precondition (not (on)) :effect (on))
  (:action switch-off :precondition (on) :effect (and (not (on)) (was-off)))
  (:action finish :precondition (and (on) (was-off)) :effect (done)))
)";
inline const char* kLampProblem = "(define (problem t) (:domain lamp) (:init) (:goal (and (done) (not (was-off))))) ";
inline const char* kLampProblem2 = "(define (problem t) (:domain lamp) (:init) (:goal (done)))";

struct Cell {
  int x, y;
};
struct Carry {
  Cell from, to;
};

// A SAM problem on a W x H grid, as bench/planner/sam_grid.py writes it: the robot in a corner,
// each item on a scene of its own at `from`, to be carried to `to`. `drop_anywhere`: a scene
// `floor` at every waypoint as well, where any item can be put down and grasped again.
inline PddlPair sam_grid(int w, int h, const std::vector<Carry>& items, bool drop_anywhere = false) {
  auto wp = [](Cell c) { return "w" + std::to_string(c.x) + "-" + std::to_string(c.y); };
  std::string points, poses = "ptrest ptrt ptrd", rots = "rotrest rotrt rotrd", scenes, names;
  std::string init = "(mobile-base w0-0 abm) (arm-pose ptrest rotrest) (not-clamp-open) (clamp-empty) (arm-transport ptrt rotrt) "
                     "(arm-drop ptrd rotrd) (= (total-cost) 0)";
  std::string goal;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      points += " " + wp({x, y});
      if (drop_anywhere) init += " (scene-at floor " + wp({x, y}) + ")";
      for (Cell n : {Cell{x + 1, y}, Cell{x, y + 1}})
        if (n.x < w && n.y < h)
          for (auto [p, q] : {std::pair{wp({x, y}), wp(n)}, std::pair{wp(n), wp({x, y})}})
            init += " (path " + p + " " + q + ") (= (drive-time " + p + " " + q + ") 1)";
    }
  for (std::size_t i = 0; i < items.size(); ++i) {
    std::string n = std::to_string(i), s = "scene" + n, o = "item" + n;
    poses += " pts" + n + " pto" + n;
    rots += " rots" + n + " roto" + n;
    scenes += " " + s;
    names += " " + o;
    init += " (approach-x-y-z " + s + " pts" + n + ") (approach-rx-ry-rz " + s + " rots" + n + ") (approach-x-y-z " +
            o + " pto" + n + ") (approach-rx-ry-rz " + o + " roto" + n + ") (position " + o + " " + wp(items[i].from) +
            ") (usr-selected-zone " + s + " " + o + ") (scene-at " + s + " " + wp(items[i].from) + ") (in-scene " + o +
            " " + s + ")";
    goal += " (position " + o + " " + wp(items[i].to) + ")";
    if (drop_anywhere) init += " (usr-selected-zone floor " + o + ")";
  }
  if (drop_anywhere) {
    poses += " ptsf";
    rots += " rotsf";
    scenes += " floor";
    init += " (approach-x-y-z floor ptsf) (approach-rx-ry-rz floor rotsf)";
  }
  std::string problem = "(define (problem grid) (:domain sam) (:objects" + points + " - point2D " + poses +
                        " - point3D " + rots + " - rotation3D abm - angle" + scenes + " - scene" + names +
                        " - item) (:init " + init + ") (:goal (and" + goal + ")) (:metric minimize (total-cost)))";
  return parse_pair(read_file(std::string(MIDAS_SOURCE_DIR) + "/examples/sam/domain.pddl"), problem);
}

}  // namespace midas::fixtures
