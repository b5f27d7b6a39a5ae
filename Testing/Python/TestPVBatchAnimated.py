"""pvbatch test and demo: the animated LIC through ParaView's animation (SaveAnimation).

    [mpirun -np N] pvbatch --symmetric TestPVBatchAnimated.py PLUGIN OUTDIR [--frames F]
                           [--reference DIR] [--gif PATH]

The teapot scene with AnimateLIC on and AnimationPeriod 1, the view time animated over
[0, (F - 1) / F] in F frames (a Sequence animation), so that the F frames are one seamless cycle.
SaveAnimation writes OUTDIR/frame.NNNN.png. Checks:
- consecutive frames differ (mean over the covered pixels above 2/255), and the frame after the
  last (view time 1, phase 1) equals the first: the loop is seamless;
- the stage plan names the animated kernel;
- AnimateLIC off: the still kernel again, and an AnimationPhase set then has no effect and says
  so (the warning names it);
- OrientedLIC on: the oriented kernel (the plan says forward only), an image unlike the box
  kernel's (mean above 4/255), and with --reference within the stripes bounds of the 1-rank's;
- with --reference DIR (the frames of a 1-rank run): every frame within the stripes bounds of
  that run's frame.
With --gif PATH the root also writes the frames as an animated GIF (Pillow), looping.
Writes OUTDIR/animated.ok only if every check passes.
"""
import glob
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from paraview.simple import *  # noqa: F401,F403

import psl_image_compare as pic
import psl_pv_scene


def option(name, default=None):
    return sys.argv[sys.argv.index(name) + 1] if name in sys.argv else default


plugin, outdir = sys.argv[1], sys.argv[2]
frames = int(option("--frames", "8"))
reference = option("--reference")
gif = option("--gif")
root, ranks = psl_pv_scene.start(plugin, outdir)
GetSettingsProxy("RenderViewSettings").UseFXAA = 0
view = CreateView("RenderView")
src, disp = psl_pv_scene.build_scene(view)
disp.AnimateLIC = 1
disp.AnimationPeriod = 1.0

scene = GetAnimationScene()
scene.PlayMode = "Sequence"
scene.StartTime = 0.0
scene.EndTime = (frames - 1.0) / frames
scene.NumberOfFrames = frames
for old in glob.glob(os.path.join(outdir, "frame.*.png")):
    if root:
        os.remove(old)
Render(view)  # (paraview.simple's first Render() frames the data, as the other tests' screenshots)
SaveAnimation(os.path.join(outdir, "frame.png"), view, ImageResolution=psl_pv_scene.SIZE,
              FrameWindow=[0, frames - 1])
# (the root writes the files and checks them; every rank takes part in every render)
paths = sorted(glob.glob(os.path.join(outdir, "frame.*.png"))) if root else []
images = [pic.read_png(p) for p in paths]

checks = []
checks.append(("SaveAnimation wrote %d frames" % frames, len(images) == frames,
               "%d files" % len(images)))
for k in range(1, len(images)):
    st = pic.compare(images[k - 1], images[k])
    checks.append(("frame %d differs from frame %d" % (k, k - 1),
                   st.get("covered", 0) > 1000 and st["mean"] > 2.0,
                   "mean %.2f/255 over %d px" % (st.get("mean", 0), st.get("covered", 0))))
# the frame after the last: view time 1, phase 1, the first frame again
scene.AnimationTime = 1.0
after = pic.read_png(psl_pv_scene.screenshot(view, outdir, "after_last"))
disp.UpdatePropertyInformation()
plan = disp.GetPropertyValue("LastStagePlan")
st = pic.compare(images[0], after) if images else {}
checks.append(("the frame after the last equals the first (seamless loop)",
               st.get("covered", 0) > 1000 and st["max"] <= 1,
               "max %s/255 over %s px" % (st.get("max"), st.get("covered"))))
checks.append(("the stage plan names the animated kernel", "animated (phase" in plan,
               [l for l in plan.splitlines() if l.startswith("lic:")][:1]))
# AnimateLIC off: the still box kernel; a phase without the animated kernel is said to do nothing
disp.AnimateLIC = 0
disp.AnimationPhase = 0.4
plan, warning = psl_pv_scene.render_report(view, disp)
checks.append(("AnimateLIC off: the box kernel, AnimationPhase said to have no effect",
               "box kernel" in plan and "AnimationPhase moves the streaks only" in warning,
               "warning %r" % warning.strip()[:80]))
# the oriented LIC (a still direction cue): its kernel in the plan, an image unlike the box's
disp.AnimationPhase = 0.0
box_path = psl_pv_scene.screenshot(view, outdir, "box")  # (every rank renders; the root reads)
box = pic.read_png(box_path) if root else None
disp.OrientedLIC = 1
oriented_path = psl_pv_scene.screenshot(view, outdir, "oriented")
plan, warning = psl_pv_scene.render_report(view, disp)
oriented = pic.read_png(oriented_path) if root else None
st = pic.compare(box, oriented) if root else {}
checks.append(("OrientedLIC: the oriented kernel, forward only, unlike the box kernel's image",
               "px forward, oriented" in plan and st.get("mean", 0) > 4.0,
               "mean %.2f/255 from the box kernel's" % st.get("mean", 0)))
if reference and root:
    st = pic.compare(pic.read_png(os.path.join(reference, "oriented.png")), oriented)
    checks.append(("OrientedLIC against the 1-rank run's", pic.pieces_bounds_ok(st),
                   "within1 %.4f%%, max %s, band %.3f" % (
                       100 * st.get("within1", 0), st.get("max"), st.get("band", 0))))
if reference:
    for k, img in enumerate(images):
        ref = pic.read_png(os.path.join(reference, os.path.basename(paths[k])))
        st = pic.compare(ref, img)
        checks.append(("frame %d against the 1-rank run's" % k, pic.pieces_bounds_ok(st),
                       "within1 %.4f%%, max %s, band %.3f" % (
                           100 * st.get("within1", 0), st.get("max"), st.get("band", 0))))
if root and gif and images:
    from PIL import Image
    seq = [Image.open(p).convert("RGB").quantize(colors=128) for p in paths]
    seq[0].save(gif, save_all=True, append_images=seq[1:], duration=80, loop=0)
    print("wrote", gif)
if root:
    pic.report_results(checks, os.path.join(outdir, "animated.ok"),
                       " (%d frames, %d rank(s))" % (frames, ranks))
