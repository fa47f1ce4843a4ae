#!/usr/bin/env python3
"""Writes a SAM problem on a W x H grid of waypoints with K items to carry.

The robot starts in a corner (w0-0) with its arm at rest and its clamp closed. `path` connects
grid neighbours both ways, each drive costing 1. Each item lies on a scene of its own (with its
own approach poses for the scene and for the item) at a random waypoint, and must be carried to
another random waypoint. Random choices come from --seed, so a row of the benchmark can be
reproduced exactly.

--drop-anywhere writes the kind of building closer to the seed's own domain (issue 17.4): a scene
`floor` lies at every waypoint, so an item can be put down anywhere (place-object-in-scene) and
grasped again there, and the arm can face that scene wherever the base stands. Every drive then
ends at a place where something can happen, which is what makes such buildings hard to search.
The same seed places the items and their destinations as without it.

usage: bench/planner/sam_grid.py W H K [--seed N] [--drop-anywhere] > problem.pddl
       (domain: examples/sam/domain.pddl)
"""
import argparse, random

def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("width", type=int)
    ap.add_argument("height", type=int)
    ap.add_argument("items", type=int)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--drop-anywhere", action="store_true",
                    help="a scene `floor` at every waypoint: items may be put down anywhere and grasped again")
    a = ap.parse_args()
    rng = random.Random(a.seed)
    wp = lambda x, y: f"w{x}-{y}"
    cells = [(x, y) for y in range(a.height) for x in range(a.width)]
    objects = ["    " + " ".join(wp(x, y) for x, y in cells) + " - point2D"]
    poses = ["ptrest", "ptrt", "ptrd"] + [f"pts{i} pto{i}" for i in range(a.items)]
    rots = ["rotrest", "rotrt", "rotrd"] + [f"rots{i} roto{i}" for i in range(a.items)]
    objects += ["    " + " ".join(poses) + " - point3D", "    " + " ".join(rots) + " - rotation3D",
                "    abm - angle",
                "    " + " ".join(f"scene{i}" for i in range(a.items)) + " - scene",
                "    " + " ".join(f"item{i}" for i in range(a.items)) + " - item"]
    init = ["(mobile-base w0-0 abm)", "(arm-pose ptrest rotrest)", "(not-clamp-open)", "(clamp-empty)",
            "(arm-transport ptrt rotrt)", "(arm-drop ptrd rotrd)", "(= (total-cost) 0)"]
    goal = []
    for i in range(a.items):
        at, to = rng.sample(cells, 2)
        init += [f"(approach-x-y-z scene{i} pts{i})", f"(approach-rx-ry-rz scene{i} rots{i})",
                 f"(approach-x-y-z item{i} pto{i})", f"(approach-rx-ry-rz item{i} roto{i})",
                 f"(position item{i} {wp(*at)})", f"(usr-selected-zone scene{i} item{i})",
                 f"(scene-at scene{i} {wp(*at)})", f"(in-scene item{i} scene{i})"]
        goal.append(f"(position item{i} {wp(*to)})")
    if a.drop_anywhere:
        for row, name in ((1, "ptsf"), (2, "rotsf"), (4, "floor")):
            objects[row] = objects[row].replace(" - ", f" {name} - ")
        init += ["(approach-x-y-z floor ptsf)", "(approach-rx-ry-rz floor rotsf)"]
        init += [f"(usr-selected-zone floor item{i})" for i in range(a.items)]
        init += [f"(scene-at floor {wp(x, y)})" for x, y in cells]
    for x, y in cells:
        for nx, ny in ((x + 1, y), (x, y + 1)):
            if nx < a.width and ny < a.height:
                for p, q in ((wp(x, y), wp(nx, ny)), (wp(nx, ny), wp(x, y))):
                    init += [f"(path {p} {q})", f"(= (drive-time {p} {q}) 1)"]
    kind = ", items may be put down anywhere" if a.drop_anywhere else ""
    print(f"; SAM on a {a.width} x {a.height} grid with {a.items} item(s), seed {a.seed}{kind}")
    name = f"sam-grid-{a.width}x{a.height}-{a.items}-s{a.seed}" + ("-anywhere" if a.drop_anywhere else "")
    print(f"(define (problem {name})\n  (:domain sam)\n  (:objects")
    print("\n".join(objects) + ")\n  (:init\n    " + "\n    ".join(init) + ")")
    print("  (:goal (and " + " ".join(goal) + "))\n  (:metric minimize (total-cost)))")

if __name__ == "__main__":
    main()
