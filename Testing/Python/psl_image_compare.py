"""Image comparisons of the ParaView tests (numpy on PNG screenshots).

covered: pixels that are not background (black) in either image. Statistics as the C++ tests'
(psl_image_metrics): fraction of covered pixels within 1/255 on every channel, the maximum, and
the worst mean over 8-row bands (in 1/255)."""
import numpy as np
from vtkmodules.vtkIOImage import vtkPNGReader
from vtkmodules.util.numpy_support import vtk_to_numpy


def read_png(path):
    r = vtkPNGReader()
    r.SetFileName(path)
    r.Update()
    img = r.GetOutput()
    w, h, _ = img.GetDimensions()
    a = vtk_to_numpy(img.GetPointData().GetScalars()).reshape(h, w, -1)[:, :, :3]
    return a.astype(np.int32)


def compare(a, b):
    """Statistics of |a - b| over the covered pixels of either image."""
    if a.shape != b.shape:
        return {"ok_shape": False}
    covered = (a.max(axis=2) > 0) | (b.max(axis=2) > 0)
    d = np.abs(a - b).max(axis=2)
    n = int(covered.sum())
    if n == 0:
        return {"ok_shape": True, "covered": 0, "within1": 0.0, "max": 0, "band": 0.0}
    within = float((d[covered] <= 1).sum()) / n
    worst = 0.0
    for y in range(0, d.shape[0], 8):
        c = covered[y:y + 8]
        if c.sum() > 0:
            worst = max(worst, float(d[y:y + 8][c].mean()))
    return {"ok_shape": True, "covered": n, "within1": within, "max": int(d[covered].max()),
            "band": worst, "mean": float(d[covered].mean())}


def stripes_bounds_ok(st):
    """The stripes issue's bounds: 99.99% within 1/255, none worse than 16/255, no 8-row band
    with a mean above 0.25/255."""
    return (st.get("ok_shape") and st["covered"] > 0 and st["within1"] >= 0.9999 and
            st["max"] <= 16 and st["band"] <= 0.25)


def pieces_bounds_ok(st):
    """The stripes bounds for surfaces in pieces (ParaView's data partitions): none worse than
    16/255, no 8-row band above 0.25/255 mean, but 99.9% (not 99.99%) within 1/255: where the
    pieces of different ranks meet, their coincident seam triangles tie in depth, and a stripe's
    or a piece's depth comes from its own restricted projection, so a few seam pixels (7 of 26271
    at 3 ranks) take the other piece's triangle."""
    return (st.get("ok_shape") and st["covered"] > 0 and st["within1"] >= 0.999 and
            st["max"] <= 16 and st["band"] <= 0.25)


def baseline_ok(st):
    """Against a stored baseline (another llvmpipe build may round differently): 99% within
    1/255 and a mean under 0.5/255."""
    return (st.get("ok_shape") and st["covered"] > 0 and st["within1"] >= 0.99 and
            st["mean"] <= 0.5)


def write_verdict(ok_path, failures, what=""):
    """Print the failures and the result, and write ok_path only if there is none (the verdict of
    a ParaView script is a file: sys.exit() in pvbatch crashes ParaView 5.11's teardown)."""
    import os
    for f in failures:
        print("FAIL: " + f)
    if os.path.exists(ok_path):
        os.remove(ok_path)
    if not failures:
        with open(ok_path, "w") as f:
            f.write("ok\n")
    print("RESULT: %s%s" % ("PASS" if not failures else "FAIL", what))


def run_checks(checks, ok_path, what=""):
    """Run (name, callable returning (ok, text)) checks, print each, write the verdict."""
    failures = []
    for name, check in checks:
        ok, text = check()
        print("%-62s %s  %s" % (name, "PASS" if ok else "FAIL", text))
        if not ok:
            failures.append(name)
    write_verdict(ok_path, failures, what)


def report_results(results, ok_path, what=""):
    """Print (name, ok, text) results made already, one a line, and write the verdict."""
    failures = []
    for name, ok, text in results:
        print("%-70s %s  %s" % (name, "PASS" if ok else "FAIL", text))
        if not ok:
            failures.append(name)
    write_verdict(ok_path, failures, what)


def within(a, b, tol=2, mask=None):
    """The fraction of the covered pixels of either image (optionally within `mask`) whose
    channels differ by at most tol/255."""
    import numpy as np
    cov = (a.max(axis=2) > 0) | (b.max(axis=2) > 0)
    if mask is not None:
        cov &= mask
    if cov.sum() == 0:
        return 0.0
    return float((np.abs(a - b).max(axis=2)[cov] <= tol).mean())


def neighbour_contrast(img, mask=None):
    """Mean |difference| (1/255) of horizontally adjacent covered pixels' grey values (optionally
    within `mask`): a LIC shows > 4, a plainly shaded surface about 1."""
    g = img[:, :, :3].mean(axis=2)
    cov = img[:, :, :3].max(axis=2) > 0
    if mask is not None:
        cov = cov & mask
    inner = cov[:, 1:] & cov[:, :-1]
    return float(np.abs(g[:, 1:] - g[:, :-1])[inner].mean()) if inner.any() else 0.0


def lab_image(img):
    """CIELAB (L*, a*, b*) of an RGB image with values 0..255 (sRGB, D65)."""
    c = np.asarray(img, dtype=float)[..., :3] / 255
    lin = np.where(c <= 0.04045, c / 12.92, ((c + 0.055) / 1.055) ** 2.4)
    m = np.array([[0.4124564, 0.3575761, 0.1804375], [0.2126729, 0.7151522, 0.0721750],
                  [0.0193339, 0.1191920, 0.9503041]])
    xyz = lin @ m.T / np.array([0.95047, 1.0, 1.08883])
    f = np.where(xyz > 0.008856452, np.cbrt(xyz), xyz / 0.12841855 + 0.13793103)
    return np.stack([116 * f[..., 1] - 16, 500 * (f[..., 0] - f[..., 1]),
                     200 * (f[..., 1] - f[..., 2])], axis=-1)


def hsv_saturation(img):
    """HSV saturation (max - min) / max of an RGB image with values 0..255 (0 for black)."""
    c = np.asarray(img, dtype=float)[..., :3]
    mx, mn = c.max(axis=2), c.min(axis=2)
    return np.where(mx > 0, (mx - mn) / np.maximum(mx, 1e-9), 0.0)
