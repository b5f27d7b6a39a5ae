"""The in situ cost of the mini-simulation with Catalyst (/usr/bin/python3; docs/insitu.md).

    /usr/bin/python3 Testing/InSitu/psl_insitu_bench.py [--ranks 1 2 4] [--reps 3] [--steps 8]
        [--grid 128 64 64] [--substeps 4] [--work DIR] [--json PATH] [--plot PATH]

Runs build/bin/psl_insitu_sim with Testing/InSitu/catalyst_sim_lic.py at each rank count, with
the "Parallel Surface LIC" representation and with "Surface" (the same script, the same slice,
the same PNG extractor), LP_NUM_THREADS=1, the runs interleaved (rep by rep, rank count by rank
count, LIC then Surface). The simulation writes its own timings (MPI_Wtime around the solver's
step and around vtkCPProcessor::CoProcess, the maximum over the ranks): per run the median over
its steps (step 0, the first render with its set-up, left out), then the median over the reps.
Our pass's share is the Catalyst step with the LIC less the one with Surface, per rep (the two
runs one after the other), the median over the reps (and the range printed). Prints a table and
JSON, writes the JSON and a plot.
"""
import argparse
import csv
import json
import os
import statistics
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.abspath(os.path.join(HERE, "..", ".."))
REPS = {"lic": "Parallel Surface LIC", "surface": "Surface"}


def run(a, ranks, rep, work):
    """One run; its per-step (solve, catalyst) seconds without step 0."""
    out = os.path.join(work, "np%d_%s" % (ranks, rep))
    env = dict(os.environ, LP_NUM_THREADS="1", PSL_INSITU_REPRESENTATION=REPS[rep],
               PSL_PLUGIN=a.plugin, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")
    sim = [a.sim, "--grid"] + [str(v) for v in a.grid] + [
        "--steps", str(a.steps), "--substeps", str(a.substeps), "--output", out,
        "--script", os.path.join(HERE, "catalyst_sim_lic.py"), "--disable-xdisplay-test"]
    if ranks > 1:
        sim = ["mpiexec", "--oversubscribe", "-x", "DISPLAY", "-x", "LP_NUM_THREADS", "-x",
               "PSL_INSITU_REPRESENTATION", "-x", "PSL_PLUGIN", "-np", str(ranks), "sh",
               os.path.join(ROOT, "Testing", "Python", "stagger.sh")] + sim
    for attempt in range(4):  # (only a lost X-display race is run again)
        p = subprocess.run(sim, env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                           text=True, timeout=300)
        if "bad X server connection" not in p.stdout:
            break
    if p.returncode != 0:
        sys.exit("run failed (%d): %s\n%s" % (p.returncode, " ".join(sim), p.stdout[-2000:]))
    with open(os.path.join(out, "timings.csv")) as f:
        rows = list(csv.DictReader(f))[1:]
    return [float(r["solve_s"]) for r in rows], [float(r["catalyst_s"]) for r in rows]


def measure(a):
    per = {}  # (ranks, rep) -> {"solve": [run medians], "catalyst": [...]}
    for k in range(a.reps):
        for ranks in a.ranks:
            for rep in REPS:
                solve, cat = run(a, ranks, rep, a.work)
                d = per.setdefault((ranks, rep), {"solve": [], "catalyst": []})
                d["solve"].append(statistics.median(solve))
                d["catalyst"].append(statistics.median(cat))
                print("rep %d, %d rank(s), %-7s solver %.4f s, Catalyst %.4f s" % (
                    k + 1, ranks, rep, d["solve"][-1], d["catalyst"][-1]), flush=True)
    result = []
    for ranks in a.ranks:
        lic, srf = per[(ranks, "lic")], per[(ranks, "surface")]
        solve = statistics.median(lic["solve"] + srf["solve"])
        c_lic, c_srf = statistics.median(lic["catalyst"]), statistics.median(srf["catalyst"])
        # our pass: the difference of the two runs of each rep (run one after the other, under
        # the same load), the median over the reps, and their range
        diffs = [x - y for x, y in zip(lic["catalyst"], srf["catalyst"])]
        share = statistics.median(diffs)
        result.append({"ranks": ranks, "solve_s": solve, "catalyst_lic_s": c_lic,
                       "catalyst_surface_s": c_srf, "pass_s": share,
                       "pass_range_s": [min(diffs), max(diffs)],
                       "overhead_lic": c_lic / solve, "overhead_surface": c_srf / solve,
                       "overhead_pass": share / solve,
                       "runs": {"lic": lic, "surface": srf}})
    return result


def table(a, result):
    print("\n%dx%dx%d points, %d solver steps per output step, %d output steps (step 0 left out), "
          "%d reps, medians, LP_NUM_THREADS=1, %d cores" % (
              a.grid[0], a.grid[1], a.grid[2], a.substeps, a.steps, a.reps, os.cpu_count()))
    print("| ranks | simulation step | Catalyst step (LIC) | Catalyst step (Surface) | our pass "
          "(range over the reps) | in situ overhead (LIC) | with Surface | of which our pass |")
    print("|---|---|---|---|---|---|---|---|")
    for r in result:
        print("| %d | %.1f ms | %.1f ms | %.1f ms | %.1f ms (%.1f .. %.1f) | %.2f x | %.2f x | "
              "%.2f x |" % (
                  r["ranks"], 1e3 * r["solve_s"], 1e3 * r["catalyst_lic_s"],
                  1e3 * r["catalyst_surface_s"], 1e3 * r["pass_s"], 1e3 * r["pass_range_s"][0],
                  1e3 * r["pass_range_s"][1], r["overhead_lic"], r["overhead_surface"],
                  r["overhead_pass"]))


def plot(result, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    ranks = [r["ranks"] for r in result]
    x = range(len(ranks))
    fig, ax = plt.subplots(figsize=(7, 4))
    w = 0.27
    ax.bar([i - w for i in x], [1e3 * r["solve_s"] for r in result], w, label="simulation step")
    ax.bar(list(x), [1e3 * r["catalyst_surface_s"] for r in result], w,
           label="Catalyst step, Surface")
    ax.bar([i + w for i in x], [1e3 * r["catalyst_surface_s"] for r in result], w,
           color="#bbbbbb", label="Catalyst step with the LIC: the Surface part")
    ax.bar([i + w for i in x], [1e3 * r["pass_s"] for r in result], w,
           bottom=[1e3 * r["catalyst_surface_s"] for r in result], label="... our pass's share")
    ax.set_xticks(list(x))
    ax.set_xticklabels(["%d rank%s" % (n, "s" if n > 1 else "") for n in ranks])
    ax.set_ylabel("ms per output step (median, max over ranks)")
    ax.set_title("In situ cost of the mini-simulation with Catalyst (llvmpipe, 1 thread a rank)")
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    print("wrote", path)


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--ranks", type=int, nargs="+", default=[1, 2, 4])
    p.add_argument("--reps", type=int, default=3)
    p.add_argument("--steps", type=int, default=8)
    p.add_argument("--grid", type=int, nargs=3, default=[128, 64, 64])
    p.add_argument("--substeps", type=int, default=4)
    p.add_argument("--work", default=os.path.join(ROOT, "out", "insitu-bench"))
    p.add_argument("--sim", default=os.path.join(ROOT, "build", "bin", "psl_insitu_sim"))
    p.add_argument("--plugin", default=os.path.join(
        ROOT, "build", "lib", "paraview-5.11", "plugins", "ParallelSurfaceLIC",
        "ParallelSurfaceLIC.so"))
    p.add_argument("--json", default=None)
    p.add_argument("--plot", default=os.path.join(ROOT, "Data", "Figures",
                                                  "insitu_cost_2026-12-24.png"))
    a = p.parse_args()
    os.makedirs(a.work, exist_ok=True)
    result = measure(a)
    doc = {"grid": a.grid, "substeps": a.substeps, "steps": a.steps, "reps": a.reps,
           "cores": os.cpu_count(), "results": result}
    print(json.dumps(doc, indent=1))
    with open(a.json or os.path.join(a.work, "insitu_cost.json"), "w") as f:
        json.dump(doc, f, indent=1)
    table(a, result)
    if a.plot:
        plot(result, a.plot)


if __name__ == "__main__":
    main()
