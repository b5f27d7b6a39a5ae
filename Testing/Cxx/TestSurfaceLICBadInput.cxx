// SPDX-License-Identifier: BSD-3-Clause
// Bad input and extreme parameters: a clear message and a sane image, never a crash or NaN.
//  - missing vector array, wrong component count: warning, the surface is drawn without LIC;
//  - NaN / Inf / zero / 1e30 vectors: finite LIC everywhere;
//  - tiny viewports (1x1, 7x3), 0 steps, 1000+ steps (clamped), zero/negative/NaN step size.
#include "PSLTestScenes.h"

#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkDoubleArray.h"
#include "vtkFloatArray.h"
#include "vtkPSLFrameReport.h"
#include "vtkPSLPassTesting.h"
#include "vtkPointData.h"
#include "vtkPolyDataMapper.h"

#include <cmath>
#include <iostream>
#include <limits>

using namespace psltest;

namespace {
int Failures = 0;
std::string LastMessage;

void Check(bool ok, const std::string& what)
{
  std::cout << (ok ? "PASS " : "FAIL ") << what << "\n";
  Failures += ok ? 0 : 1;
}

void OnMessage(vtkObject*, unsigned long, void*, void* callData)
{
  LastMessage = static_cast<const char*>(callData);
}

// number of pixels that differ from the background; and whether all captured LIC values are finite
std::size_t SurfacePixels(Scene& sc)
{
  int w, h;
  const std::vector<float> rgb = ReadRGB(sc.Window, w, h);
  std::size_t n = 0;
  for (int k = 0; k < w * h; ++k)
  {
    n += std::fabs(rgb[3 * k] - 0.1f) + std::fabs(rgb[3 * k + 2] - 0.15f) > 0.02f ? 1 : 0;
  }
  return n;
}

bool CapturedFinite(Scene& sc)
{
  vtkFloatArray* lic = vtkPSLPassTesting::GetCapturedLIC(sc.Pass);
  for (vtkIdType k = 0; k < lic->GetNumberOfValues(); ++k)
  {
    if (!std::isfinite(lic->GetValue(k)))
    {
      return false;
    }
  }
  return lic->GetNumberOfValues() > 0;
}
}

namespace {
// Missing, 2-component and NaN/Inf/zero/huge vector arrays: reported, the surface still drawn,
// the LIC finite.
void BadArrays(const SceneOptions& opt, vtkCallbackCommand* cb)
{
  {
    Scene sc;
    MakeScene("teapot-points", opt, sc);
    sc.Pass->AddObserver(vtkCommand::WarningEvent, cb);
    sc.Pass->SetVectorArrayName("NoSuchArray");
    LastMessage.clear();
    sc.Window->Render();
    Check(LastMessage.find("no point array 'NoSuchArray'") != std::string::npos,
      "missing array is reported: " + LastMessage);
    Check(SurfacePixels(sc) > 1000, "missing array: the surface is still drawn");
    Check(std::string(sc.Pass->GetLastFrame()->GetStagePlan()).find("projection: skipped") !=
            std::string::npos,
      "missing array: projection skipped in the stage plan");
    const char* status = sc.Pass->GetLastFrame()->GetStageStatus("projection");
    Check(status && std::string(status) == "skipped" &&
            std::string(sc.Pass->GetLastFrame()->GetStageStatus("shade")) == "skipped" &&
            !sc.Pass->GetLastFrame()->GetStageStatus("no such stage"),
      "missing array: the structured plan has projection and shade skipped");

    vtkNew<vtkDoubleArray> two;
    two->SetName("Two");
    two->SetNumberOfComponents(2);
    two->SetNumberOfTuples(sc.Surface->GetNumberOfPoints());
    two->Fill(1.0);
    sc.Surface->GetPointData()->AddArray(two);
    sc.Pass->SetVectorArrayName("Two");
    LastMessage.clear();
    sc.Window->Render();
    Check(LastMessage.find("has 2 components") != std::string::npos,
      "wrong component count is reported: " + LastMessage);

    // NaN, Inf, zero and huge vectors
    vtkNew<vtkFloatArray> bad;
    bad->SetName("Bad");
    bad->SetNumberOfComponents(3);
    const vtkIdType np = sc.Surface->GetNumberOfPoints();
    bad->SetNumberOfTuples(np);
    const float nan = std::numeric_limits<float>::quiet_NaN();
    const float inf = std::numeric_limits<float>::infinity();
    for (vtkIdType i = 0; i < np; ++i)
    {
      const int m = i % 6;
      const float v[6][3] = { { nan, 0, 1 }, { inf, 1, 0 }, { 0, 0, 0 }, { 1e30f, -1e30f, 1e30f },
        { 1e-30f, 1e-38f, 0 }, { 1, 0.5f, 0.2f } };
      bad->SetTypedTuple(i, v[m]);
    }
    sc.Surface->GetPointData()->AddArray(bad);
    sc.Surface->Modified();
    sc.Pass->SetVectorArrayName("Bad");
    vtkPSLPassTesting::SetCaptureIntermediates(sc.Pass, true);
    for (bool normalize : { true, false })
    {
      sc.Pass->SetNormalizeVectors(normalize);
      sc.Window->Render();
      Check(
        CapturedFinite(sc), std::string("NaN/Inf/zero/huge vectors give finite LIC, normalize=") +
                              (normalize ? "on" : "off"));
      Check(SurfacePixels(sc) > 1000, "NaN/Inf vectors: surface drawn");
    }
  }
}

// Absurd parameters, tiny viewports and a volume without vectors: a finite image.
void BadParameters(const SceneOptions& opt, vtkCallbackCommand* cb)
{
  {
    Scene sc;
    MakeScene("teapot", opt, sc);
    vtkPSLPassTesting::SetCaptureIntermediates(sc.Pass, true);
    sc.Pass->AddObserver(vtkCommand::WarningEvent, cb);
    struct P
    {
      int Steps;
      double Step;
      const char* Name;
    };
    const P params[] = { { 0, 0.25, "0 steps" }, { 100000, 0.25, "1e5 steps (clamped to 1000)" },
      { 20, 0.0, "zero step size" }, { 20, -1.0, "negative step size" },
      { 20, std::numeric_limits<double>::quiet_NaN(), "NaN step size" } };
    for (const P& p : params)
    {
      sc.Pass->SetNumberOfSteps(p.Steps);
      sc.Pass->SetStepSize(p.Step);
      sc.Window->Render();
      Check(CapturedFinite(sc) && SurfacePixels(sc) > 1000, std::string("parameters: ") + p.Name);
      if (p.Steps > 1000)
      {
        Check(sc.Pass->GetNumberOfSteps() == 1000, "NumberOfSteps is clamped to 1000");
      }
    }
    sc.Pass->SetNumberOfSteps(20);
    sc.Pass->SetStepSize(0.5);
    for (auto wh : { std::make_pair(1, 1), std::make_pair(7, 3), std::make_pair(3, 7) })
    {
      sc.Window->SetSize(wh.first, wh.second);
      sc.Window->Render();
      Check(CapturedFinite(sc),
        "tiny viewport " + std::to_string(wh.first) + "x" + std::to_string(wh.second));
    }
    // a volume without a usable array
    vtkNew<vtkImageData> empty;
    empty->SetDimensions(4, 4, 4);
    sc.Pass->SetVectorVolume(empty);
    sc.Window->SetSize(120, 100);
    sc.Window->Render();
    Check(CapturedFinite(sc), "volume without vectors: finite image");
  }
}
}

int main(int, char*[])
{
  vtkNew<vtkCallbackCommand> cb;
  cb->SetCallback(OnMessage);
  SceneOptions opt;
  opt.Width = 200;
  opt.Height = 180;
  BadArrays(opt, cb);
  BadParameters(opt, cb);
  std::cout << (Failures ? "FAILED" : "all passed") << "\n";
  return Failures ? 1 : 0;
}
