// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file   vtkParallelSurfaceLICPassInternals.h
 * @brief  The state of a vtkParallelSurfaceLICPass across frames (private to the module):
 *         vtkPSLPassState, which the pass's one-rank frame and its parallel frame
 *         (vtkPSLParallelFrame) share, and the pass's Internals, which is that state.
 */
#ifndef vtkParallelSurfaceLICPassInternals_h
#define vtkParallelSurfaceLICPassInternals_h

#include "vtkParallelSurfaceLICPass.h"

#include "vtkDualDepthPeelingPass.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkOpenGLFXAAFilter.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOrderIndependentTranslucentPass.h"
#include "vtkPSLFrameReport.h"
#include "vtkPSLParallelSettings.h"
#include "vtkPSLStripeCompositer.h"
#include "vtkPSLStripeRenderer.h"
#include "vtkPSLSurfaceGeometry.h"
#include "vtkPSLSurfaceInput.h"
#include "vtkPSLTiledScreenshot.h"
#include "vtkPSLTranslucentSurfaces.h"
#include "vtkPropCollection.h"
#include "vtkSmartPointer.h"
#include "vtkWeakPointer.h"
#include "vtk_glew.h"

#include "psl_frame_settings.h"
#include "psl_progressive.h"
#include "psl_stage_plan.h"

#include <functional>
#include <map>
#include <string>
#include <vector>

class vtkPSLPassState
{
public:
  psl::FrameSettings Settings;             // the LIC settings (the shared ones: the root's)
  vtkNew<vtkPSLParallelSettings> Parallel; // GetParallelSettings()
  vtkNew<vtkPSLFrameReport> Report;        // GetLastFrame()
  vtkNew<vtkPropCollection> LICProps;
  vtkNew<vtkPSLStripeRenderer> Stripe; // the three stages, on the whole viewport or a stripe
  vtkPSLSurfaceGeometry* Surfaces = Stripe->GetGeometry();          // the LIC surfaces and volumes
  std::map<std::string, double>& Times = Stripe->GetClock().Wall;   // wall seconds per stage
  std::map<std::string, double>& CpuTimes = Stripe->GetClock().Cpu; // CPU seconds per stage
  vtkPolyData* SurfaceOf(vtkActor* actor) { return this->Surfaces->GetInput()->SurfaceOf(actor); }

  vtkWeakPointer<vtkOpenGLRenderWindow> Context; // weak: the window may go first

  psl::StagePlan StagePlan;      // the last frame's stages, structured
  std::string Plan;              // ... and as text
  std::string LastWarning;       // the last warning printed (a repeated one is printed once)
  std::string FrameWarnings;     // this rank's problems with the frame's input (one per line)
  std::string Warning;           // the frame's warnings (every rank's, in parallel frames)
  int EmptyLICProps = 0;         // LIC props whose surface is empty on this rank, this frame
  std::string Error;             // the last frame's error (every rank, parallel frames)
  std::string LastReportedError; // to report a repeated error once
  std::vector<vtkActor*> FrameActors;
  bool MeasureFrame = false;
  vtkNew<vtkOpenGLFXAAFilter> FXAA;        // the renderer's FXAA, when it asks for it (ApplyFXAA)
  vtkNew<vtkDualDepthPeelingPass> Peeling; // its depth peeling (TranslucentPassOf)
  vtkNew<vtkOrderIndependentTranslucentPass> OIT; // ... or its OIT (TranslucentPassOf)
  vtkPSLTiledScreenshot Tiles;                    // the frame's place in a tiled screenshot
  vtkNew<vtkPSLTranslucentSurfaces> Translucent;  // frames with a translucent LIC surface

  // sort-first state
  vtkNew<vtkPSLStripeCompositer> Compositer;
  bool ParallelActive = false; // inside a parallel frame: the contrast reductions are collective
  // the columns the projection of this rank's part (bricks, pieces) is scissored to; -1: all
  int ProjectColumns[2] = { 0, -1 };
  psl::ProgressiveModel Progressive; // the still and interactive frames' times (InteractiveLIC)
  // What the tests set through their interface (vtkPSLPassTesting, built with the tests only):
  // a stand-in for the reduction over the ranks, a fault in a stage (Fault returns true with the
  // error when the stage must fail), the LIC stage's debug output, the intermediates kept in host
  // memory, and a stripe set by hand (own rows, projected rows).
  std::function<void(unsigned long long*, int)> TestReduction;
  std::function<bool(const char* stage, std::string& error)> Fault;
  int LICOutput = 0;
  bool Capture = false;
  bool StripeSet = false;
  int StripeRows[4] = { 0, 0, 0, 0 };
  bool Failed(const char* stage, std::string& error)
  {
    return this->Fault && this->Fault(stage, error);
  }
  // Working buffers of a parallel frame, reused from frame to frame: steady-state frames allocate
  // nothing (fresh multi-megabyte blocks would be page-faulted in again every frame once glibc
  // serves them with mmap, as it does after a process freed blocks above its mmap threshold).
  struct ScratchBuffers
  {
    std::vector<unsigned char> StripeRGBA;
    std::vector<float> StripeDepth;
    std::vector<unsigned char> ImageRGBA; // the LIC image of a translucent frame (ShareImage)
    std::vector<float> ImageDepth;
  } Scratch;

  void Tic(bool finish)
  {
    if (finish)
    {
      glFinish();
    }
    this->Stripe->GetClock().Start();
  }
  void Toc(bool finish, const char* stage)
  {
    if (finish)
    {
      glFinish();
    }
    this->Stripe->GetClock().Stop(stage);
  }

  void Release(vtkWindow* w)
  {
    // A window whose X display is already closed (ParaView tearing down its views at exit)
    // cannot be made current: the stages drop their GL handles without GL calls.
    const bool lost =
      w && !w->GetGenericDisplayId() && !(this->Context && this->Context->IsCurrent());
    this->Stripe->ReleaseGraphicsResources(w, lost);
    this->Translucent->ReleaseGraphicsResources(w, lost);
    if (!lost)
    {
      this->FXAA->ReleaseGraphicsResources();
      this->Peeling->ReleaseGraphicsResources(w);
      this->OIT->ReleaseGraphicsResources(w);
    }
    this->Context = nullptr;
  }
};

class vtkParallelSurfaceLICPass::vtkInternals : public vtkPSLPassState
{
};

#endif
