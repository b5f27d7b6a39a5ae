// SPDX-License-Identifier: BSD-3-Clause
#include "PSLTestScenes.h"

#include "psl_flowfields.h"
#include "psl_noise.h"

#include "vtkCamera.h"
#include "vtkExtractVOI.h"
#include "vtkFloatArray.h"
#include "vtkImageDifference.h"
#include "vtkLookupTable.h"
#include "vtkPNGReader.h"
#include "vtkPNGWriter.h"
#include "vtkPSLFlowSource.h"
#include "vtkPSLPassTesting.h"
#include "vtkPSLTeapotSource.h"
#include "vtkPlaneSource.h"
#include "vtkPointData.h"
#include "vtkPolyDataMapper.h"
#include "vtkProbeFilter.h"
#include "vtkProperty.h"
#include "vtkSphereSource.h"
#include "vtkTransform.h"
#include "vtkTransformPolyDataFilter.h"
#include "vtkUnsignedCharArray.h"
#include "vtkWindowToImageFilter.h"

#include <cstring>
#include <iostream>
#include <sys/stat.h>

namespace psltest {
namespace {
// the scene's renderer, with the pass, in a window of the options' size
void AttachWindow(const SceneOptions& opt, Scene& sc)
{
  sc.Renderer->SetPass(sc.Pass);
  sc.Window = vtkSmartPointer<vtkRenderWindow>::New();
  sc.Window->SetOffScreenRendering(opt.Offscreen ? 1 : 0);
  sc.Window->SetMultiSamples(0);
  sc.Window->SetSize(opt.Width, opt.Height);
  sc.Window->AddRenderer(sc.Renderer);
}
}

vtkSmartPointer<vtkPolyData> MakeTeapot(int resolution)
{
  vtkNew<vtkPSLTeapotSource> teapot;
  teapot->SetResolution(resolution);
  teapot->Update();
  double b[6];
  teapot->GetOutput()->GetBounds(b);
  const double ext = std::max({ b[1] - b[0], b[3] - b[2], b[5] - b[4] });
  vtkNew<vtkTransform> t;
  const double s = 1.8 / ext;
  t->Scale(s, s, s);
  t->Translate(-(b[0] + b[1]) / 2, -(b[2] + b[3]) / 2, -(b[4] + b[5]) / 2);
  vtkNew<vtkTransformPolyDataFilter> tf;
  tf->SetTransform(t);
  tf->SetInputConnection(teapot->GetOutputPort());
  tf->Update();
  vtkSmartPointer<vtkPolyData> out = tf->GetOutput();
  return out;
}

vtkSmartPointer<vtkImageData> MakeTornado(int n, int* extent)
{
  vtkNew<vtkPSLFlowSource> src;
  src->SetFieldType(0); // tornado
  src->SetWholeExtent(0, n - 1, 0, n - 1, 0, n - 1);
  src->SetOrigin(-1, -1, -1);
  const double sp = 2.0 / (n - 1);
  src->SetSpacing(sp, sp, sp);
  if (extent)
  {
    src->UpdateExtent(extent); // only this sub-extent is computed
  }
  else
  {
    src->Update();
  }
  vtkSmartPointer<vtkImageData> out = src->GetOutput();
  return out;
}

vtkSmartPointer<vtkPolyData> Probe(vtkPolyData* surface, vtkImageData* volume)
{
  vtkNew<vtkProbeFilter> probe;
  probe->SetInputData(surface);
  probe->SetSourceData(volume);
  probe->PassPointArraysOn();
  probe->Update();
  vtkSmartPointer<vtkPolyData> out = vtkPolyData::SafeDownCast(probe->GetOutput());
  out->GetPointData()->SetActiveVectors("Velocity");
  if (surface->GetPointData()->GetNormals())
  {
    out->GetPointData()->SetNormals(surface->GetPointData()->GetNormals());
  }
  return out;
}

void SetDefaultCamera(vtkRenderer* ren)
{
  vtkCamera* cam = ren->GetActiveCamera();
  cam->SetFocalPoint(0, 0, 0);
  cam->SetPosition(-2.2, -3.0, 1.6);
  cam->SetViewUp(0, 0, 1);
  cam->SetViewAngle(30);
  ren->ResetCameraClippingRange();
}

psl::Extent ImageExtent(vtkImageData* image)
{
  int e[6];
  image->GetExtent(e);
  psl::Extent out;
  for (int a = 0; a < 3; ++a)
  {
    out.Lo[a] = e[2 * a];
    out.Hi[a] = e[2 * a + 1];
  }
  return out;
}

vtkSmartPointer<vtkImageData> ExtractBrick(vtkImageData* image, const psl::Extent& e)
{
  vtkNew<vtkExtractVOI> voi;
  voi->SetInputData(image);
  voi->SetVOI(e.Lo[0], e.Hi[0], e.Lo[1], e.Hi[1], e.Lo[2], e.Hi[2]);
  voi->Update();
  vtkSmartPointer<vtkImageData> out = voi->GetOutput();
  return out;
}

bool MakeSceneFromArgs(int argc, char* argv[], Scene& scene, std::string& name)
{
  name = Arg(argc, argv, "--scene", "teapot");
  if (!MakeScene(name, SceneOptions(), scene))
  {
    std::cerr << "unknown scene " << name << "\n";
    return false;
  }
  return true;
}

int ReportCheck(const std::string& what, bool ok)
{
  std::cout << what << (ok ? "  PASS" : "  FAIL") << "\n";
  return ok ? 0 : 1;
}

bool MakeScene(const std::string& name, const SceneOptions& opt, Scene& sc)
{
  sc.Volume = MakeTornado(opt.VolumeResolution);
  sc.Pass = vtkSmartPointer<vtkParallelSurfaceLICPass>::New();
  vtkNew<vtkPolyDataMapper> mapper;
  if (name == "teapot")
  {
    sc.Surface = MakeTeapot(opt.TeapotResolution);
    sc.Pass->SetVectorVolume(sc.Volume);
    mapper->ScalarVisibilityOff();
  }
  else if (name == "teapot-points")
  {
    sc.Surface = Probe(MakeTeapot(opt.TeapotResolution), sc.Volume);
    sc.Pass->SetVectorArrayName("Velocity");
    mapper->ScalarVisibilityOff();
  }
  else if (name == "slice")
  {
    vtkNew<vtkPlaneSource> plane;
    plane->SetOrigin(-0.95, -0.95, -0.6);
    plane->SetPoint1(0.95, -0.95, 0.2);
    plane->SetPoint2(-0.95, 0.95, 0.0);
    plane->SetResolution(120, 120);
    plane->Update();
    sc.Surface = Probe(plane->GetOutput(), sc.Volume);
    sc.Pass->SetVectorArrayName("Velocity");
    mapper->ScalarVisibilityOn();
    mapper->SetScalarModeToUsePointFieldData();
    mapper->SelectColorArray("Velocity");
    mapper->SetColorModeToMapScalars();
    vtkNew<vtkLookupTable> lut;
    lut->SetVectorModeToMagnitude();
    lut->SetHueRange(0.667, 0.0);
    lut->Build();
    mapper->SetLookupTable(lut);
    double range[2];
    sc.Surface->GetPointData()->GetArray("Velocity")->GetRange(range, -1);
    mapper->SetScalarRange(range);
  }
  else
  {
    return false;
  }
  mapper->SetInputData(sc.Surface);
  sc.Actor = vtkSmartPointer<vtkActor>::New();
  sc.Actor->SetMapper(mapper);
  sc.Actor->GetProperty()->SetColor(0.95, 0.85, 0.7);
  sc.Actor->GetProperty()->SetAmbient(0.2);
  sc.Actor->GetProperty()->SetDiffuse(0.8);
  sc.Renderer = vtkSmartPointer<vtkRenderer>::New();
  sc.Renderer->SetBackground(0.1, 0.1, 0.15);
  sc.Renderer->AddActor(sc.Actor);
  sc.Pass->AddLICProp(sc.Actor);
  if (name == "teapot")
  {
    // an ordinary (non-LIC) prop through the teapot: drawn by the delegate, depth-composited
    vtkNew<vtkSphereSource> sphere;
    sphere->SetCenter(0.3, -0.45, -0.05);
    sphere->SetRadius(0.2);
    sphere->SetThetaResolution(32);
    sphere->SetPhiResolution(32);
    vtkNew<vtkPolyDataMapper> sm;
    sm->SetInputConnection(sphere->GetOutputPort());
    vtkNew<vtkActor> sa;
    sa->SetMapper(sm);
    sa->GetProperty()->SetColor(0.9, 0.3, 0.2);
    sc.Renderer->AddActor(sa);
  }
  AttachWindow(opt, sc);
  SetDefaultCamera(sc.Renderer);
  return true;
}

void MakePlaneScene(const PlaneField& field, const SceneOptions& opt, Scene& sc, int resolution)
{
  vtkNew<vtkPlaneSource> plane;
  plane->SetOrigin(-1, -1, 0);
  plane->SetPoint1(1, -1, 0);
  plane->SetPoint2(-1, 1, 0);
  plane->SetResolution(resolution, resolution);
  plane->Update();
  sc.Surface = plane->GetOutput();
  vtkNew<vtkFloatArray> v;
  v->SetName("V");
  v->SetNumberOfComponents(3);
  v->SetNumberOfTuples(sc.Surface->GetNumberOfPoints());
  for (vtkIdType i = 0; i < sc.Surface->GetNumberOfPoints(); ++i)
  {
    double p[3], f[3];
    sc.Surface->GetPoint(i, p);
    field(p, f);
    v->SetTuple(i, f);
  }
  sc.Surface->GetPointData()->AddArray(v);
  sc.Pass = vtkSmartPointer<vtkParallelSurfaceLICPass>::New();
  sc.Pass->SetVectorArrayName("V");
  sc.Pass->SetNormalizeVectors(false);
  sc.Pass->SetMaxVectorMagnitude(1e6);
  sc.Pass->SetEnhanceContrast(false);
  sc.Pass->SetEnhancedLIC(false); // the single pass, whose specification is psl::ReferenceLIC
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(sc.Surface);
  mapper->ScalarVisibilityOff();
  sc.Actor = vtkSmartPointer<vtkActor>::New();
  sc.Actor->SetMapper(mapper);
  sc.Actor->GetProperty()->SetColor(0.9, 0.9, 0.9);
  sc.Renderer = vtkSmartPointer<vtkRenderer>::New();
  sc.Renderer->SetBackground(0.1, 0.1, 0.15);
  sc.Renderer->AddActor(sc.Actor);
  sc.Pass->AddLICProp(sc.Actor);
  AttachWindow(opt, sc);
  vtkCamera* cam = sc.Renderer->GetActiveCamera();
  cam->ParallelProjectionOn();
  cam->SetPosition(0, 0, 4);
  cam->SetFocalPoint(0, 0, 0);
  cam->SetViewUp(0, 1, 0);
  cam->SetParallelScale(1.0);
  cam->SetClippingRange(1, 10);
}

bool ExactPlaneEnd(
  int field, double rate, const double p0[2], double t, int w, int h, double end[2])
{
  const double half = 0.5 * w;
  const double q0[3] = { p0[0] / half - 1, p0[1] / half - 1, 0 };
  for (int k = 1; k <= 16; ++k)
  {
    double q[3];
    if (!psl::ExactFlowMap(static_cast<psl::FlowField>(field), q0, rate * t * k / 16.0, q))
    {
      return false;
    }
    end[0] = (q[0] + 1) * half;
    end[1] = (q[1] + 1) * half;
    if (end[0] <= 3 || end[1] <= 3 || end[0] >= w - 3 || end[1] >= h - 3)
    {
      return false;
    }
  }
  return true;
}

psl::VectorImage CapturedField(Scene& sc)
{
  int size[2];
  vtkPSLPassTesting::GetCapturedSize(sc.Pass, size);
  psl::VectorImage f;
  f.Width = size[0];
  f.Height = size[1];
  vtkFloatArray* vec = vtkPSLPassTesting::GetCapturedVectors(sc.Pass);
  vtkFloatArray* depth = vtkPSLPassTesting::GetCapturedDepth(sc.Pass);
  const std::size_t n = static_cast<std::size_t>(f.Width) * f.Height;
  if (vec->GetNumberOfValues() < static_cast<vtkIdType>(2 * n) ||
      depth->GetNumberOfValues() < static_cast<vtkIdType>(n))
  {
    f.Width = f.Height = 0;
    return f;
  }
  f.Vectors.assign(vec->GetPointer(0), vec->GetPointer(0) + 2 * n);
  f.Covered.resize(n);
  for (std::size_t k = 0; k < n; ++k)
  {
    f.Covered[k] = depth->GetValue(static_cast<vtkIdType>(k)) < 1.0f ? 1 : 0;
  }
  return f;
}

std::vector<float> ScreenNoise(Scene& sc, int w, int h)
{
  std::vector<std::uint8_t> bytes;
  psl::FillNoise(bytes, 0, 0, w, h, static_cast<unsigned int>(sc.Pass->GetNoiseGeneratorSeed()));
  return psl::NoiseToFloat(bytes);
}

std::vector<float> ReadRGB(vtkRenderWindow* win, int& w, int& h)
{
  vtkNew<vtkWindowToImageFilter> w2i;
  w2i->SetInput(win);
  w2i->SetInputBufferTypeToRGB();
  w2i->ReadFrontBufferOff();
  w2i->ShouldRerenderOff(); // a re-render would be a collective frame in parallel tests
  w2i->Update();
  int dims[3];
  w2i->GetOutput()->GetDimensions(dims);
  w = dims[0];
  h = dims[1];
  auto* arr = vtkUnsignedCharArray::SafeDownCast(w2i->GetOutput()->GetPointData()->GetScalars());
  std::vector<float> out(static_cast<std::size_t>(w) * h * 3);
  for (std::size_t k = 0; k < out.size(); ++k)
  {
    out[k] = arr->GetValue(static_cast<vtkIdType>(k)) / 255.0f;
  }
  return out;
}

bool SavePNG(vtkRenderWindow* win, const std::string& path)
{
  vtkNew<vtkWindowToImageFilter> w2i;
  w2i->SetInput(win);
  w2i->SetInputBufferTypeToRGB();
  w2i->ReadFrontBufferOff();
  w2i->ShouldRerenderOff();
  vtkNew<vtkPNGWriter> writer;
  writer->SetFileName(path.c_str());
  writer->SetInputConnection(w2i->GetOutputPort());
  writer->Write();
  return writer->GetErrorCode() == 0;
}

double CompareWithBaseline(vtkRenderWindow* win, const std::string& baseline)
{
  struct stat sb;
  if (stat(baseline.c_str(), &sb) != 0)
  {
    std::cerr << "baseline " << baseline << " not found\n";
    return -1;
  }
  vtkNew<vtkPNGReader> reader;
  reader->SetFileName(baseline.c_str());
  reader->Update();
  vtkNew<vtkWindowToImageFilter> w2i;
  w2i->SetInput(win);
  w2i->SetInputBufferTypeToRGB();
  w2i->ReadFrontBufferOff();
  w2i->ShouldRerenderOff(); // a re-render would be a collective frame in parallel tests
  w2i->Update();
  vtkNew<vtkImageDifference> diff;
  diff->SetInputData(w2i->GetOutput());
  diff->SetImageData(reader->GetOutput());
  diff->Update();
  std::cout << "vtkImageDifference: error " << diff->GetError() << ", thresholded error "
            << diff->GetThresholdedError() << "\n";
  return diff->GetThresholdedError();
}

std::string Arg(int argc, char* argv[], const std::string& name, const std::string& def)
{
  for (int i = 1; i + 1 < argc; ++i)
  {
    if (name == argv[i])
    {
      return argv[i + 1];
    }
  }
  return def;
}

bool HasFlag(int argc, char* argv[], const std::string& name)
{
  for (int i = 1; i < argc; ++i)
  {
    if (name == argv[i])
    {
      return true;
    }
  }
  return false;
}

//------------------------------------------------------------------------------
const vtkPSLRankStatistics& RankOf(vtkParallelSurfaceLICPass* pass, int r)
{
  static const vtkPSLRankStatistics none;
  const std::vector<vtkPSLRankStatistics>& ranks = pass->GetLastFrame()->GetRecord().Ranks;
  return r >= 0 && r < static_cast<int>(ranks.size()) ? ranks[r] : none;
}

//------------------------------------------------------------------------------
double StageOf(const std::map<std::string, double>& seconds, const std::string& stage)
{
  auto it = seconds.find(stage);
  return it == seconds.end() ? 0.0 : it->second;
}
}
