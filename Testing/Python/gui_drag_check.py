"""The analysis of gui_drag.sh: the screen dumps (xwd) of the same camera drag done twice, with
InteractiveLIC "Plain surface" (OUTDIR/plain_K.xwd: ParaView's LOD geometry without LIC, the
reference) and "Progressive" (OUTDIR/progressive_K.xwd), after each of its moves K and after it.

    gui_drag_check.py OUTDIR

In each dump the render view is found by its black background (the rows and columns of the
screen that are mostly black), and the surface is its non-black pixels. The same moves give the
same cameras, so each progressive dump's surface must cover the plain dump's: a stale stripe (rows
of an older camera) would put the silhouette elsewhere in its rows. Per dump: at most 0.1% of the
pixels covered by either differ, and no row differs by more than 2 pixels (the runs measured
0 and 0); the progressive dumps
must show LIC (a grey-level spread above 10 within the surface) and the camera must move (the
dumps of consecutive moves differ). The check itself must catch a stale stripe: each dump of a
move with 100 of its rows replaced by the previous move's must fail it. Writes OUTDIR/drag.png (the plain and the progressive view of
a middle move and after the drag) and exits 0 only if every dump passes.
"""
import struct
import sys

import numpy as np


def read_xwd(path):
    data = open(path, "rb").read()
    h = struct.unpack(">25I", data[:100])
    header_size, byte_order, width, height = h[0], h[7], h[4], h[5]
    bytes_per_line, ncolors = h[12], h[19]
    offset = header_size + 12 * ncolors
    step = bytes_per_line // width
    px = np.frombuffer(data[offset:offset + bytes_per_line * height], dtype=np.uint8)
    px = px.reshape(height, bytes_per_line)[:, :step * width].reshape(height, width, step)
    return np.ascontiguousarray(px[:, :, [2, 1, 0]] if byte_order == 0 else px[:, :, [1, 2, 3]])


def background(rgb):
    return rgb.max(axis=2) == 0


def view_of(rgb):
    """The view's box (the rows and columns that are at least 30% black background) and its
    pixels."""
    black = background(rgb)
    rows = np.nonzero(black.mean(axis=1) > 0.3)[0]
    cols = np.nonzero(black.mean(axis=0) > 0.3)[0]
    if len(rows) < 100 or len(cols) < 100:
        return None, None
    y0, y1, x0, x1 = rows.min(), rows.max() + 1, cols.min(), cols.max() + 1
    return (int(x0), int(y0), int(x1), int(y1)), rgb[y0:y1, x0:x1]


def main():
    import glob
    import os
    outdir = sys.argv[1]
    names = sorted(os.path.basename(p)[len("progressive_"):-4]
                   for p in glob.glob(os.path.join(outdir, "progressive_*.xwd")))
    names = sorted([n for n in names if n.isdigit()], key=int) + [n for n in names if not n.isdigit()]
    failures, shown, previous, previous_view = [], [], None, None
    for name in names:
        _, plain = view_of(read_xwd(os.path.join(outdir, "plain_%s.xwd" % name)))
        _, prog = view_of(read_xwd(os.path.join(outdir, "progressive_%s.xwd" % name)))
        if plain is None or prog is None or plain.shape != prog.shape:
            failures.append("move %s: no render view found in both dumps" % name)
            continue
        a, b = ~background(plain), ~background(prog)
        either = int((a | b).sum())
        differ = a ^ b
        share = float(differ.sum()) / max(either, 1)
        worst_row = int(differ.sum(axis=1).max())
        covered = prog[b]
        spread = float(covered.astype(float).mean(axis=1).std()) if len(covered) else 0.0
        moved = previous is None or bool((previous ^ b).sum() > 100)
        ok = either > 10000 and share <= 0.001 and worst_row <= 2 and spread > 10 and moved
        # the control: 100 rows of the previous move's dump in this one, a stale stripe
        if name.isdigit() and previous_view is not None and previous_view.shape == prog.shape:
            stale = prog.copy()
            mid = stale.shape[0] // 2
            stale[mid - 50:mid + 50] = previous_view[mid - 50:mid + 50]
            caught = int((a ^ ~background(stale)).sum(axis=1).max()) > 2
            ok = ok and caught
            if not caught:
                print("move %s: a simulated stale stripe is not caught" % name)
        previous_view = prog
        print("move %s: %d px covered, %.3f%% differ from the plain surface's, worst row %d px, "
              "grey spread %.1f%s  %s" % (name, either, 100 * share, worst_row, spread,
                                          "" if moved else ", the camera did not move",
                                          "PASS" if ok else "FAIL"))
        if not ok:
            failures.append("move %s" % name)
        previous = b
        if name in ("4", "after"):
            shown += [plain, prog]
    if shown:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        h = min(v.shape[0] for v in shown)
        plt.imsave(os.path.join(outdir, "drag.png"), np.concatenate([v[:h] for v in shown], axis=1))
    for f in failures:
        print("FAIL: " + f)
    print("RESULT: %s (%d moves)" % ("FAIL" if failures else "PASS", len(names)))
    sys.exit(1 if failures or not names else 0)


if __name__ == "__main__":
    main()
