#!/usr/bin/env python3
"""Ours against ParaView 5.11's built-in "Surface LIC": frame time at equal settings.

Scene: the Utah teapot in Crawfis' tornado (a 128^3 vtkImageData) resampled to point vectors
(vtkProbeFilter; the built-in needs point vectors), 800x800, RK4, 40 steps each way, no enhanced
LIC, no contrast enhancement, vectors normalised, same camera. Both run single-threaded llvmpipe
(LP_NUM_THREADS=1) in alternating rounds in this one run; each round renders one warm-up frame and
FRAMES timed frames per implementation. Prints JSON and a table; writes a plot and both images.

Step size: our StepSize is in pixels along a unit image-space vector. The built-in turns its
StepSize s into s*sqrt(2) pixels on a square viewport (vtkSurfaceLICInterface::ApplyLIC scales it by
sqrt(1/W^2 + 1/H^2) in texture space), so it gets s = ours / sqrt(2) for streaks of equal length.
The work per frame does not depend on the step size for either implementation.

Usage (scripts/bench builtin runs it): compare_builtin.py --build BUILD --out DIR [--rounds 3] [--frames 5]
"""
import argparse
import json
import math
import os
import statistics
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))


def run(cmd, env):
    res = subprocess.run(cmd, env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    if res.returncode != 0:
        sys.stderr.write(res.stdout[-4000:])
        raise SystemExit("failed: " + " ".join(cmd))
    return res.stdout


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--build", required=True)
    ap.add_argument("--out", required=True)
    ap.add_argument("--rounds", type=int, default=3)
    ap.add_argument("--frames", type=int, default=5)
    ap.add_argument("--size", type=int, default=800)
    ap.add_argument("--steps", type=int, default=40)
    ap.add_argument("--step-size", type=float, default=0.25)
    ap.add_argument("--volume", type=int, default=128)
    args = ap.parse_args()
    os.makedirs(args.out, exist_ok=True)
    env = dict(os.environ, LP_NUM_THREADS="1")
    bench = os.path.join(args.build, "bin", "psl_bench")
    vtp = os.path.join(args.out, "teapot_tornado128.vtp")
    common = ["--width", str(args.size), "--height", str(args.size), "--volume", str(args.volume),
              "--steps", str(args.steps), "--step-size", str(args.step_size)]
    out = run([bench, "--scene", "teapot-points", "--write-vtp", vtp, "--write-only"] + common, env)
    camera = [l.split(" ", 1)[1] for l in out.splitlines() if l.startswith("camera ")][0]

    ours, builtin = [], []
    for r in range(args.rounds):
        js = os.path.join(args.out, "psl_round%d.json" % r)
        run([bench, "--scene", "teapot-points", "--frames", str(args.frames), "--warmup", "1",
             "--json", js, "--png", os.path.join(args.out, "psl.png")] + common, env)
        ours.append(json.load(open(js)))
        jb = os.path.join(args.out, "builtin_round%d.json" % r)
        run(["pvbatch", os.path.join(HERE, "builtin_surface_lic.py"), "--input", vtp,
             "--vectors", "Velocity", "--width", str(args.size), "--height", str(args.size),
             "--steps", str(args.steps), "--step-size", "%.6f" % (args.step_size / math.sqrt(2)),
             "--frames", str(args.frames), "--warmup", "1", "--camera=" + camera,
             "--enhanced", "0", "--contrast", "0", "--normalize", "1",
             "--out-png", os.path.join(args.out, "builtin.png"), "--json", jb], env)
        builtin.append(json.load(open(jb)))

    t_ours = [t for d in ours for t in d["frame_times_s"]]
    t_builtin = [t for d in builtin for t in d["frame_times_s"]]
    m_ours, m_builtin = statistics.median(t_ours), statistics.median(t_builtin)
    result = {
        "scene": "teapot in 128^3 tornado, point vectors, %dx%d" % (args.size, args.size),
        "settings": {"integrator": "RK4", "steps_each_way": args.steps,
                     "step_px": args.step_size, "builtin_StepSize": args.step_size / math.sqrt(2),
                     "enhanced": False, "contrast": False, "LP_NUM_THREADS": 1,
                     "rounds": args.rounds, "frames_per_round": args.frames},
        "ours_frame_times_s": t_ours,
        "builtin_frame_times_s": t_builtin,
        "ours_median_s": m_ours,
        "builtin_median_s": m_builtin,
        "ratio_builtin_over_ours": m_builtin / m_ours,
        "ours_stage_times_s": ours[-1].get("stages_s", {}),
        "round_ratios": [statistics.median(b["frame_times_s"]) / statistics.median(o["frame_times_s"])
                         for o, b in zip(ours, builtin)],
    }
    with open(os.path.join(args.out, "compare_builtin.json"), "w") as f:
        json.dump(result, f, indent=2)
    print(json.dumps({k: v for k, v in result.items() if not k.endswith("frame_times_s")}))
    print()
    print("| implementation | median frame (s) | min (s) | max (s) | frames |")
    print("|---|---|---|---|---|")
    for name, ts in (("ours (vtkParallelSurfaceLICPass)", t_ours),
                     ("ParaView 5.11 built-in Surface LIC", t_builtin)):
        print("| %s | %.3f | %.3f | %.3f | %d |" % (name, statistics.median(ts), min(ts), max(ts), len(ts)))
    print("| **speed-up (built-in / ours)** | **%.2fx** | | | |" % result["ratio_builtin_over_ours"])
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, ax = plt.subplots(figsize=(6, 3.5))
        ax.boxplot([t_ours, t_builtin], labels=["ours", "ParaView 5.11\nSurface LIC"], vert=False)
        ax.set_xlabel("frame time (s), 800x800, RK4 40 steps, LP_NUM_THREADS=1")
        ax.set_title("speed-up %.2fx (medians %.3f s vs %.3f s)" % (m_builtin / m_ours, m_ours, m_builtin))
        fig.tight_layout()
        fig.savefig(os.path.join(args.out, "compare_builtin.png"), dpi=100)
    except ImportError:
        pass
    print("\nfiles: %s/{compare_builtin.json,compare_builtin.png,psl.png,builtin.png}" % args.out)


if __name__ == "__main__":
    main()
