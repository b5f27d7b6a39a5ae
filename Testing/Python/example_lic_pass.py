"""The surface-LIC render pass from Python, on a plain VTK pipeline (no ParaView proxies).

An oblique plane through an analytic tornado, its point vectors probed from the volume, coloured
by the speed, drawn with LIC by vtkParallelSurfaceLICPass:

    PYTHONPATH=<build or prefix>/lib/python3.11/site-packages \\
      pvpython example_lic_pass.py lic.png [--baseline TestSurfaceLIC_slice.png]

With --baseline the image is compared with that PNG through vtkImageDifference (VTK's regression
threshold of 10, as the C++ image test does) and the script exits 1 when it differs. The scene is
the C++ image test's "slice" scene, so its baseline is Data/Baselines/TestSurfaceLIC_slice.png.
"""
import argparse
import sys

from vtkmodules.vtkFiltersCore import vtkProbeFilter
from vtkmodules.vtkFiltersSources import vtkPlaneSource
from vtkmodules.vtkCommonCore import vtkLookupTable
from vtkmodules.vtkIOImage import vtkPNGReader, vtkPNGWriter
from vtkmodules.vtkImagingCore import vtkImageDifference
from vtkmodules.vtkRenderingCore import (
    vtkActor,
    vtkPolyDataMapper,
    vtkRenderWindow,
    vtkRenderer,
    vtkWindowToImageFilter,
)
import vtkmodules.vtkRenderingOpenGL2  # noqa: F401  (the OpenGL factories)

from parallelsurfacelic import vtkParallelSurfaceLICPass, vtkPSLFlowSource


def make_surface():
    """The plane with the tornado's vectors as its point array "Velocity"."""
    n = 64
    flow = vtkPSLFlowSource()
    flow.SetFieldType(0)  # the tornado
    flow.SetWholeExtent(0, n - 1, 0, n - 1, 0, n - 1)
    flow.SetOrigin(-1, -1, -1)
    flow.SetSpacing(2.0 / (n - 1), 2.0 / (n - 1), 2.0 / (n - 1))
    plane = vtkPlaneSource()
    plane.SetOrigin(-0.95, -0.95, -0.6)
    plane.SetPoint1(0.95, -0.95, 0.2)
    plane.SetPoint2(-0.95, 0.95, 0.0)
    plane.SetResolution(120, 120)
    probe = vtkProbeFilter()
    probe.SetInputConnection(plane.GetOutputPort())
    probe.SetSourceConnection(flow.GetOutputPort())
    probe.PassPointArraysOn()
    probe.Update()
    surface = probe.GetOutput()
    surface.GetPointData().SetActiveVectors("Velocity")
    return surface


def make_actor(surface):
    """A mapper coloured by the speed (a blue-to-red table), as any VTK colouring."""
    lut = vtkLookupTable()
    lut.SetVectorModeToMagnitude()
    lut.SetHueRange(0.667, 0.0)
    lut.Build()
    mapper = vtkPolyDataMapper()
    mapper.SetInputData(surface)
    mapper.ScalarVisibilityOn()
    mapper.SetScalarModeToUsePointFieldData()
    mapper.SelectColorArray("Velocity")
    mapper.SetColorModeToMapScalars()
    mapper.SetLookupTable(lut)
    mapper.SetScalarRange(surface.GetPointData().GetArray("Velocity").GetRange(-1))
    actor = vtkActor()
    actor.SetMapper(mapper)
    actor.GetProperty().SetColor(0.95, 0.85, 0.7)
    actor.GetProperty().SetAmbient(0.2)
    actor.GetProperty().SetDiffuse(0.8)
    return actor


def render(actor, size=(400, 400)):
    """The renderer with the LIC pass installed, in an offscreen window."""
    lic = vtkParallelSurfaceLICPass()
    lic.AddLICProp(actor)  # drawn with LIC; every other prop is drawn as usual
    lic.SetVectorArrayName("Velocity")
    renderer = vtkRenderer()
    renderer.SetBackground(0.1, 0.1, 0.15)
    renderer.AddActor(actor)
    renderer.SetPass(lic)
    window = vtkRenderWindow()
    window.SetOffScreenRendering(1)
    window.SetMultiSamples(0)
    window.SetSize(*size)
    window.AddRenderer(renderer)
    camera = renderer.GetActiveCamera()
    camera.SetFocalPoint(0, 0, 0)
    camera.SetPosition(-2.2, -3.0, 1.6)
    camera.SetViewUp(0, 0, 1)
    camera.SetViewAngle(30)
    renderer.ResetCameraClippingRange()
    window.Render()
    return window, lic


def grab(window):
    w2i = vtkWindowToImageFilter()
    w2i.SetInput(window)
    w2i.SetInputBufferTypeToRGB()
    w2i.ReadFrontBufferOff()
    w2i.ShouldRerenderOff()
    w2i.Update()
    return w2i.GetOutput()


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("output")
    ap.add_argument("--baseline")
    args = ap.parse_args()
    window, lic = render(make_actor(make_surface()))
    image = grab(window)
    writer = vtkPNGWriter()
    writer.SetFileName(args.output)
    writer.SetInputData(image)
    writer.Write()
    print("wrote", args.output)
    print("stage plan:\n" + lic.GetLastFrame().GetStagePlan())
    if lic.GetLastFrame().GetStageStatus("lic") != "ran":
        print("FAIL: the LIC stage did not run")
        return 1
    if not args.baseline:
        return 0
    reader = vtkPNGReader()
    reader.SetFileName(args.baseline)
    reader.Update()
    diff = vtkImageDifference()
    diff.SetInputData(image)
    diff.SetImageData(reader.GetOutput())
    diff.Update()
    err = diff.GetThresholdedError()
    print("vtkImageDifference against %s: thresholded error %.3f (bound 10)" % (args.baseline, err))
    if err > 10.0:
        print("FAIL: the image differs from the baseline")
        return 1
    print("PASS")
    return 0


if __name__ == "__main__":
    sys.exit(main())
