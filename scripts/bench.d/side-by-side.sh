#!/usr/bin/env bash
# Surface, the built-in Surface LIC and ours on the same display, at 1 and 3 ranks: one figure
# (a row per rank count) and, for each representation, its 3-rank image against its separate
# 1-rank run over the covered pixels. Extra Name=Value arguments are set on both LIC
# representations (Testing/Python/side_by_side.py). Writes out/side-by-side/: the PNGs,
# side_by_side.png, side_by_side.json and a table.
#   scripts/bench side-by-side [Name=Value ...]
source "$(dirname "${BASH_SOURCE[0]}")/../_common.sh"
psl_install
psl_build
OUT=$PSL_ROOT/out/side-by-side
mkdir -p "$OUT"
PLUGIN=$PSL_BUILD/lib/paraview-5.11/plugins/ParallelSurfaceLIC/ParallelSurfaceLIC.so
SCRIPT=$PSL_ROOT/Testing/Python/side_by_side.py
run_all() {
  LP_NUM_THREADS=1 pvbatch "$SCRIPT" "$PLUGIN" "$OUT" "$@"
  OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 LP_NUM_THREADS=1 \
    mpirun --oversubscribe -np 3 -x LP_NUM_THREADS -x DISPLAY \
    sh "$PSL_ROOT/Testing/Python/stagger.sh" pvbatch --symmetric "$SCRIPT" \
    "$PLUGIN" "$OUT" "$@"
}
psl_with_display run_all "$@" 2>&1 | grep -v "^$" | grep -iv "warning: could not\|^ *$" || true
/usr/bin/python3 - "$OUT" "$*" <<'PY'
import json, sys
import numpy as np
import matplotlib
matplotlib.use("Agg")
import matplotlib.image as mpimg
import matplotlib.pyplot as plt
out, settings = sys.argv[1], sys.argv[2]
tags = [("surface", "Surface"), ("builtin", "built-in Surface LIC"), ("ours", "Parallel Surface LIC")]
img = {(t, n): (mpimg.imread(f"{out}/{t}_np{n}.png")[:, :, :3] * 255).round().astype(int)
       for t, _ in tags for n in (1, 3)}
rows = []
for t, name in tags:
    a, b = img[(t, 1)], img[(t, 3)]
    covered = (a.max(axis=2) > 0) | (b.max(axis=2) > 0)
    d = np.abs(a - b).max(axis=2)[covered]
    rows.append({"representation": name, "covered": int(covered.sum()),
                 "within_1": float((d <= 1).mean()), "max": int(d.max())})
json.dump({"settings": settings, "np3_vs_np1": rows}, open(f"{out}/side_by_side.json", "w"), indent=1)
print("| representation | covered px | 3 ranks vs 1 rank: within 1/255 | max |\n|---|---|---|---|")
for r in rows:
    print(f"| {r['representation']} | {r['covered']} | {100 * r['within_1']:.2f}% | {r['max']}/255 |")
fig, axes = plt.subplots(2, 3, figsize=(12, 8.4))
for j, (t, name) in enumerate(tags):
    for i, n in enumerate((1, 3)):
        axes[i][j].imshow(img[(t, n)].astype(np.uint8))
        axes[i][j].set_title(f"{name}, {n} rank{'s' if n > 1 else ''}", fontsize=10)
        axes[i][j].axis("off")
if settings:
    fig.suptitle(settings, fontsize=9)
fig.tight_layout()
fig.savefig(f"{out}/side_by_side.png", dpi=80)
print(f"figure: {out}/side_by_side.png")
PY
