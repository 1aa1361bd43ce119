#!/usr/bin/python3
"""Success of the learned planners on arms no model has seen (issue 20), in the same `c2g bench` protocol.

Draws arms with `c2g arms` (the held-out ranges by default), runs `c2g bench` on each, and writes into OUT:
  arms.csv          each arm's drawn parameters and its success per planner (all queries and bent ones)
  summary.md        success by arm family and over all arms, with the commands
  success_vs_params.png   c2g-raw success against the arm parameters
Every success counted is a verified path (c2g bench verifies every planner's answer with the engine's checker).
Extra robot files (--robot, e.g. the shipped planar2) are benched the same way and listed apart.
"""
import argparse
import csv
import os
import subprocess
import sys
import time


def bench(c2g, robot, model, out, a):
    cmd = [c2g, "bench", "--robot", robot, "--out", out, "--workspaces", str(a.workspaces), "--queries",
           str(a.queries), "--seed", str(a.bench_seed), "--planners", a.planners, "--timeout", str(a.timeout)]
    if model:
        cmd += ["--model", model]
    subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    rows = list(csv.DictReader(open(os.path.join(out, "results.csv"))))
    stats = {}
    for p in a.planners.split(","):
        mine = [r for r in rows if r["planner"] == p]
        bent = [r for r in mine if r["straight"] == "false"]
        ok = lambda rs: sum(r["status"] == "ok" and r["verified"] == "true" for r in rs)
        stats[p] = (ok(mine), len(mine), ok(bent), len(bent))
    return stats, " ".join(cmd)


def family(p, joints):
    """The arm's family for the table: layout, wrist, link thickness."""
    parts = ["planar" if joints == 2 else ("oblique" if abs(p["tilt1"]) + abs(p["tilt2"]) > 0 else "yaw-pitch-pitch")]
    parts.append("wrist" if p["wrist"] > 0 else "no wrist")
    parts.append("thin (r < 15 mm)" if min(p["r1"], p["r2"]) < 0.015 else "thick (r >= 15 mm)")
    return ", ".join(parts)


def pct(ok, n):
    return f"{100.0 * ok / n:.1f}% ({ok}/{n})" if n else "n/a"


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--joints", type=int, required=True, choices=[2, 3])
    ap.add_argument("--count", type=int, default=12, help="arms to draw")
    ap.add_argument("--seed", type=int, default=4242, help="arm stream (training used 11 and 12, validation 900011/12)")
    ap.add_argument("--training-ranges", action="store_true", help="draw from the training ranges, not the held-out")
    ap.add_argument("--workspaces", type=int, default=20)
    ap.add_argument("--queries", type=int, default=10)
    ap.add_argument("--bench-seed", type=int, default=5000001, help="workspace seed of c2g bench")
    ap.add_argument("--planners", default="c2g-raw,c2g,astar")
    ap.add_argument("--timeout", type=float, default=2.0)
    ap.add_argument("--model", default="", help="model folder (default: each robot file's, i.e. the joint-count model)")
    ap.add_argument("--robot", action="append", default=[], help="also bench this robot file")
    ap.add_argument("--c2g", default=os.path.join(os.path.dirname(__file__), "..", "build", "bin", "c2g"))
    ap.add_argument("--out", required=True)
    a = ap.parse_args()
    os.makedirs(a.out, exist_ok=True)
    arms_dir = os.path.join(a.out, "arms")
    arms_cmd = [a.c2g, "arms", "--joints", str(a.joints), "--count", str(a.count), "--seed", str(a.seed),
                "--out", arms_dir] + ([] if a.training_ranges else ["--held-out"])
    files = subprocess.run(arms_cmd, check=True, capture_output=True, text=True).stdout.split()
    params = {r["name"]: {k: float(v) for k, v in r.items() if k != "name"}
              for r in csv.DictReader(open(os.path.join(arms_dir, "arms.csv")))}
    planners = a.planners.split(",")
    results, t0 = [], time.time()
    for i, f in enumerate(files + a.robot):
        name = os.path.splitext(os.path.basename(f))[0]
        stats, cmd = bench(a.c2g, f, a.model, os.path.join(a.out, "bench", name), a)
        results.append((name, f in a.robot, stats))
        raw = stats.get("c2g-raw", (0, 0, 0, 0))
        print(f"[{i + 1}/{len(files) + len(a.robot)}] {name}: c2g-raw {pct(raw[0], raw[1])}, "
              f"{time.time() - t0:.0f} s", flush=True)

    with open(os.path.join(a.out, "arms.csv"), "w", newline="") as out:
        w = csv.writer(out)
        keys = sorted(next(iter(params.values())).keys()) if params else []
        w.writerow(["name", "family"] + keys + [f"{p}_{k}" for p in planners for k in ("ok", "n", "bent_ok", "bent_n")])
        for name, extra, stats in results:
            p = params.get(name)
            w.writerow([name, family(p, a.joints) if p else "extra"] + [p[k] if p else "" for k in keys] +
                       [v for pl in planners for v in stats[pl]])

    md = [f"# Learned planners on {'held-out' if not a.training_ranges else 'training-range'} {a.joints}-joint arms",
          "", f"Arms: `c2g {' '.join(arms_cmd[1:])}`", f"Each arm: `c2g bench` with {a.workspaces} workspaces x {a.queries}"
          f" queries, workspace seed {a.bench_seed}, planners {a.planners}; every success is a verified path.", "",
          "| arms | count | " + " | ".join(f"{p} success" for p in planners) + " | c2g-raw on bent queries |",
          "|---|---|" + "---|" * len(planners) + "---|"]
    groups = {}
    for name, extra, stats in results:
        if extra:
            continue
        groups.setdefault(family(params[name], a.joints), []).append(stats)
        groups.setdefault("all drawn arms", []).append(stats)
    worst = min(((s["c2g-raw"][0] / max(1, s["c2g-raw"][1]), n) for n, e, s in results if not e and "c2g-raw" in s),
                default=None)
    for g in sorted(groups, key=lambda g: (g == "all drawn arms", g)):
        sts = groups[g]
        cells = [pct(sum(s[p][0] for s in sts), sum(s[p][1] for s in sts)) for p in planners]
        bent = pct(sum(s["c2g-raw"][2] for s in sts), sum(s["c2g-raw"][3] for s in sts)) if "c2g-raw" in planners else ""
        md.append(f"| {g} | {len(sts)} | " + " | ".join(cells) + f" | {bent} |")
    if worst:
        md += ["", f"Lowest arm: {worst[1]}, c2g-raw {100 * worst[0]:.1f}%."]
    for name, extra, stats in results:
        if extra:
            md.append(f"Extra robot {name}: " + ", ".join(f"{p} {pct(stats[p][0], stats[p][1])}" for p in planners))
    md += ["", "![success against arm parameters](success_vs_params.png)"]
    open(os.path.join(a.out, "summary.md"), "w").write("\n".join(md) + "\n")
    print("\n".join(md))

    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("matplotlib missing: no plot", file=sys.stderr)
        return
    drawn = [(params[n], s) for n, e, s in results if not e and "c2g-raw" in s]
    xs = [("reach", "reach (m)"), ("r1", "link 1 radius (m)"), ("r2", "link 2 radius (m)"),
          ("half_range", "mean half joint range (rad)")]
    fig, axes = plt.subplots(1, len(xs), figsize=(4 * len(xs), 3.6), sharey=True)
    for ax, (k, label) in zip(axes, xs):
        sc = ax.scatter([p[k] for p, _ in drawn], [100.0 * s["c2g-raw"][0] / max(1, s["c2g-raw"][1]) for _, s in drawn],
                        c=[p["wrist"] for p, _ in drawn], cmap="viridis", vmin=0, vmax=0.1)
        ax.set_xlabel(label)
        ax.grid(alpha=0.3)
    axes[0].set_ylabel("c2g-raw success (%)")
    fig.colorbar(sc, ax=axes, label="wrist link length (m)")
    fig.suptitle(f"{a.joints}-joint held-out arms: success of the joint-count model without repair")
    fig.savefig(os.path.join(a.out, "success_vs_params.png"), dpi=110, bbox_inches="tight")


if __name__ == "__main__":
    main()
