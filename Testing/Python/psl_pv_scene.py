"""The ParaView test scene of the "Parallel Surface LIC" representation, shared by the pvbatch,
client/server and GUI tests and the comparison with the built-in Surface LIC.

The plugin's teapot (its patches split among the ranks: the data partitions cross the view) with
a swirling point vector field from a Calculator. The surface is the same on any number of ranks,
so a parallel image can be compared with the 1-rank one. (A slice of a distributed Wavelet was
tried first: ParaView 5.11 cuts image data differently in serial and in parallel, so the 1-rank
surface is not the same surface.)
"""
from paraview.simple import *  # noqa: F401,F403

SIZE = [400, 400]


def build_scene(view, representation="Parallel Surface LIC", steps=40, on_one_rank=False,
                with_sphere=True, from_volume=False):
    """Show the scene in `view`; on_one_rank moves the whole surface to one rank first (Redistribute
    DataSet into 1 partition): the 1-rank image of any representation under the same parallel
    rendering as the distributed one. with_sphere adds an opaque sphere (Surface representation,
    its pieces on every rank) that cuts into the teapot: depth compositing with another
    representation through IceT. from_volume takes the vectors from a 3D vector volume (the
    plugin's analytic tornado, 48^3) resampled onto the surface (Resample With Dataset): the
    seed's scene, a surface inside a vector volume, through the documented filter chain."""
    # the plugin's teapot: its 32 Bezier patches are split among the ranks in contiguous blocks
    # (body, handle, spout, lid...), the same surface on any number of ranks
    import paraview.simple as pvs  # LoadPlugin() without ns= adds the sources there
    teapot = pvs.TeapotPSL(Resolution=12)
    if from_volume:
        volume = pvs.AnalyticFlowPSL(FieldType="Tornado", WholeExtent=[0, 47, 0, 47, 0, 47],
                                     Origin=[-3.2, -3.2, -0.1], Spacing=[6.4 / 47, 6.4 / 47, 3.4 / 47],
                                     VectorArrayName="V")
        calc = ResampleWithDataset(SourceDataArrays=volume, DestinationMesh=teapot)
    else:
        calc = Calculator(Input=teapot, ResultArrayName="V", AttributeType="Point Data")
        # a swirl about the teapot's axis with an up-draft that varies with height
        calc.Function = "-coordsY*iHat + coordsX*jHat + (0.6 + 0.3*sin(3*coordsZ))*kHat"
    shown = calc
    if on_one_rank:
        shown = pvs.RedistributeDataSet(Input=calc)
        shown.NumberOfPartitions = 1
    disp = Show(shown, view)
    disp.Representation = representation
    disp.ColorArrayName = ["POINTS", ""]
    disp.AmbientColor = [0.75, 0.8, 0.9]
    disp.DiffuseColor = [0.75, 0.8, 0.9]
    # (a property name shared with the built-in Surface LIC: it sets both)
    disp.SelectInputVectors = ["POINTS", "V"]
    disp.NumberOfSteps = steps
    if with_sphere:
        sphere = pvs.Sphere(Center=[1.3, -1.1, 1.7], Radius=0.75, ThetaResolution=48,
                            PhiResolution=48)
        sdisp = Show(sphere, view)
        sdisp.Representation = "Surface"
        sdisp.ColorArrayName = ["POINTS", ""]
        sdisp.DiffuseColor = [0.9, 0.45, 0.2]
        sdisp.AmbientColor = [0.9, 0.45, 0.2]
    setup_view(view, [5.5, -7.5, 4.5], [0, 0, 1.4], [0, 0, 1])
    return shown, disp


def equal_settings(disp, ours, integrator="RK4"):
    """The benchmarks' settings shared with the built-in: 40 steps each way of 0.25 px (the
    built-in scales its step by sqrt(2) on a square view, so it gets 0.25/sqrt(2)), single pass
    (no enhanced LIC), no contrast enhancement, normalised vectors; ours with `integrator` (the
    built-in has RK4 only)."""
    import math
    disp.NumberOfSteps = 40
    disp.NormalizeVectors = 1
    if ours:
        disp.StepSize = 0.25
        disp.LICIntegrator = integrator
        disp.PSLEnhanceContrast = "Off"
        disp.PSLEnhancedLIC = 0
    else:
        disp.StepSize = 0.25 / math.sqrt(2.0)
        disp.EnhancedLIC = 0
        disp.EnhanceContrast = 0


def setup_view(view, position, focal_point, view_up):
    """The tests' view: SIZE, a black background without the palette, no orientation axes, a
    30-degree perspective camera."""
    view.ViewSize = SIZE
    view.Background = [0, 0, 0]
    try:
        view.UseColorPaletteForBackground = 0
    except AttributeError:
        pass
    view.OrientationAxesVisibility = 0
    view.CameraPosition = position
    view.CameraFocalPoint = focal_point
    view.CameraViewUp = view_up
    view.CameraViewAngle = 30
    view.CameraParallelProjection = 0


def build_slice_scene(view, representation="Parallel Surface LIC"):
    """A tilted slice through a distributed Wavelet (81^3) with a Calculator vector field (a swirl
    with an up-draft), filling most of the view: the data partition crosses the view, and the
    surface is cut the same way on any number of ranks."""
    wavelet = Wavelet(WholeExtent=[-40, 40, -40, 40, -40, 40])
    calc = Calculator(Input=wavelet, ResultArrayName="V", AttributeType="Point Data")
    calc.Function = "-coordsY*iHat + coordsX*jHat + 0.3*coordsZ*kHat"
    sl = Slice(Input=calc)
    sl.SliceType.Normal = [0.2, 0.1, 1]
    disp = Show(sl, view)
    disp.Representation = representation
    disp.ColorArrayName = ["POINTS", ""]
    disp.SelectInputVectors = ["POINTS", "V"]
    setup_view(view, [0, 0, 150], [0, 0, 0], [0, 1, 0])
    return sl, disp


def build_sphere_scene(view):
    """A sphere (radius 1, 128 x 128) with a swirling point vector field "V", coloured by a scalar
    "height" (z + x / 2, range about -1.2 .. 1.2), seen from the side: the colour-map tests'."""
    sphere = Sphere(Radius=1.0, ThetaResolution=128, PhiResolution=128)
    calc = Calculator(Input=sphere, ResultArrayName="V", AttributeType="Point Data")
    calc.Function = "-coordsY*iHat + coordsX*jHat + 0.5*coordsZ*(coordsX*iHat + coordsY*jHat)"
    elev = Calculator(Input=calc, ResultArrayName="height", AttributeType="Point Data")
    elev.Function = "coordsZ + 0.5*coordsX"
    disp = Show(elev, view)
    disp.Representation = "Surface"
    disp.SelectInputVectors = ["POINTS", "V"]  # (a name shared with the built-in: sets both)
    ColorBy(disp, ("POINTS", "height"))
    setup_view(view, [0, -4.2, 1.5], [0, 0, 0], [0, 0, 1])
    return disp


def write_sphere_series(outdir, radius, center=(0.0, 0.0, 0.0), resolution=96):
    """A 3-step time series of a sphere whose point vectors "V" change (rotations about z, y and
    x), written by the root with plain VTK (no proxies: every rank must create the same ones) as
    OUTDIR/series_K.vtp, after which every rank waits at a barrier. Returns the file names. Every
    rank calls it."""
    import os
    from paraview import servermanager
    pm = servermanager.vtkProcessModule.GetProcessModule()
    files = [os.path.join(outdir, "series_%d.vtp" % k) for k in range(3)]
    if pm.GetPartitionId() == 0:
        from vtkmodules.vtkFiltersSources import vtkSphereSource
        from vtkmodules.vtkIOXML import vtkXMLPolyDataWriter
        from vtkmodules.vtkCommonCore import vtkFloatArray
        src = vtkSphereSource()
        src.SetThetaResolution(resolution)
        src.SetPhiResolution(resolution)
        src.SetRadius(radius)
        src.SetCenter(*center)
        src.Update()
        for k, path in enumerate(files):
            pd = src.GetOutput().NewInstance()
            pd.DeepCopy(src.GetOutput())
            vec = vtkFloatArray()
            vec.SetName("V")
            vec.SetNumberOfComponents(3)
            for i in range(pd.GetNumberOfPoints()):
                x, y, z = (a - c for a, c in zip(pd.GetPoint(i), center))
                vec.InsertNextTuple([(-y, x, 0), (z, 0, -x), (0, -z, y)][k])
            pd.GetPointData().AddArray(vec)
            w = vtkXMLPolyDataWriter()
            w.SetFileName(path)
            w.SetInputData(pd)
            w.Write()
    pm.GetGlobalController().Barrier()
    return files


def show_sphere_series(view, outdir, radius, center=(0.0, 0.0, 0.0), resolution=96):
    """write_sphere_series() read back and shown in `view` with our representation and its time
    steps in the animation scene; returns (reader, display, scene, time steps)."""
    from paraview.simple import GetAnimationScene, Show, XMLPolyDataReader
    series = XMLPolyDataReader(FileName=write_sphere_series(outdir, radius, center, resolution))
    disp = Show(series, view)
    disp.Representation = "Parallel Surface LIC"
    disp.SelectInputVectors = ["POINTS", "V"]
    disp.ColorArrayName = ["POINTS", ""]
    scene = GetAnimationScene()
    scene.UpdateAnimationUsingDataTimeSteps()
    return series, disp, scene, list(series.TimestepValues)


def start(plugin, outdir=None):
    """The start of a pvbatch test script: load the plugin, make OUTDIR; returns (root, ranks):
    whether this is rank 0 (with --symmetric every rank runs the script) and the rank count."""
    import os
    from paraview import servermanager
    if outdir:
        os.makedirs(outdir, exist_ok=True)
    LoadPlugin(plugin, remote=False)
    pm = servermanager.vtkProcessModule.GetProcessModule()
    trace = os.environ.get("PSL_TRACE_DIR")
    if trace:
        # the collectives each rank enters (vtkPSLStripeCompositer::CollectiveLogVerbosity, 5),
        # for the harness's report of a hang (retry_x_race.sh)
        from vtkmodules.vtkCommonCore import vtkLogger
        vtkLogger.LogToFile(os.path.join(trace, "rank%d.log" % pm.GetPartitionId()),
                            vtkLogger.APPEND, vtkLogger.VERBOSITY_5)
    return pm.GetPartitionId() == 0, pm.GetNumberOfLocalPartitions()


def screenshot(view, outdir, name, resolution=None):
    """Render the view and save OUTDIR/name.png at the tests' SIZE (or `resolution`); its path."""
    import os
    from paraview.simple import Render, SaveScreenshot
    Render(view)
    path = os.path.join(outdir, name + ".png")
    SaveScreenshot(path, view, ImageResolution=resolution or SIZE)
    return path


def interactive_shot(view):
    """An interactive (LOD) render of `view`, as a mouse drag in the GUI makes one, and this
    process's window read back as a numpy array (rows from the bottom; the composited image on
    the root). LODThreshold 0 makes every interactive render use the LOD geometry: ParaView's
    default (20 MB) keeps small data at full resolution, and the representation is then never
    asked for an LOD render."""
    from vtkmodules.util.numpy_support import vtk_to_numpy
    from vtkmodules.vtkRenderingCore import vtkWindowToImageFilter
    view.LODThreshold = 0.0
    view.SMProxy.InteractiveRender()
    grab = vtkWindowToImageFilter()
    grab.SetInput(view.GetRenderWindow())
    grab.ShouldRerenderOff()  # the interactive frame, not a still render for the capture
    grab.ReadFrontBufferOff()
    grab.Update()
    image = grab.GetOutput()
    w, h, _ = image.GetDimensions()
    pixels = vtk_to_numpy(image.GetPointData().GetScalars())
    return pixels.reshape(h, w, -1)[:, :, :3].astype(float)


def render_report(view, disp):
    """Render the view; the display's (stage plan, warnings) of that frame."""
    from paraview.simple import Render
    Render(view)
    disp.UpdatePropertyInformation()
    return disp.GetPropertyValue("LastStagePlan"), disp.GetPropertyValue("LastWarning")
