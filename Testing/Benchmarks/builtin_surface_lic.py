r"""Benchmark ParaView 5.11's built-in "Surface LIC" representation.

Run with pvbatch (it needs an X display; use Xvfb on a headless machine)::

    LP_NUM_THREADS=1 xvfb-run -a -s "-screen 0 1920x1080x24" \
        pvbatch Testing/Benchmarks/builtin_surface_lic.py \
            --input surface.vtp --vectors V \
            --width 800 --height 800 --steps 40 --step-size 0.25 \
            --frames 5 --warmup 1 \
            --camera "px,py,pz,fx,fy,fz,ux,uy,uz,viewangle" \
            --out-png lic.png --json lic.json

The script loads a ``.vtp`` file that carries a *point* vector array
(``--vectors``) and point normals, shows it with the 'Surface LIC'
representation configured as a plain single-pass LIC, renders ``--warmup``
untimed frames and then ``--frames`` timed frames, and writes the timings
(JSON) and a screenshot of the final view (PNG).

What the built-in parameters mean in ParaView 5.11 (VTK module
RenderingLICOpenGL2, classes vtkSurfaceLICInterface and
vtkLineIntegralConvolution2D):

* ``NumberOfSteps`` counts steps in *each* direction.  The kernel is a box
  filter over ``2*NumberOfSteps + 1`` noise samples (the seed plus
  NumberOfSteps backward and NumberOfSteps forward RK4 steps), divided by
  how many of them were actually taken (a step whose four vector samples
  are all zero is not counted).
* ``StepSize`` is documented as "in pixels", but vtkSurfaceLICInterface::
  ApplyLIC turns it into texture-coordinate units as
  ``h = StepSize * sqrt(1/W**2 + 1/H**2)`` (W x H = viewport size), and the
  vectors are divided by (W, H) and, with NormalizeVectors on, scaled to
  unit length in texture space.  For a square W == H viewport one step
  therefore moves ``sqrt(2) * StepSize`` pixels, whatever the direction
  (0.354 px for StepSize 0.25, so 40 steps reach about 14.1 px each way).
  With NormalizeVectors off, one step moves
  ``StepSize * sqrt(1/W**2 + 1/H**2) * |v_view|`` pixels (square view).
  For W != H the step length depends on the direction.
* Noise: with GenerateNoiseTexture 0 (used here) the noise is VTK's
  built-in 200x200 Gaussian noise image (vtkLICRandomNoise2D::
  GetNoiseResource, intensities 0..206 of 255), repeated over the screen
  at about one noise texel per pixel.  ParaView's NoiseTextureSize (128) and
  NoiseGrainSize (2) apply only when GenerateNoiseTexture is 1.

Vectors must be *point* data.  The representation offers only point arrays
in SelectInputVectors, and if it is forced to ['CELLS', name] it neither
warns nor converts: vtkSurfaceLICMapper uploads the cell array as the
per-vertex attribute ``vecsMC`` (vertex i gets cell i's vector), so the
streaks are wrong.  The script refuses cell arrays for that reason.

Other settings: background black (colour palette off), no orientation axes,
FXAA off by default (pvbatch's RenderView turns it on; it would add a
post-process pass that blurs the LIC), default lighting (ParaView's light
kit: UseLight 1, KeyLightIntensity 0.75), solid white surface colour.  In
Blend mode (default) a pixel is ``LICIntensity * lic + (1 - LICIntensity) *
lit_white`` with LICIntensity 0.8; MaskOnSurface 1 (default) with
MaskThreshold 0 masks only fragments whose projected vector is exactly 0.

Caching: in the OpenGL2 backend, vtkSurfaceLICMapper::RenderPiece (used
through vtkCompositeSurfaceLICMapper) runs every stage each time the mapper
draws: geometry into an FBO, gather vectors, the LIC, combining with the
scalar colours, and copying to the screen.  The NeedTo*() skip tests
declared in vtkSurfaceLICInterface.h are not called.  ParaView's
StillRender() also redraws every prop.  Even so, to make sure that each
timed frame is a full recomputation, the camera is by default moved back and
forth by a tiny azimuth (``--jitter-deg``, 0.01 degrees) between frames.
The jitter pattern ends on the exact requested camera, so the last timed
frame and the screenshot use it.  ``--jitter-deg 0`` turns the jitter off
(use it to check that static re-renders cost the same).

Every Render() is followed by glFinish (vtkOpenGLRenderWindow::
WaitForCompletion), inside the timed region, so that asynchronous GPU/llvmpipe
work is counted in the frame it belongs to.
"""

import argparse
import json
import math
import os
import statistics
import sys
import time

from paraview.simple import (  # noqa: E402  (pvbatch provides paraview)
    CreateView,
    GetParaViewSourceVersion,
    GetParaViewVersion,
    SaveScreenshot,
    SetActiveView,
    Show,
    XMLPolyDataReader,
)
import paraview.simple as pvs


# EnhanceContrast values (vtkSurfaceLICInterface enum -> ParaView label).
CONTRAST_MODES = {
    0: "Off",            # ENHANCE_CONTRAST_OFF
    1: "LIC Only",       # ENHANCE_CONTRAST_LIC   (inside the LIC stages)
    2: "LIC and Color",  # ENHANCE_CONTRAST_BOTH
    3: "Color Only",     # ENHANCE_CONTRAST_COLOR (after colour blending)
}


def parse_args(argv):
    p = argparse.ArgumentParser(
        description="Time frames of ParaView's built-in Surface LIC.")
    p.add_argument("--input", required=True, help="input .vtp file")
    p.add_argument("--vectors", required=True,
                   help="name of the point vector array")
    p.add_argument("--width", type=int, default=800)
    p.add_argument("--height", type=int, default=800)
    p.add_argument("--steps", type=int, default=40,
                   help="NumberOfSteps (per direction)")
    p.add_argument("--step-size", type=float, default=0.25,
                   help="StepSize (ParaView 'pixel' units, see docstring)")
    p.add_argument("--frames", type=int, default=5, help="timed frames")
    p.add_argument("--warmup", type=int, default=1, help="untimed frames")
    p.add_argument("--camera", required=True,
                   help="px,py,pz,fx,fy,fz,ux,uy,uz,viewangle")
    p.add_argument("--out-png", required=True)
    p.add_argument("--json", required=True)
    p.add_argument("--enhanced", type=int, choices=(0, 1), default=0,
                   help="EnhancedLIC: 2-pass LIC with edge enhancement "
                        "(ParaView's default is 1; default here 0)")
    p.add_argument("--contrast", type=int, choices=sorted(CONTRAST_MODES),
                   default=0,
                   help="EnhanceContrast: 0 Off, 1 LIC Only, "
                        "2 LIC and Color, 3 Color Only")
    p.add_argument("--normalize", type=int, choices=(0, 1), default=1,
                   help="NormalizeVectors")
    p.add_argument("--lic-intensity", type=float, default=0.8,
                   help="LICIntensity for Blend colour mode (ParaView "
                        "default 0.8; 1.0 shows the LIC alone)")
    p.add_argument("--color-mode", choices=("Blend", "Multiply"),
                   default="Blend", help="ColorMode (ParaView default Blend)")
    p.add_argument("--mask-on-surface", type=int, choices=(0, 1), default=1,
                   help="MaskOnSurface (ParaView default 1)")
    p.add_argument("--fxaa", type=int, choices=(0, 1), default=0,
                   help="RenderView UseFXAA (pvbatch default 1; off here "
                        "so no post-process pass blurs the LIC)")
    p.add_argument("--jitter-deg", type=float, default=0.01,
                   help="camera azimuth toggled between frames to force "
                        "re-rendering; 0 disables")
    p.add_argument("--baseline-surface", type=int, choices=(0, 1), default=0,
                   help="after the LIC run, also time the same frames with "
                        "the plain 'Surface' representation (geometry-only "
                        "cost); reported as surface_* in the JSON")
    return p.parse_args(argv)


def parse_camera(text):
    vals = [float(v) for v in text.split(",")]
    if len(vals) != 10:
        raise SystemExit("--camera needs 10 comma-separated numbers, got %d"
                         % len(vals))
    return vals[0:3], vals[3:6], vals[6:9], vals[9]


def apply_camera(view, cam, azimuth_deg=0.0):
    """Set the exact camera, then optionally rotate by a tiny azimuth."""
    pos, foc, up, angle = cam
    view.CameraParallelProjection = 0
    view.CameraPosition = pos
    view.CameraFocalPoint = foc
    view.CameraViewUp = up
    view.CameraViewAngle = angle
    if azimuth_deg:
        c = view.GetActiveCamera()
        c.Azimuth(azimuth_deg)
        # Push the modified vtkCamera state back into the proxy properties so
        # the proxy and the VTK object agree.
        view.CameraPosition = list(c.GetPosition())
        view.CameraViewUp = list(c.GetViewUp())


def prop(proxy, name):
    """Plain-Python (JSON-serialisable) value of a proxy property."""
    value = proxy.GetPropertyValue(name)
    if isinstance(value, (str, int, float)) or value is None:
        return value
    try:
        items = [v for v in value]
    except TypeError:
        return str(value)
    # Enumerations come back as a one-element sequence of their label.
    if len(items) == 1 and isinstance(items[0], str):
        return items[0]
    return items


def gl_info(render_window):
    info = {}
    try:
        caps = render_window.ReportCapabilities() or ""
        for line in caps.splitlines():
            for key in ("OpenGL vendor string", "OpenGL renderer string",
                        "OpenGL version string"):
                if line.strip().startswith(key):
                    info[key] = line.split(":", 1)[1].strip()
    except Exception:  # pragma: no cover - informational only
        pass
    return info


def time_frames(view, cam, warmup, frames, jitter_deg):
    """Render warmup + frames frames, timing each timed one.

    Each Render() is StillRender() + glFinish.  Consecutive frames alternate
    between the exact camera and the camera rotated by jitter_deg azimuth,
    ending on the exact camera.  Returns per-frame wall, main-thread CPU and
    whole-process CPU times (seconds) plus the first render's times.
    """
    render_window = view.GetRenderWindow()

    def timed_render(offset):
        apply_camera(view, cam, offset)
        w0 = time.perf_counter()
        t0 = time.thread_time()
        p0 = time.process_time()
        view.StillRender()
        render_window.WaitForCompletion()  # glFinish
        return (time.perf_counter() - w0, time.thread_time() - t0,
                time.process_time() - p0)

    n_total = warmup + frames
    offsets = [jitter_deg if (n_total - 1 - i) % 2 else 0.0
               for i in range(n_total)]
    times = [timed_render(o) for o in offsets]
    timed = times[warmup:]
    return {
        "first": times[0],      # includes shader compilation etc.
        "warmup_wall": [t[0] for t in times[:warmup]],
        "wall": [t[0] for t in timed],
        "thread": [t[1] for t in timed],
        "process": [t[2] for t in timed],
    }


def main(argv):
    args = parse_args(argv)
    cam = parse_camera(args.camera)
    if args.frames < 1:
        raise SystemExit("--frames must be >= 1")

    # Don't let paraview.simple reset the camera on the first Render().
    if hasattr(pvs, "_DisableFirstRenderCameraReset"):
        pvs._DisableFirstRenderCameraReset()

    reader = XMLPolyDataReader(FileName=[args.input])
    reader.UpdatePipeline()
    point_arrays = list(reader.PointData.keys())
    cell_arrays = list(reader.CellData.keys())
    if args.vectors not in point_arrays:
        where = " (it is a cell array)" if args.vectors in cell_arrays else ""
        raise SystemExit(
            "point vector array %r not found%s; point arrays: %s. The "
            "built-in Surface LIC needs point vectors: a cell array is "
            "accepted silently but uploaded as a per-vertex attribute "
            "(point i gets cell i's vector), which gives a wrong LIC.  "
            "Convert with CellDatatoPointData first."
            % (args.vectors, where, point_arrays))
    ncomp = reader.PointData[args.vectors].GetNumberOfComponents()
    if ncomp != 3:
        raise SystemExit("array %r has %d components, need 3"
                         % (args.vectors, ncomp))
    normals = next((n for n in point_arrays if n.lower() == "normals"), None)

    view = CreateView("RenderView")
    SetActiveView(view)
    view.ViewSize = [args.width, args.height]
    view.OrientationAxesVisibility = 0
    if view.GetProperty("UseColorPaletteForBackground") is not None:
        view.UseColorPaletteForBackground = 0
    if view.GetProperty("BackgroundColorMode") is not None:
        view.BackgroundColorMode = "Single Color"
    view.Background = [0.0, 0.0, 0.0]
    view.UseFXAA = args.fxaa
    view.UseToneMapping = 0
    view.EnableRenderOnInteraction = 0

    disp = Show(reader, view)
    disp.Representation = "Surface LIC"
    # Solid (white) scalar colour.  ColorBy(disp, None) is broken in 5.11
    # ("invalid association string 'NONE'"), so clear the array directly.
    disp.ColorArrayName = ["POINTS", ""]
    disp.DiffuseColor = [1.0, 1.0, 1.0]
    disp.AmbientColor = [1.0, 1.0, 1.0]
    if normals is not None:
        disp.SelectNormalArray = normals
    disp.SelectInputVectors = ["POINTS", args.vectors]
    # Plain single-pass LIC settings.
    disp.NumberOfSteps = args.steps
    disp.StepSize = args.step_size
    disp.NormalizeVectors = args.normalize
    disp.EnhancedLIC = args.enhanced
    disp.EnhanceContrast = CONTRAST_MODES[args.contrast]
    disp.AntiAlias = 0
    disp.MaskOnSurface = args.mask_on_surface
    disp.MaskThreshold = 0.0
    disp.MaskIntensity = 0.0
    disp.ColorMode = args.color_mode
    disp.LICIntensity = args.lic_intensity
    disp.MapModeBias = 0.0
    disp.GenerateNoiseTexture = 0          # VTK's built-in 200x200 noise
    disp.CompositeStrategy = "AUTO"
    disp.UseLICForLOD = 0

    lic = time_frames(view, cam, args.warmup, args.frames, args.jitter_deg)
    wall, thread, proc = lic["wall"], lic["thread"], lic["process"]
    first = lic["first"]

    # The last timed frame used the exact camera; screenshot at view size.
    apply_camera(view, cam)
    os.makedirs(os.path.dirname(os.path.abspath(args.out_png)), exist_ok=True)
    SaveScreenshot(args.out_png, view,
                   ImageResolution=[args.width, args.height],
                   TransparentBackground=0)

    vcam = view.GetActiveCamera()
    applied = (list(vcam.GetPosition()), list(vcam.GetViewUp()))

    settings = {
        "input": os.path.abspath(args.input),
        "vectors": args.vectors,
        "normals_array": normals,
        "width": args.width,
        "height": args.height,
        "frames": args.frames,
        "warmup": args.warmup,
        "camera": {
            "position": cam[0], "focal_point": cam[1],
            "view_up": cam[2], "view_angle": cam[3],
            "parallel_projection": 0,
            "applied_position": applied[0],
            "applied_view_up": applied[1],
        },
        "jitter_azimuth_deg": args.jitter_deg,
        "ViewSize": prop(view, "ViewSize"),
        "Representation": prop(disp, "Representation"),
        "SelectInputVectors": prop(disp, "SelectInputVectors"),
        "NumberOfSteps": prop(disp, "NumberOfSteps"),
        "NumberOfSteps_semantics": "per direction; 2N+1 samples",
        "StepSize": prop(disp, "StepSize"),
        "StepSize_pixels_per_step": (
            args.step_size * math.sqrt(1.0 / args.width ** 2 +
                                       1.0 / args.height ** 2) *
            min(args.width, args.height)
            if args.width == args.height else None),
        "NormalizeVectors": prop(disp, "NormalizeVectors"),
        "EnhancedLIC": prop(disp, "EnhancedLIC"),
        "EnhanceContrast": prop(disp, "EnhanceContrast"),
        "AntiAlias": prop(disp, "AntiAlias"),
        "MaskOnSurface": prop(disp, "MaskOnSurface"),
        "MaskThreshold": prop(disp, "MaskThreshold"),
        "MaskIntensity": prop(disp, "MaskIntensity"),
        "ColorMode": prop(disp, "ColorMode"),
        "LICIntensity": prop(disp, "LICIntensity"),
        "MapModeBias": prop(disp, "MapModeBias"),
        "GenerateNoiseTexture": prop(disp, "GenerateNoiseTexture"),
        "noise": "VTK built-in 200x200 Gaussian noise, ~1 texel/pixel",
        "CompositeStrategy": prop(disp, "CompositeStrategy"),
        "UseFXAA": prop(view, "UseFXAA"),
        "background": prop(view, "Background"),
        "LP_NUM_THREADS": os.environ.get("LP_NUM_THREADS"),
        "GALLIUM_DRIVER": os.environ.get("GALLIUM_DRIVER"),
    }

    surface = None
    if args.baseline_surface:
        disp.Representation = "Surface"
        surface = time_frames(view, cam, args.warmup, args.frames,
                              args.jitter_deg)

    result = {
        "frame_times_s": wall,
        "median_s": statistics.median(wall),
        "mean_s": statistics.mean(wall),
        "min_s": min(wall),
        "frame_thread_cpu_s": thread,
        "frame_process_cpu_s": proc,
        "median_thread_cpu_s": statistics.median(thread),
        "median_process_cpu_s": statistics.median(proc),
        "first_render_s": first[0],
        "warmup_times_s": lic["warmup_wall"],
        "settings": settings,
        "paraview_version": GetParaViewSourceVersion(),
        "paraview_version_tuple": str(GetParaViewVersion()),
        "opengl": gl_info(view.GetRenderWindow()),
    }
    os.makedirs(os.path.dirname(os.path.abspath(args.json)), exist_ok=True)
    if surface is not None:
        result["surface_frame_times_s"] = surface["wall"]
        result["surface_median_s"] = statistics.median(surface["wall"])
        result["surface_median_process_cpu_s"] = statistics.median(
            surface["process"])
        result["lic_minus_surface_median_s"] = (
            result["median_s"] - result["surface_median_s"])
    text = json.dumps(result, indent=2)   # serialise fully before writing
    with open(args.json, "w") as f:
        f.write(text + "\n")
    print("frames (s):", " ".join("%.4f" % t for t in wall))
    print("median %.4f s  (thread cpu %.4f s, process cpu %.4f s), "
          "first render %.4f s" % (result["median_s"],
                                   result["median_thread_cpu_s"],
                                   result["median_process_cpu_s"], first[0]))
    if surface is not None:
        print("plain Surface median %.4f s" % result["surface_median_s"])


if __name__ == "__main__":
    main(sys.argv[1:])
