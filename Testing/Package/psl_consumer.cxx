// SPDX-License-Identifier: BSD-3-Clause
// The README's C++ snippet as a program built outside the project against the installed package:
// an oblique plane through the tornado with probed point vectors, drawn with the LIC pass, written
// to a PNG and compared with a baseline (vtkImageDifference, VTK's regression threshold of 10).
//   psl_consumer OUT.png [BASELINE.png]
#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkImageDifference.h>
#include <vtkLookupTable.h>
#include <vtkNew.h>
#include <vtkPNGReader.h>
#include <vtkPNGWriter.h>
#include <vtkPlaneSource.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProbeFilter.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkWindowToImageFilter.h>

#include <vtkPSLFlowSource.h> // include/ParallelSurfaceLIC, from the imported targets
#include <vtkPSLFrameReport.h>
#include <vtkParallelSurfaceLICPass.h>

#include <iostream>
#include <string>

int main(int argc, char* argv[])
{
  if (argc < 2)
  {
    std::cerr << "usage: psl_consumer OUT.png [BASELINE.png]\n";
    return 2;
  }
  const int n = 64;
  vtkNew<vtkPSLFlowSource> flow; // the tornado on [-1, 1]^3
  flow->SetFieldType(0);
  flow->SetWholeExtent(0, n - 1, 0, n - 1, 0, n - 1);
  flow->SetOrigin(-1, -1, -1);
  flow->SetSpacing(2.0 / (n - 1), 2.0 / (n - 1), 2.0 / (n - 1));
  vtkNew<vtkPlaneSource> plane;
  plane->SetOrigin(-0.95, -0.95, -0.6);
  plane->SetPoint1(0.95, -0.95, 0.2);
  plane->SetPoint2(-0.95, 0.95, 0.0);
  plane->SetResolution(120, 120);
  vtkNew<vtkProbeFilter> probe; // point vectors "Velocity" on the plane
  probe->SetInputConnection(plane->GetOutputPort());
  probe->SetSourceConnection(flow->GetOutputPort());
  probe->PassPointArraysOn();
  probe->Update();
  vtkPolyData* surface = vtkPolyData::SafeDownCast(probe->GetOutput());

  vtkNew<vtkLookupTable> lut; // coloured by the speed
  lut->SetVectorModeToMagnitude();
  lut->SetHueRange(0.667, 0.0);
  lut->Build();
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(surface);
  mapper->SetScalarModeToUsePointFieldData();
  mapper->SelectColorArray("Velocity");
  mapper->SetColorModeToMapScalars();
  mapper->SetLookupTable(lut);
  double range[2];
  surface->GetPointData()->GetArray("Velocity")->GetRange(range, -1);
  mapper->SetScalarRange(range);
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(0.95, 0.85, 0.7);
  actor->GetProperty()->SetAmbient(0.2);
  actor->GetProperty()->SetDiffuse(0.8);

  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(0.1, 0.1, 0.15);
  renderer->AddActor(actor);
  // the README's snippet
  vtkNew<vtkParallelSurfaceLICPass> lic;
  lic->AddLICProp(actor);              // drawn with LIC; all other props are drawn normally
  lic->SetVectorArrayName("Velocity"); // point vectors of the surface
  renderer->SetPass(lic);

  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->SetMultiSamples(0);
  window->SetSize(400, 400);
  window->AddRenderer(renderer);
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetFocalPoint(0, 0, 0);
  camera->SetPosition(-2.2, -3.0, 1.6);
  camera->SetViewUp(0, 0, 1);
  camera->SetViewAngle(30);
  renderer->ResetCameraClippingRange();
  window->Render();
  std::cout << "stage plan:\n" << lic->GetLastFrame()->GetStagePlan();

  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(window);
  grab->SetInputBufferTypeToRGB();
  grab->ReadFrontBufferOff();
  grab->Update();
  vtkNew<vtkPNGWriter> writer;
  writer->SetFileName(argv[1]);
  writer->SetInputConnection(grab->GetOutputPort());
  writer->Write();
  if (std::string(lic->GetLastFrame()->GetStageStatus("lic")) != "ran")
  {
    std::cerr << "FAIL: the LIC stage did not run\n";
    return 1;
  }
  if (argc < 3)
  {
    return 0;
  }
  vtkNew<vtkPNGReader> reader;
  reader->SetFileName(argv[2]);
  vtkNew<vtkImageDifference> diff;
  diff->SetInputConnection(grab->GetOutputPort());
  diff->SetImageConnection(reader->GetOutputPort());
  diff->Update();
  std::cout << "vtkImageDifference against " << argv[2] << ": thresholded error "
            << diff->GetThresholdedError() << " (bound 10)\n";
  return diff->GetThresholdedError() <= 10.0 ? 0 : 1;
}
