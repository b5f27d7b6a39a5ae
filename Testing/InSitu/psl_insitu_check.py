"""The check of an in situ run (Testing/InSitu/insitu.cmake; pvpython: numpy and the tests' psl_image_compare).

    psl_insitu_check.py OUT --ranks N --steps S [--reference DIR] [--no-lic-steps K,K|all]
                        [--warned-steps K,K|all] [--empty-step K] [--period P]

OUT holds what psl_insitu_run.sh left: the simulation's exit code (sim.rc) and log (sim.log),
its timings (timings.csv) and the frames (insitu_NNNN.png). Checks, printing the numbers:
- the simulation exited with 0 and wrote a timing for every step, and a frame for every step;
- every rank reported every frame (the script's "psl_insitu_frame RANK STEP" lines);
- with --reference DIR (a 1-rank run's frames): every frame other than the --empty-step and
  the --no-lic-steps ones within 1/255 of that run's on every channel of every pixel (the maximum difference is printed
  with the share of pixels that differ at all);
- --no-lic-steps: those frames show a plain surface (the mean difference of horizontally
  adjacent pixels' grey values, about 1/255 on a smoothly coloured surface, is under a third of
  the LIC frames'), the others the LIC;
- --warned-steps: for those frames, rank 0's report of the representation's warning names every
  rank (the plugin gathers each rank's warning), and for the others there is none;
- --period P (the animated LIC): every frame's phase (rank 0's report from the stage plan) is
  its time / P modulo 1, and consecutive frames differ (the streaks move);
- --empty-step K: frame K shows only part of the slice (the empty ranks' slabs are missing:
  between 20% and 80% of the reference frame's covered pixels).
Writes OUT.ok only if all hold; prints RESULT: PASS or FAIL.
"""
import argparse
import csv
import os
import re
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))), "Python"))
import psl_image_compare as pic  # noqa: E402


def steps_option(text, steps):
    if not text:
        return set()
    if text == "all":
        return set(range(steps))
    return {int(v) for v in text.split(",")}


def covered(img):
    return img.max(axis=2) > 0


def frame_reports(log):
    """{(rank, step): (time, phase, warning)} from the script's lines (the ranks' lines may
    interleave)."""
    found = {}
    pattern = r"psl_insitu_frame (\d+) (\d+) (\S+) (\S+) ?(.*?)(?=psl_insitu_frame|\n|$)"
    for m in re.finditer(pattern, log):
        found[(int(m.group(1)), int(m.group(2)))] = (float(m.group(3)), m.group(4),
                                                       m.group(5).strip())
    return found


def main():
    p = argparse.ArgumentParser()
    p.add_argument("out")
    p.add_argument("--ranks", type=int, required=True)
    p.add_argument("--steps", type=int, required=True)
    p.add_argument("--reference")
    p.add_argument("--no-lic-steps")
    p.add_argument("--warned-steps")
    p.add_argument("--empty-step", type=int, default=-1)
    p.add_argument("--period", type=float, help="the animated LIC's period: check the phases")
    a = p.parse_args()
    out, n = a.out, a.steps
    no_lic = steps_option(a.no_lic_steps, n)
    warned = steps_option(a.warned_steps, n)
    results = []

    def check(name, ok, text):
        results.append((name, bool(ok), text))

    rc_path = os.path.join(out, "sim.rc")
    rc = open(rc_path).read().strip() if os.path.exists(rc_path) else "missing"
    check("the simulation exited with 0", rc == "0", "exit code %s" % rc)
    rows = []
    if os.path.exists(os.path.join(out, "timings.csv")):
        with open(os.path.join(out, "timings.csv")) as f:
            rows = list(csv.DictReader(f))
    check("a timing for every step", len(rows) == n, "%d of %d" % (len(rows), n))
    paths = [os.path.join(out, "insitu_%04d.png" % k) for k in range(n)]
    missing = [os.path.basename(q) for q in paths if not os.path.exists(q)]
    check("a frame for every step", not missing, "missing %s" % missing if missing else "%d" % n)
    log = open(os.path.join(out, "sim.log"), errors="replace").read()
    reports = frame_reports(log)
    absent = [(r, k) for r in range(a.ranks) for k in range(n) if (r, k) not in reports]
    check("every rank reported every frame", not absent, "absent (rank, step): %s" % absent[:8])
    if missing:
        return finish(out, results)
    images = [pic.read_png(q) for q in paths]
    lic_contrast = [pic.neighbour_contrast(images[k]) for k in range(n) if k not in no_lic]
    lic_level = float(np.median(lic_contrast)) if lic_contrast else 0.0
    for k in range(n):
        c = pic.neighbour_contrast(images[k])
        if k in no_lic:
            limit = lic_level / 3 if lic_contrast else 2.0
            check("frame %d: a plain surface (no LIC)" % k, covered(images[k]).sum() > 1000 and c < limit,
                  "contrast %.2f/255 (LIC frames %.2f), %d px" % (c, lic_level, covered(images[k]).sum()))
        else:
            check("frame %d: the LIC" % k, c > 4.0, "contrast %.2f/255" % c)
        time, phase, warning = reports.get((0, k), (0.0, "-", ""))
        if a.period:
            want = (time / a.period) % 1.0
            ok = phase != "-" and abs(float(phase) - want) < 1e-4
            check("frame %d: the animated LIC's phase is time / period" % k, ok,
                  "phase %s at time %.6f (want %.6f)" % (phase, time, want))
            if k > 0:
                st = np.abs(images[k] - images[k - 1]).max(axis=2)
                check("frame %d: the streaks moved" % k, st.mean() > 2.0,
                      "mean change %.2f/255" % st.mean())
        if k in warned:
            named = [r for r in range(a.ranks) if ("rank %d:" % r) in warning or a.ranks == 1]
            check("frame %d: every rank warned" % k, warning and len(named) == a.ranks,
                  "%r" % warning[:160])
        else:
            check("frame %d: no warning" % k, not warning, "%r" % warning[:160])
    if a.reference:
        compare_reference(a, images, no_lic, check)
    return finish(out, results)


def compare_reference(a, images, no_lic, check):
    for k, img in enumerate(images):
        ref_path = os.path.join(a.reference, "insitu_%04d.png" % k)
        if not os.path.exists(ref_path):
            check("frame %d against the 1-rank run's" % k, False, "no %s" % ref_path)
            continue
        ref = pic.read_png(ref_path)
        if ref.shape != img.shape:
            check("frame %d against the 1-rank run's" % k, False, "sizes differ")
            continue
        d = np.abs(ref - img).max(axis=2)
        cov = covered(ref) | covered(img)
        if k in no_lic:
            continue  # (a plain surface: checked above)
        if k == a.empty_step:
            share = covered(img).sum() / max(1, covered(ref).sum())
            check("frame %d (empty on some ranks): part of the slice" % k, 0.2 <= share <= 0.8,
                  "%.1f%% of the reference's covered pixels" % (100 * share))
            continue
        check("frame %d within 1/255 of the 1-rank run's" % k, d.max() <= 1,
              "max %d/255, %.4f%% of %d covered px differ, mean %.4f/255" % (
                  d.max(), 100.0 * (d[cov] > 0).mean(), cov.sum(), d[cov].mean()))


def finish(out, results):
    failures = []
    for name, ok, text in results:
        print("%-58s %s  %s" % (name, "PASS" if ok else "FAIL", text))
        if not ok:
            failures.append(name)
    if os.path.exists(out + ".ok"):
        os.remove(out + ".ok")
    if not failures:
        with open(out + ".ok", "w") as f:
            f.write("ok\n")
    print("RESULT: %s" % ("PASS" if not failures else "FAIL (%s)" % "; ".join(failures)))
    return 0 if not failures else 1


if __name__ == "__main__":
    sys.exit(main())
