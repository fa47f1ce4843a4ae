#!/usr/bin/env python3
"""CPU time, cost, expansions and memory of `midas plan` on SAM buildings where items can be put
down anywhere (sam_grid.py --drop-anywhere, issue 17.4), one row per building and configuration.

A configuration is a label, a midas binary and the options passed to `midas plan`, so a build of
an earlier commit ("before") and the current one ("after") can be compared in one run, each
building planned by each configuration in turn. CPU time is the child's user + system time
(os.wait4), memory its peak resident size as midas reports it (VmHWM). Where configurations solve
the same building, their costs must be equal (every configuration is optimal): a difference is
printed as COST DIFFERS and the exit status is 1.

usage: bench/planner/sam_anywhere.py [--grid WxHxK ...] [--seeds 1,2,3] [--time-limit S]
           [--config 'LABEL=MIDAS [OPTION ...]' ...] [--markdown]
"""
import argparse, json, os, shlex, subprocess, sys, tempfile

here = os.path.dirname(os.path.abspath(__file__))
root = os.path.dirname(os.path.dirname(here))

def run(midas, options, domain, problem, time_limit):
    argv = [midas, "plan", domain, problem, "--format", "json", "-q", "--time-limit", str(time_limit)] + options
    with tempfile.TemporaryFile() as out:
        child = subprocess.Popen(argv, stdout=out, stderr=subprocess.DEVNULL)
        _, status, usage = os.wait4(child.pid, 0)
        out.seek(0)
        text = out.read().decode()
    cpu = usage.ru_utime + usage.ru_stime
    doc = json.loads(text) if text.strip() else {"status": f"exit {os.waitstatus_to_exitcode(status)}"}
    return cpu, doc

def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--grid", action="append", default=[], help="WxHxK (default 10x10x2, 15x15x2, 20x20x3)")
    ap.add_argument("--seeds", default="1,2,3")
    ap.add_argument("--time-limit", type=float, default=300)
    ap.add_argument("--config", action="append", default=[],
                    help="'LABEL=MIDAS [OPTION ...]' (default: 'midas=build/src/cli/midas')")
    ap.add_argument("--markdown", action="store_true", help="a Markdown table")
    a = ap.parse_args()
    grids = a.grid or ["10x10x2", "15x15x2", "20x20x3"]
    configs = []
    for c in a.config or [f"midas={os.path.join(root, 'build/src/cli/midas')}"]:
        label, _, command = c.partition("=")
        words = shlex.split(command)
        if not label or not words:
            sys.exit(f"--config {c!r}: expected 'LABEL=MIDAS [OPTION ...]'")
        configs.append((label, words[0], words[1:]))
    domain = os.path.join(root, "examples/sam/domain.pddl")
    tmp = tempfile.mkdtemp()
    columns = ["building", "seed", "config", "status", "cost", "CPU s", "expanded", "evaluated", "generated", "MB"]
    if a.markdown:
        print("| " + " | ".join(columns) + " |")
        print("|" + "|".join("---" if i < 4 else "---:" for i in range(len(columns))) + "|")
    else:
        print(f"{'building':10} {'seed':>4} {'config':>12} {'status':>20} {'cost':>5} {'CPU s':>8} "
              f"{'expanded':>9} {'evaluated':>10} {'generated':>10} {'MB':>7}")
    differs = False
    for g in grids:
        w, h, k = g.split("x")
        for seed in a.seeds.split(","):
            path = os.path.join(tmp, f"anywhere-{g}-s{seed}.pddl")
            with open(path, "w") as f:
                subprocess.run([sys.executable, os.path.join(here, "sam_grid.py"), w, h, k, "--seed", seed,
                                "--drop-anywhere"], stdout=f, check=True)
            costs = set()
            for label, midas, options in configs:
                cpu, doc = run(midas, options, domain, path, a.time_limit)
                s = doc.get("statistics", {})
                if doc.get("status") == "plan found":
                    costs.add(doc.get("cost"))
                row = [f"{w}x{h}/{k}", seed, label, doc.get("status", "?"), doc.get("cost", "-"), f"{cpu:.2f}",
                       f"{s.get('expanded', '-'):,}" if "expanded" in s else "-",
                       f"{s.get('evaluated', '-'):,}" if "evaluated" in s else "-",
                       f"{s.get('generated', '-'):,}" if "generated" in s else "-",
                       f"{s.get('peak_memory_mb', 0):.0f}" if "peak_memory_mb" in s else "-"]
                if a.markdown:
                    print("| " + " | ".join(str(x) for x in row) + " |", flush=True)
                else:
                    print(f"{row[0]:10} {row[1]:>4} {row[2]:>12} {row[3]:>20} {row[4]!s:>5} {row[5]:>8} "
                          f"{row[6]:>9} {row[7]:>10} {row[8]:>10} {row[9]:>7}", flush=True)
            if len(costs) > 1:
                differs = True
                print(f"COST DIFFERS on {g} seed {seed}: {sorted(costs)}", flush=True)
    sys.exit(1 if differs else 0)

if __name__ == "__main__":
    main()
