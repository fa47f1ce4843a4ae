#!/usr/bin/env python3
"""Whole-process wall time of `midas plan` on the SAM example (the seed's Table 2 problem), and
on SAM grids made by sam_grid.py: median and spread of several runs, one row per problem.

usage: bench/planner/sam.py [--runs 21] [--midas build/src/cli/midas] [--grid WxHxK ...] [--seed N]
                           [--time-limit S] [--planner-arg=--navigation=none ...]
"""
import argparse, json, os, statistics, subprocess, sys, tempfile, time

here = os.path.dirname(os.path.abspath(__file__))
root = os.path.dirname(os.path.dirname(here))

def run(midas, domain, problem, time_limit, extra):
    t0 = time.perf_counter()
    p = subprocess.run([midas, "plan", domain, problem, "--format", "json", "-q", "--time-limit", str(time_limit)] + extra,
                       capture_output=True, text=True)
    wall = time.perf_counter() - t0
    doc = json.loads(p.stdout) if p.stdout.strip() else {"status": f"exit {p.returncode}", "statistics": {}}
    return wall, doc

def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--midas", default=os.path.join(root, "build/src/cli/midas"))
    ap.add_argument("--runs", type=int, default=21)
    ap.add_argument("--grid", action="append", default=[], help="WxHxK, e.g. 10x10x2")
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--time-limit", type=float, default=300)
    ap.add_argument("--planner-arg", action="append", default=[],
                    help="passed on to midas plan, e.g. --planner-arg=--navigation=none")
    a = ap.parse_args()
    domain = os.path.join(root, "examples/sam/domain.pddl")
    problems = [("sam (Table 2)", os.path.join(root, "examples/sam/problem.pddl"), a.runs)]
    tmp = tempfile.mkdtemp()
    for g in a.grid:
        w, h, k = g.split("x")
        path = os.path.join(tmp, f"grid-{g}.pddl")
        with open(path, "w") as f:
            subprocess.run([sys.executable, os.path.join(here, "sam_grid.py"), w, h, k, "--seed", str(a.seed)], stdout=f, check=True)
        problems.append((f"grid {g} seed {a.seed}", path, max(1, min(a.runs, 3))))
    print(f"{'problem':24} {'runs':>4} {'status':>20} {'length':>6} {'cost':>5} {'expanded':>9} {'median s':>9} {'min s':>8} {'max s':>8}")
    for name, path, runs in problems:
        walls, doc = [], None
        for _ in range(runs):
            wall, doc = run(a.midas, domain, path, a.time_limit, a.planner_arg)
            walls.append(wall)
        s = doc.get("statistics", {})
        print(f"{name:24} {runs:>4} {doc['status']:>20} {doc.get('length', '-')!s:>6} {doc.get('cost', '-')!s:>5} "
              f"{s.get('expanded', '-')!s:>9} {statistics.median(walls):9.4f} {min(walls):8.4f} {max(walls):8.4f}")

if __name__ == "__main__":
    main()
