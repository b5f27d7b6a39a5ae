"""The LIC stage against the roofline (issue 16, part 1): scripts/bench roofline.

    roofline_bench.py --build BUILD --out OUT [--roofline-src lic_roofline.cxx] [--reps 3]
                      [--frames 5] [--size 800] [--steps 40]

The roofline: ../shared/tools/lic-roofline (built here with g++ -O2, run single-threaded at
SIZE x SIZE, 0.25 px steps) measures full-screen passes of dependent texture fetches on this
renderer. Per pixel, with S steps each way (2S steps in all):
  Euler = its `dep 2S` pass (one vector and one noise fetch per step, each step waiting on the
          last), measured;
  RK4   = its `rk4 S` pass (four vector fetches and one noise fetch per step), measured;
  RK2   = `dep 2S` + `vec 2S` (the second vector fetch of each step as one more dependent vector
          fetch), composed from two measured passes; the same composition for RK4
          (`dep 2S` + 3 `vec 2S`) is printed beside the measured RK4 as a check of it.
  Those floors count the fetches of an unpacked field (the vector and the noise in two textures).
  Ours packs them into one (psl_pack_fs.glsl), so a step needs one fetch fewer; the floor of the
  packed fetches, `vec 2S` times 1, 2 and 4 (the tool's vector texture is RG32F, ours RGBA32F),
  is given beside it.
Ours: psl_bench's LIC stage (the median over --frames frames bracketed by glFinish) divided by
the covered pixels, single pass, no contrast, S steps of 0.25 px each way, on the teapot
(teapot-points) and on a slice brought close enough to cover the whole view (slice, --dolly).
Scenes, integrators and the roofline run are interleaved in each repetition; medians over the
repetitions. Writes OUT/summary.json, OUT/table.md and OUT/roofline.png.
"""
import argparse
import json
import os
import re
import statistics
import subprocess
import sys

ap = argparse.ArgumentParser()
ap.add_argument("--build", required=True)
ap.add_argument("--out", required=True)
ap.add_argument("--roofline-src", default=os.path.join(
    os.path.dirname(os.path.abspath(__file__)), "..", "..", "..", "shared", "tools",
    "lic-roofline", "lic_roofline.cxx"))
ap.add_argument("--reps", type=int, default=3)
ap.add_argument("--frames", type=int, default=5)
ap.add_argument("--size", type=int, default=800)
ap.add_argument("--steps", type=int, default=40)
ap.add_argument("--report-only", action="store_true",
                help="report the runs already in OUT (roofline_<k>.txt, psl_*_<k>.json)")
args = ap.parse_args()
os.makedirs(args.out, exist_ok=True)
env = dict(os.environ, LP_NUM_THREADS="1")
med = statistics.median
SCENES = {"teapot": ["--scene", "teapot-points"],
          "full-coverage slice": ["--scene", "slice", "--dolly", "1.9"]}
INTEGRATORS = ["euler", "rk2", "rk4"]


def build_roofline():
    src = os.path.abspath(args.roofline_src)
    if not os.path.isfile(src):
        sys.exit("no roofline tool at %s (--roofline-src)" % src)
    exe = os.path.join(args.build, "bin", "lic_roofline")
    subprocess.run(["g++", "-O2", "-o", exe, src, "-lGLEW", "-lGL", "-lX11"], check=True)
    return exe


def roofline(exe):
    """{(pass, K): ms per frame} of one run of the roofline tool."""
    out = subprocess.run([exe, "--size", str(args.size), "--step", "0.25", "--frames", "5"],
                         env=env, check=True, capture_output=True, text=True).stdout
    return parse_roofline(out), out


def parse_roofline(out):
    res = {}
    for line in out.splitlines():
        m = re.match(r"(empty|dep|vec|ind|rk4)\s+(\d+)\s+\S+\s+([\d.]+)", line)
        if m:
            res[(m.group(1), int(m.group(2)))] = float(m.group(3))
    return res


def roofline_us(rl):
    """Per-pixel roofline (us) of each integrator from one roofline run."""
    px = float(args.size * args.size)
    k = 2 * args.steps
    need = [("dep", k), ("vec", k), ("rk4", args.steps)]
    missing = [n for n in need if n not in rl]
    if missing:
        sys.exit("the roofline tool measured no %s pass (it measures dep/vec K in 20, 80, 160, "
                 "320 and rk4 S in 10, 20, 40: --steps 10, 40 or 80 fit both)" % missing)
    us = lambda ms: 1e3 * ms / px
    return {"euler": us(rl[("dep", k)]),
            "rk2": us(rl[("dep", k)] + rl[("vec", k)]),
            "rk4": us(rl[("rk4", args.steps)]),
            "rk4_composed": us(rl[("dep", k)] + 3 * rl[("vec", k)]),
            "euler_packed": us(rl[("vec", k)]), "rk2_packed": us(2 * rl[("vec", k)]),
            "rk4_packed": us(4 * rl[("vec", k)])}


def ours(scene, integ, rep):
    path = os.path.join(args.out, "psl_%s_%s_%d.json" % (scene.split()[-1], integ, rep))
    if args.report_only:
        return json.load(open(path))
    subprocess.run([os.path.join(args.build, "bin", "psl_bench")] + SCENES[scene] +
                   ["--width", str(args.size), "--height", str(args.size),
                    "--steps", str(args.steps), "--step-size", "0.25", "--integrator", integ,
                    "--enhanced", "0", "--contrast", "0", "--frames", "1", "--warmup", "1",
                    "--stage-frames", str(args.frames), "--json", path],
                   env=env, check=True, capture_output=True, text=True)
    return json.load(open(path))


exe = None if args.report_only else build_roofline()
runs = {"roofline": [], "ours": {}}
for rep in range(args.reps):
    saved = os.path.join(args.out, "roofline_%d.txt" % rep)
    if args.report_only:
        rl = parse_roofline(open(saved).read())
    else:
        rl, text = roofline(exe)
        open(saved, "w").write(text)
    runs["roofline"].append(roofline_us(rl))
    for scene in SCENES:
        for integ in INTEGRATORS:
            r = ours(scene, integ, rep)
            runs["ours"].setdefault((scene, integ), []).append(r)
            print("rep %d %s %s: LIC %.2f us / covered px (%d covered), roofline %.2f" % (
                rep, scene, integ, r["lic_us_per_covered_px"], r["covered_px"],
                runs["roofline"][-1][integ]), flush=True)

roof = {k: med([r[k] for r in runs["roofline"]]) for k in runs["roofline"][0]}
rows = []
for (scene, integ), rs in runs["ours"].items():
    us = med([r["lic_us_per_covered_px"] for r in rs])
    rows.append({"scene": scene, "integrator": integ, "covered_px": rs[-1]["covered_px"],
                 "lic_us_per_covered_px": us,
                 "lic_us_each": [r["lic_us_per_covered_px"] for r in rs],
                 "lic_ms": 1e3 * med([r["stages_s"]["lic"] for r in rs]),
                 "roofline_us_per_px": roof[integ], "ratio": us / roof[integ],
                 "packed_floor_us_per_px": roof[integ + "_packed"],
                 "ratio_to_packed_floor": us / roof[integ + "_packed"],
                 "within_10_percent": us <= 1.1 * roof[integ]})
summary = {"benchmark": "scripts/bench roofline", "size": args.size, "steps_each_way":
           args.steps, "step_px": 0.25, "repetitions": args.reps, "roofline_us_per_px": roof,
           "roofline_model": __doc__.split("Ours:")[0].split("renderer. ")[1].strip(),
           "rows": rows}
json.dump(summary, open(os.path.join(args.out, "summary.json"), "w"), indent=1)

lines = ["| scene | integrator | covered px | LIC stage (ms) | us / covered px | roofline us / px | "
         "ours / roofline | within 10% | floor of the packed fetches, us / px | ours / it |",
         "|---|---|---|---|---|---|---|---|---|---|"]
for r in rows:
    lines.append("| %s | %s | %d | %.1f | %.3f | %.3f | %.2f | %s | %.3f | %.2f |" % (
        r["scene"], r["integrator"], r["covered_px"], r["lic_ms"], r["lic_us_per_covered_px"],
        r["roofline_us_per_px"], r["ratio"], "yes" if r["within_10_percent"] else "no",
        r["packed_floor_us_per_px"], r["ratio_to_packed_floor"]))
lines.append("")
lines.append("RK4 composed from dep + 3 vec: %.3f us / px (measured rk4 pass: %.3f)" % (
    roof["rk4_composed"], roof["rk4"]))
table = "\n".join(lines) + "\n"
open(os.path.join(args.out, "table.md"), "w").write(table)
print(table)

try:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(7.5, 4))
    width = 0.22
    for i, scene in enumerate(SCENES):
        vals = [next(r["lic_us_per_covered_px"] for r in rows
                     if r["scene"] == scene and r["integrator"] == g) for g in INTEGRATORS]
        ax.bar([x + (i - 0.5) * width for x in range(3)], vals, width, label="ours, " + scene)
    ax.bar([x + 1.5 * width for x in range(3)], [roof[g] for g in INTEGRATORS], width,
           label="roofline (unpacked fetches)", color="gray")
    ax.plot([x + 1.5 * width for x in range(3)], [roof[g + "_packed"] for g in INTEGRATORS], "k_",
            markersize=18, label="floor of the packed fetches")
    ax.set_xticks(range(3))
    ax.set_xticklabels(["Euler", "RK2", "RK4"])
    ax.set_ylabel("us per covered pixel")
    ax.set_title("LIC stage against the roofline (%d steps of 0.25 px each way, %dx%d)" % (
        args.steps, args.size, args.size))
    ax.legend()
    fig.tight_layout()
    fig.savefig(os.path.join(args.out, "roofline.png"), dpi=110)
except ImportError:
    print("(matplotlib missing: no plot)")
