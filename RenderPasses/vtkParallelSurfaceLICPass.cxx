// SPDX-License-Identifier: BSD-3-Clause
#include "vtkParallelSurfaceLICPass.h"

#include "vtkActor.h"
#include "vtkAppendPolyData.h"
#include "vtkCamera.h"
#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkCommunicator.h"
#include "vtkCompositeDataIterator.h"
#include "vtkCompositeDataSet.h"
#include "vtkDataArray.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkIntArray.h"
#include "vtkMPICommunicator.h"
#include "vtkMatrix3x3.h"
#include "vtkMatrix4x4.h"
#include "vtkMultiProcessController.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLBufferObject.h"
#include "vtkOpenGLFramebufferObject.h"
#include "vtkOpenGLQuadHelper.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLShaderCache.h"
#include "vtkOpenGLState.h"
#include "vtkPSLStripeCompositer.h"
#include "vtkPSLSurfaceGeometry.h"
#include "vtkPSLSurfaceInput.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkPropCollection.h"
#include "vtkProperty.h"
#include "vtkRenderState.h"
#include "vtkRenderStepsPass.h"
#include "vtkRenderer.h"
#include "vtkScalarsToColors.h"
#include "vtkShaderProgram.h"
#include "vtkSmartPointer.h"
#include "vtkTextureObject.h"
#include "vtkUnsignedCharArray.h"
#include "vtkWeakPointer.h"
#include "vtk_glew.h"

#include "psl_bricks.h"
#include "psl_clock.h"
#include "psl_contrast.h"
#include "psl_coverage.h"
#include "psl_frame_settings.h"
#include "psl_lic_reference.h"
#include "psl_noise.h"
#include "psl_pixel_balancer.h"
#include "psl_stripes.h"
#include "psl_tile_codec.h"

// embedded shaders (Shaders/*.glsl)
#include "psl_composite_fs.h"
#include "psl_count_fs.h"
#include "psl_count_vs.h"
#include "psl_highpass_fs.h"
#include "psl_lic_fs.h"
#include "psl_projection_fs.h"
#include "psl_projection_vs.h"
#include "psl_quad_vs.h"
#include "psl_shade_fs.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <limits>
#include <map>
#include <new>
#include <sstream>
#include <stdexcept>
#include <thread>

#include <sys/resource.h>
#include <vector>

namespace {
std::string WithDefines(const char* src, const std::string& defines)
{
  std::string s(src);
  const std::string tag = "//PSL::Defines";
  const auto pos = s.find(tag);
  if (pos != std::string::npos)
  {
    s.replace(pos, tag.size(), defines);
  }
  return s;
}

// Column-major float copy of a (row-major, untransposed) vtkMatrix4x4, for glUniformMatrix4fv.
void ToGL(vtkMatrix4x4* m, float out[16])
{
  for (int c = 0; c < 4; ++c)
  {
    for (int r = 0; r < 4; ++r)
    {
      out[c * 4 + r] = static_cast<float>(m->GetElement(r, c));
    }
  }
}

// The GL state the stages change, saved on construction and restored on destruction.
struct SavedGLState
{
  explicit SavedGLState(vtkOpenGLState* st)
    : Viewport(st)
    , DepthFunc(st)
    , DepthMask(st)
    , ClearColor(st)
    , Scissor(st)
    , DepthTest(st, GL_DEPTH_TEST)
    , Blend(st, GL_BLEND)
    , ScissorTest(st, GL_SCISSOR_TEST)
    , Cull(st, GL_CULL_FACE)
  {}
  vtkOpenGLState::ScopedglViewport Viewport;
  vtkOpenGLState::ScopedglDepthFunc DepthFunc;
  vtkOpenGLState::ScopedglDepthMask DepthMask;
  vtkOpenGLState::ScopedglClearColor ClearColor;
  vtkOpenGLState::ScopedglScissor Scissor;
  vtkOpenGLState::ScopedglEnableDisable DepthTest;
  vtkOpenGLState::ScopedglEnableDisable Blend;
  vtkOpenGLState::ScopedglEnableDisable ScissorTest;
  vtkOpenGLState::ScopedglEnableDisable Cull;
};

// Complete non-blocking requests, napping between checks instead of spinning.
void WaitAllSleeping(std::vector<vtkMPICommunicator::Request>& reqs)
{
  for (;;)
  {
    bool all = true;
    for (auto& r : reqs)
    {
      all = r.Test() && all;
    }
    if (all)
    {
      return;
    }
    std::this_thread::sleep_for(std::chrono::microseconds(50));
  }
}

// How the projection stage gets its field: it projects (the default), it projects this rank's
// brick only and stops there (bricked, before the exchange), or it takes a composited field.
enum class FieldMode
{
  Project,
  ProjectOnly,
  FromField
};

// The camera's world-to-device matrix (the projection after the model-view transform).
void WorldToDevice(vtkRenderer* ren, vtkMatrix4x4* wcdc)
{
  vtkCamera* cam = ren->GetActiveCamera();
  vtkNew<vtkMatrix4x4> vcdc;
  vcdc->DeepCopy(cam->GetProjectionTransformMatrix(ren->GetTiledAspectRatio(), -1, 1));
  vtkMatrix4x4::Multiply4x4(vcdc, cam->GetModelViewTransformMatrix(), wcdc);
}

// The camera's world-to-view and view-to-device matrices (vcdc, and both column-major for GL), the
// latter restricted to rows [pb, pe) of an h-row viewport: normalised device y of those rows maps
// to
// [-1, 1], so a stripe's projection has the full viewport's sample positions.
void FrameMatrices(
  vtkRenderer* ren, int h, int pb, int pe, vtkMatrix4x4* vcdc, float wcvcF[16], float vcdcF[16])
{
  vtkCamera* cam = ren->GetActiveCamera();
  vtkMatrix4x4* wcvc = cam->GetModelViewTransformMatrix();
  // (the vtkRenderer* overload returns a transposed matrix; this one is the plain projection)
  vcdc->DeepCopy(cam->GetProjectionTransformMatrix(ren->GetTiledAspectRatio(), -1, 1));
  const int fh = pe - pb;
  if (fh != h)
  {
    const double k = static_cast<double>(h) / fh;
    const double c = static_cast<double>(pb + pe) / h - 1.0;
    vtkNew<vtkMatrix4x4> sub;
    sub->SetElement(1, 1, k);
    sub->SetElement(1, 3, -k * c);
    vtkMatrix4x4::Multiply4x4(sub, vcdc, vcdc);
  }
  ToGL(wcvc, wcvcF);
  ToGL(vcdc, vcdcF);
}

}

//------------------------------------------------------------------------------
class vtkParallelSurfaceLICPass::vtkInternals
{
public:
  vtkNew<vtkPropCollection> LICProps;
  vtkNew<vtkPSLSurfaceGeometry> Surfaces; // the LIC surfaces and vector volumes on the GPU
  vtkPolyData* SurfaceOf(vtkActor* actor) { return this->Surfaces->GetInput()->SurfaceOf(actor); }

  vtkWeakPointer<vtkOpenGLRenderWindow> Context; // weak: the window may go first
  int Size[2] = { 0, 0 };

  vtkNew<vtkTextureObject> VectorTex;   // RG32F
  vtkNew<vtkTextureObject> ColorTex;    // RGBA8
  vtkNew<vtkTextureObject> DepthTex;    // depth 32F
  vtkNew<vtkTextureObject> LICTex;      // R32F
  vtkNew<vtkTextureObject> HighPassTex; // R32F
  vtkNew<vtkTextureObject> NoiseTex;    // R8
  vtkNew<vtkOpenGLFramebufferObject> ProjectionFBO;
  vtkNew<vtkTextureObject> ColorDepthTex; // depth 32F of the surface-colour pass
  vtkNew<vtkOpenGLFramebufferObject> ColorFBO;
  vtkNew<vtkOpenGLFramebufferObject> LICFBO;
  vtkNew<vtkOpenGLFramebufferObject> HighPassFBO;
  bool TexturesAllocated = false;
  int NoiseSize[2] = { 0, 0 };
  int NoiseOrigin[2] = { 0, 0 };
  unsigned int NoiseSeed = 0;
  std::vector<vtkSmartPointer<vtkImageData>> ExtraBricks;

  GLuint VAO = 0;

  /// One glReadPixels of a ReadRows() call: from the read buffer chosen by `Select`.
  struct ReadRequest
  {
    std::function<void()> Select;
    GLenum Format, Type;
    void* Destination;
  };

  /**
   * Read the rows y0..y0+h of the bound read framebuffer into client memory. (A pixel pack
   * buffer kept from frame to frame was tried: llvmpipe's path through it is about 40% slower.)
   */
  static void ReadRows(int w, int y0, int h, const std::vector<ReadRequest>& reads)
  {
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    for (const auto& r : reads)
    {
      r.Select();
      glReadPixels(0, y0, w, h, r.Format, r.Type, r.Destination);
    }
  }
  std::map<std::string, std::unique_ptr<vtkOpenGLQuadHelper>> Quads;

  vtkNew<vtkFloatArray> CapturedVectors;
  vtkNew<vtkFloatArray> CapturedDepth;
  vtkNew<vtkFloatArray> CapturedLIC;
  int CapturedSize[2] = { 0, 0 };
  double ContrastRange[2] = { 0, 1 };

  std::string Plan;
  std::map<std::string, double> Times;    // wall seconds per stage
  std::map<std::string, double> CpuTimes; // process CPU seconds per stage
  std::string LastWarning;       // the last warning printed (a repeated one is printed once)
  std::string FrameWarnings;     // this rank's problems with the frame's input (one per line)
  std::string Warning;           // the frame's warnings (every rank's, in parallel frames)
  int EmptyLICProps = 0;         // LIC props whose surface is empty on this rank, this frame
  std::string Error;             // the last frame's error (every rank, parallel frames)
  std::string LastReportedError; // to report a repeated error once
  std::vector<vtkActor*> FrameActors;
  bool MeasureFrame = false;

  // sort-first state
  vtkNew<vtkPSLStripeCompositer> Compositer;
  bool ParallelActive = false; // inside a parallel frame: ReduceRange() is collective
  bool SleepFrame = false;     // this frame's waits sleep (SleepWhileWaiting)
  int ReductionsDone = 0;
  double ReduceWall = 0, ReduceCpu = 0;
  std::vector<int> LastBoundaries;
  std::vector<int> NextBoundaries; // root: time-based plan for the next frame
  psl::TimeBalancer TimeBalance;   // root: learned per-row cost (time-based balancing)
  struct ProjectedField
  {
    FieldMode Mode = FieldMode::Project;
    bool ClipToBricks = true;          // ProjectOnly: only the fragments inside this rank's bricks
    std::vector<float> Vectors;        // 2 per pixel
    std::vector<unsigned char> Colors; // RGBA8
    std::vector<float> Depth;
  } Field;
  psl::PixelCountBalancer PixelBalancer; // root: pixel counting's shares and controller
  double BrickBytesSent = 0;             // bricked: bytes of projected-field pieces sent this frame
  std::vector<int> RowCoverage;          // covered pixels per owned row of the last LIC (-1: none)
  // Working buffers of a parallel frame, reused from frame to frame: steady-state frames allocate
  // nothing (fresh multi-megabyte blocks would be page-faulted in again every frame once glibc
  // serves them with mmap, as it does after a process freed blocks above its mmap threshold).
  struct ScratchBuffers
  {
    std::vector<unsigned char> StripeRGBA;
    std::vector<float> StripeDepth;
    std::vector<std::vector<std::uint8_t>> PiecesOut, PiecesIn;
    std::vector<float> Values, PieceDepth, PiecePayload, Payload, Depth;
    std::vector<std::uint8_t> Mask;
    std::vector<int> From;
    psl::TileScratch Codec;
  } Scratch;
  const char* CountPath = "";                           // how the last pixel count was rasterised
  double TotalEstimatedPixels = 0;                      // root: the weights of the whole image
  std::vector<std::map<std::string, double>> RankStats; // root: the last frame, per rank
  vtkNew<vtkTextureObject> ShadeColorTex;               // RGBA8 stripe output (non-root)
  vtkNew<vtkOpenGLFramebufferObject> ShadeFBO;
  vtkNew<vtkTextureObject> CountColorTex; // pixel counting target
  vtkNew<vtkTextureObject> CountDepthTex;
  vtkNew<vtkOpenGLFramebufferObject> CountFBO;
  int CountSize[2] = { 0, 0 };
  vtkNew<vtkTextureObject> AssembledColorTex; // root: the other ranks' stripes
  vtkNew<vtkTextureObject> AssembledDepthTex;
  int AssembledSize[2] = { 0, 0 };

  double TicWall = 0, TicCpu = 0;
  void Tic(bool finish)
  {
    if (finish)
    {
      glFinish();
    }
    this->ReduceWall = this->ReduceCpu = 0;
    this->TicWall = psl::WallSeconds();
    this->TicCpu = psl::CpuSeconds();
  }
  void Toc(bool finish, const char* stage)
  {
    if (finish)
    {
      glFinish();
    }
    this->Times[stage] += psl::WallSeconds() - this->TicWall - this->ReduceWall;
    this->CpuTimes[stage] += psl::CpuSeconds() - this->TicCpu - this->ReduceCpu;
  }

  bool AllocateCountTarget(int w, int h)
  {
    if (this->CountSize[0] == w && this->CountSize[1] == h)
    {
      return true;
    }
    this->CountColorTex->SetContext(this->Context);
    this->CountDepthTex->SetContext(this->Context);
    bool ok = this->CountColorTex->Allocate2D(w, h, 1, VTK_UNSIGNED_CHAR);
    ok = ok && this->CountDepthTex->AllocateDepth(w, h, vtkTextureObject::Float32);
    if (!ok)
    {
      return false;
    }
    this->CountFBO->SetContext(this->Context);
    vtkOpenGLState* st = this->Context->GetState();
    st->PushFramebufferBindings();
    this->CountFBO->Bind();
    this->CountFBO->AddColorAttachment(0, this->CountColorTex);
    this->CountFBO->AddDepthAttachment(this->CountDepthTex);
    this->CountFBO->ActivateDrawBuffers(1);
    ok = this->CountFBO->CheckFrameBufferStatus(GL_FRAMEBUFFER) != 0;
    st->PopFramebufferBindings();
    if (ok)
    {
      this->CountSize[0] = w;
      this->CountSize[1] = h;
    }
    return ok;
  }

  vtkOpenGLQuadHelper* Quad(const std::string& key, const std::string& fs)
  {
    auto& q = this->Quads[key];
    if (!q)
    {
      q.reset(new vtkOpenGLQuadHelper(this->Context, psl_quad_vs, fs.c_str(), ""));
    }
    else
    {
      this->Context->GetShaderCache()->ReadyShaderProgram(q->Program);
    }
    return q->Program ? q.get() : nullptr;
  }

  void Release(vtkWindow* w)
  {
    // A window whose X display is already closed (ParaView tearing down its views at exit)
    // cannot be made current: drop the GL handles without GL calls, and leave the quad helpers,
    // whose release would make the dead context current, to the process's exit.
    if (w && !w->GetGenericDisplayId() && !(this->Context && this->Context->IsCurrent()))
    {
      for (auto& q : this->Quads)
      {
        q.second.release();
      }
      this->Quads.clear();
      this->Surfaces->ReleaseGraphicsResources(w, true);
      this->VAO = 0;
      this->TexturesAllocated = false;
      this->Context = nullptr;
      return;
    }
    this->Surfaces->ReleaseGraphicsResources(w, false);
    for (auto& q : this->Quads)
    {
      q.second->ReleaseGraphicsResources(w);
    }
    this->Quads.clear();
    this->VectorTex->ReleaseGraphicsResources(w);
    this->ColorTex->ReleaseGraphicsResources(w);
    this->DepthTex->ReleaseGraphicsResources(w);
    this->LICTex->ReleaseGraphicsResources(w);
    this->HighPassTex->ReleaseGraphicsResources(w);
    this->NoiseTex->ReleaseGraphicsResources(w);
    this->ProjectionFBO->ReleaseGraphicsResources(w);
    this->ColorDepthTex->ReleaseGraphicsResources(w);
    this->ColorFBO->ReleaseGraphicsResources(w);
    this->LICFBO->ReleaseGraphicsResources(w);
    this->HighPassFBO->ReleaseGraphicsResources(w);
    this->ShadeColorTex->ReleaseGraphicsResources(w);
    this->ShadeFBO->ReleaseGraphicsResources(w);
    this->CountColorTex->ReleaseGraphicsResources(w);
    this->CountDepthTex->ReleaseGraphicsResources(w);
    this->CountFBO->ReleaseGraphicsResources(w);
    this->AssembledColorTex->ReleaseGraphicsResources(w);
    this->AssembledDepthTex->ReleaseGraphicsResources(w);
    this->CountSize[0] = this->CountSize[1] = 0;
    this->AssembledSize[0] = this->AssembledSize[1] = 0;
    if (this->VAO)
    {
      glDeleteVertexArrays(1, &this->VAO);
      this->VAO = 0;
    }
    this->TexturesAllocated = false;
    this->NoiseSize[0] = this->NoiseSize[1] = 0;
    this->Context = nullptr;
    this->Size[0] = this->Size[1] = 0;
  }

  /**
   * Render targets of w x h pixels or taller: stripe heights change from frame to frame, so the
   * targets keep a capacity (up to maxH rows) and are reallocated only when a stripe outgrows it.
   * The shaders clamp their samples to the h rows in use, so the spare rows never matter. Size
   * holds the allocated (capacity) size.
   */
  bool AllocateTargets(int w, int h, int maxH)
  {
    if (this->TexturesAllocated && this->Size[0] == w && h <= this->Size[1])
    {
      return true; // never shrunk: at most the viewport, and a bricked frame alternates sizes
    }
    h = std::max(h, std::min(maxH, h + h / 8 + 16));
    auto setup = [&](vtkTextureObject* t, bool linear) {
      t->SetContext(this->Context);
      t->SetWrapS(vtkTextureObject::ClampToEdge);
      t->SetWrapT(vtkTextureObject::ClampToEdge);
      t->SetMinificationFilter(linear ? vtkTextureObject::Linear : vtkTextureObject::Nearest);
      t->SetMagnificationFilter(linear ? vtkTextureObject::Linear : vtkTextureObject::Nearest);
    };
    setup(this->VectorTex, true);
    setup(this->ColorTex, false);
    setup(this->DepthTex, false);
    setup(this->LICTex, false);
    setup(this->HighPassTex, true);
    bool ok = this->VectorTex->Allocate2D(w, h, 2, VTK_FLOAT);
    ok = ok && this->ColorTex->Allocate2D(w, h, 4, VTK_UNSIGNED_CHAR);
    ok = ok && this->DepthTex->AllocateDepth(w, h, vtkTextureObject::Float32);
    setup(this->ColorDepthTex, false);
    ok = ok && this->ColorDepthTex->AllocateDepth(w, h, vtkTextureObject::Float32);
    ok = ok && this->LICTex->Allocate2D(w, h, 1, VTK_FLOAT);
    ok = ok && this->HighPassTex->Allocate2D(w, h, 1, VTK_FLOAT);
    setup(this->ShadeColorTex, false);
    ok = ok && this->ShadeColorTex->Allocate2D(w, h, 4, VTK_UNSIGNED_CHAR);
    if (!ok)
    {
      return false;
    }
    this->ProjectionFBO->SetContext(this->Context);
    this->ColorFBO->SetContext(this->Context);
    this->LICFBO->SetContext(this->Context);
    this->HighPassFBO->SetContext(this->Context);
    this->ShadeFBO->SetContext(this->Context);
    vtkOpenGLState* st = this->Context->GetState();
    st->PushFramebufferBindings();
    this->ProjectionFBO->Bind();
    this->ProjectionFBO->AddColorAttachment(0, this->VectorTex);
    this->ProjectionFBO->AddColorAttachment(1, this->ColorTex);
    this->ProjectionFBO->AddDepthAttachment(this->DepthTex);
    this->ProjectionFBO->ActivateDrawBuffers(2);
    ok = this->ProjectionFBO->CheckFrameBufferStatus(GL_FRAMEBUFFER) != 0;
    this->ColorFBO->Bind();
    this->ColorFBO->AddColorAttachment(0, this->ColorTex);
    this->ColorFBO->AddDepthAttachment(this->ColorDepthTex);
    this->ColorFBO->ActivateDrawBuffers(1);
    ok = ok && this->ColorFBO->CheckFrameBufferStatus(GL_FRAMEBUFFER) != 0;
    this->LICFBO->Bind();
    this->LICFBO->AddColorAttachment(0, this->LICTex);
    this->LICFBO->AddDepthAttachment(this->DepthTex);
    this->LICFBO->ActivateDrawBuffers(1);
    ok = ok && this->LICFBO->CheckFrameBufferStatus(GL_FRAMEBUFFER) != 0;
    this->HighPassFBO->Bind();
    this->HighPassFBO->AddColorAttachment(0, this->HighPassTex);
    this->HighPassFBO->AddDepthAttachment(this->DepthTex);
    this->HighPassFBO->ActivateDrawBuffers(1);
    ok = ok && this->HighPassFBO->CheckFrameBufferStatus(GL_FRAMEBUFFER) != 0;
    this->ShadeFBO->Bind();
    this->ShadeFBO->AddColorAttachment(0, this->ShadeColorTex);
    this->ShadeFBO->AddDepthAttachment(this->DepthTex);
    this->ShadeFBO->ActivateDrawBuffers(1);
    ok = ok && this->ShadeFBO->CheckFrameBufferStatus(GL_FRAMEBUFFER) != 0;
    st->PopFramebufferBindings();
    this->TexturesAllocated = ok;
    this->Size[0] = w;
    this->Size[1] = h;
    return ok;
  }

  /// The screen-anchored noise of a whole w x h viewport (a stripe samples it at its row offset).
  bool UpdateNoise(int x0, int y0, int w, int h, unsigned int seed)
  {
    if (this->NoiseSize[0] == w && this->NoiseSize[1] == h && this->NoiseSeed == seed &&
        this->NoiseOrigin[0] == x0 && this->NoiseOrigin[1] == y0)
    {
      return false;
    }
    this->NoiseOrigin[0] = x0;
    this->NoiseOrigin[1] = y0;
    std::vector<std::uint8_t> bytes;
    psl::FillNoise(bytes, x0, y0, w, h, seed);
    this->NoiseTex->SetContext(this->Context);
    this->NoiseTex->SetMinificationFilter(vtkTextureObject::Linear);
    this->NoiseTex->SetMagnificationFilter(vtkTextureObject::Linear);
    this->NoiseTex->SetWrapS(vtkTextureObject::ClampToEdge);
    this->NoiseTex->SetWrapT(vtkTextureObject::ClampToEdge);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    this->NoiseTex->Create2DFromRaw(w, h, 1, VTK_UNSIGNED_CHAR, bytes.data());
    this->NoiseSize[0] = w;
    this->NoiseSize[1] = h;
    this->NoiseSeed = seed;
    return true;
  }

  /**
   * The surface colours of the projected rows pb..pb+fh of a w x h viewport, drawn by the LIC
   * props' own mappers (actor->RenderOpaqueGeometry) into ColorTex: exactly the colours and the
   * lighting that the Surface representation shows (scalar colouring through the lookup table or
   * its colour texture, cell and point data, direct RGB, NaN colour, the light kit, Ambient,
   * Diffuse and Specular). The viewport is shifted down by pb rows, so the target holds the
   * stripe's rows of the full-viewport image; the mapper's own depth buffer decides visibility
   * among the LIC props. Returns the number of props drawn.
   */
  int RenderSurfaceColors(
    vtkRenderer* ren, const std::vector<vtkActor*>& actors, int w, int h, int pb, int fh)
  {
    vtkOpenGLState* st = this->Context->GetState();
    vtkOpenGLState::ScopedglViewport viewportSaver(st);
    st->PushFramebufferBindings();
    this->ColorFBO->Bind();
    this->ColorFBO->ActivateDrawBuffers(1);
    st->vtkglDisable(GL_SCISSOR_TEST);
    st->vtkglClearColor(0, 0, 0, 0);
    st->vtkglClearDepth(1.0);
    st->vtkglDepthMask(GL_TRUE);
    st->vtkglColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    st->vtkglClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    st->vtkglViewport(0, -pb, w, h);
    st->vtkglScissor(0, 0, w, fh);
    st->vtkglEnable(GL_SCISSOR_TEST);
    st->vtkglEnable(GL_DEPTH_TEST);
    st->vtkglDepthFunc(GL_LEQUAL);
    st->vtkglDisable(GL_BLEND);
    int drawn = 0;
    for (vtkActor* actor : actors)
    {
      drawn += actor->RenderOpaqueGeometry(ren) > 0 ? 1 : 0;
    }
    st->PopFramebufferBindings();
    return drawn;
  }

  /**
   * The histogram of the HSL lightness of the blended colour (what the shading stage writes) of
   * the covered pixels in `rows` rows from row y0 of the projection targets: the surface colours
   * are read back, blended with the stretched LIC values `lic` (-1: uncovered) as the shading
   * shader does. The colour contrast stretch is taken from it.
   */
  void LightnessHistogram(const float* lic, int w, int y0, int rows,
    const psl::ContrastBounds& licStretch, int colorMode, double intensity,
    psl::ContrastHistogram& hist)
  {
    std::vector<unsigned char> rgba(static_cast<std::size_t>(4) * w * rows);
    vtkOpenGLState* st = this->Context->GetState();
    st->PushReadFramebufferBinding();
    this->ProjectionFBO->Bind(GL_READ_FRAMEBUFFER);
    vtkOpenGLFramebufferObject* fbo = this->ProjectionFBO;
    ReadRows(w, y0, rows,
      { { [fbo]() { fbo->ActivateReadBuffer(1); }, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data() } });
    st->PopReadFramebufferBinding();
    const float k = static_cast<float>(intensity);
    for (std::size_t i = 0, n = static_cast<std::size_t>(w) * rows; i < n; ++i)
    {
      if (!(lic[i] >= 0))
      {
        continue;
      }
      const float L = psl::Stretch(lic[i], licStretch);
      float o[3];
      for (int c = 0; c < 3; ++c)
      {
        const float col = rgba[4 * i + c] / 255.0f;
        const float v = colorMode == 1 ? col * (1.0f + k * (2.0f * L - 1.0f)) : col + k * (L - col);
        o[c] = std::min(1.0f, std::max(0.0f, v));
      }
      hist.Add(psl::Lightness(o));
    }
  }

  void ReadBack(vtkOpenGLFramebufferObject* fbo, int attachment, GLenum format, int comps, int w,
    int h, vtkFloatArray* out, int y0 = 0)
  {
    out->SetNumberOfComponents(comps);
    out->SetNumberOfTuples(static_cast<vtkIdType>(w) * h);
    vtkOpenGLState* st = this->Context->GetState();
    st->PushReadFramebufferBinding();
    fbo->Bind(GL_READ_FRAMEBUFFER);
    if (format != GL_DEPTH_COMPONENT)
    {
      fbo->ActivateReadBuffer(attachment);
    }
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, y0, w, h, format, GL_FLOAT, out->GetPointer(0));
    st->PopReadFramebufferBinding();
  }
};

//------------------------------------------------------------------------------
vtkStandardNewMacro(vtkParallelSurfaceLICPass);

//------------------------------------------------------------------------------
vtkParallelSurfaceLICPass::vtkParallelSurfaceLICPass()
  : Internals(new vtkInternals)
{
  this->SetController(vtkMultiProcessController::GetGlobalController());
}

//------------------------------------------------------------------------------
vtkParallelSurfaceLICPass::~vtkParallelSurfaceLICPass()
{
  if (this->Internals->Context)
  {
    this->Internals->Context->MakeCurrent();
    this->ReleaseGraphicsResources(this->Internals->Context);
  }
  this->SetDelegatePass(nullptr);
  this->SetVectorVolume(nullptr);
  this->SetController(nullptr);
}

//------------------------------------------------------------------------------
void vtkParallelSurfaceLICPass::SetController(vtkMultiProcessController* controller)
{
  vtkSetObjectBodyMacro(Controller, vtkMultiProcessController, controller);
}

//------------------------------------------------------------------------------
void vtkParallelSurfaceLICPass::SetCompressStripes(bool compress)
{
  if (this->Internals->Compositer->GetCompressStripes() != compress)
  {
    this->Internals->Compositer->SetCompressStripes(compress);
    this->Modified();
  }
}
bool vtkParallelSurfaceLICPass::GetCompressStripes()
{
  return this->Internals->Compositer->GetCompressStripes();
}
vtkPSLStripeCompositer* vtkParallelSurfaceLICPass::GetCompositer()
{
  return this->Internals->Compositer;
}

//------------------------------------------------------------------------------
void vtkParallelSurfaceLICPass::GetLastStripeBoundaries(vtkIntArray* out)
{
  if (!out)
  {
    return;
  }
  out->SetNumberOfComponents(1);
  out->SetNumberOfTuples(static_cast<vtkIdType>(this->Internals->LastBoundaries.size()));
  for (std::size_t i = 0; i < this->Internals->LastBoundaries.size(); ++i)
  {
    out->SetValue(static_cast<vtkIdType>(i), this->Internals->LastBoundaries[i]);
  }
}
const char* vtkParallelSurfaceLICPass::GetLastError()
{
  return this->Internals->Error.c_str();
}
int vtkParallelSurfaceLICPass::GetLastNumberOfRanks()
{
  return static_cast<int>(this->Internals->RankStats.size());
}
double vtkParallelSurfaceLICPass::GetLastRankValue(int rank, const char* key)
{
  const auto& stats = this->Internals->RankStats;
  if (rank < 0 || rank >= static_cast<int>(stats.size()) || !key)
  {
    return 0.0;
  }
  auto it = stats[rank].find(key);
  return it == stats[rank].end() ? 0.0 : it->second;
}
double vtkParallelSurfaceLICPass::GetLastStageCPUTime(const char* stage)
{
  auto it = this->Internals->CpuTimes.find(stage ? stage : "");
  return it == this->Internals->CpuTimes.end() ? 0.0 : it->second;
}
bool vtkParallelSurfaceLICPass::Measure() const
{
  return this->Internals->MeasureFrame;
}

//------------------------------------------------------------------------------
void vtkParallelSurfaceLICPass::SetDelegatePass(vtkRenderPass* pass)
{
  vtkSetObjectBodyMacro(DelegatePass, vtkRenderPass, pass);
}

//------------------------------------------------------------------------------
void vtkParallelSurfaceLICPass::SetVectorVolume(vtkImageData* volume)
{
  vtkSetObjectBodyMacro(VectorVolume, vtkImageData, volume);
}

//------------------------------------------------------------------------------
void vtkParallelSurfaceLICPass::AddVectorBrick(vtkImageData* brick)
{
  if (brick)
  {
    this->Internals->ExtraBricks.emplace_back(brick);
    this->Modified();
  }
}

//------------------------------------------------------------------------------
void vtkParallelSurfaceLICPass::RemoveAllVectorBricks()
{
  if (!this->Internals->ExtraBricks.empty())
  {
    this->Internals->ExtraBricks.clear();
    this->Modified();
  }
}

//------------------------------------------------------------------------------
int vtkParallelSurfaceLICPass::GetNumberOfVectorBricks()
{
  return static_cast<int>(this->LocalBricks().size());
}

//------------------------------------------------------------------------------
vtkImageData* vtkParallelSurfaceLICPass::GetVectorBrick(int index)
{
  const std::vector<vtkImageData*> b = this->LocalBricks();
  return index >= 0 && index < static_cast<int>(b.size()) ? b[index] : nullptr;
}

//------------------------------------------------------------------------------
std::vector<vtkImageData*> vtkParallelSurfaceLICPass::LocalBricks()
{
  std::vector<vtkImageData*> b;
  if (this->VectorVolume)
  {
    b.push_back(this->VectorVolume);
  }
  for (const auto& e : this->Internals->ExtraBricks)
  {
    b.push_back(e);
  }
  return b;
}

//------------------------------------------------------------------------------
bool vtkParallelSurfaceLICPass::UsesVectorVolume()
{
  // a bricked rank may hold no brick itself: its stripe's field comes from the others
  return this->VectorVolume != nullptr ||
         (this->BrickedVectorField && !this->Internals->ExtraBricks.empty()) ||
         (this->BrickedVectorField && this->Controller &&
           this->Controller->GetNumberOfProcesses() > 1 && this->StripeCompositing &&
           !this->StripeSet);
}

//------------------------------------------------------------------------------
void vtkParallelSurfaceLICPass::AddLICProp(vtkProp* prop)
{
  if (prop && !this->Internals->LICProps->IsItemPresent(prop))
  {
    this->Internals->LICProps->AddItem(prop);
    this->Modified();
  }
}

//------------------------------------------------------------------------------
void vtkParallelSurfaceLICPass::RemoveLICProp(vtkProp* prop)
{
  if (prop && this->Internals->LICProps->IsItemPresent(prop))
  {
    this->Internals->Surfaces->Forget(prop);
    this->Internals->LICProps->RemoveItem(prop);
    this->Modified();
  }
}

//------------------------------------------------------------------------------
void vtkParallelSurfaceLICPass::RemoveAllLICProps()
{
  this->Internals->Surfaces->ForgetAll();
  this->Internals->LICProps->RemoveAllItems();
  this->Modified();
}

//------------------------------------------------------------------------------
vtkPropCollection* vtkParallelSurfaceLICPass::GetLICProps()
{
  return this->Internals->LICProps;
}

//------------------------------------------------------------------------------
vtkFloatArray* vtkParallelSurfaceLICPass::GetCapturedVectors()
{
  return this->Internals->CapturedVectors;
}
vtkFloatArray* vtkParallelSurfaceLICPass::GetCapturedDepth()
{
  return this->Internals->CapturedDepth;
}
vtkFloatArray* vtkParallelSurfaceLICPass::GetCapturedLIC()
{
  return this->Internals->CapturedLIC;
}
void vtkParallelSurfaceLICPass::GetCapturedSize(int size[2])
{
  size[0] = this->Internals->CapturedSize[0];
  size[1] = this->Internals->CapturedSize[1];
}
void vtkParallelSurfaceLICPass::GetLastContrastRange(double range[2])
{
  range[0] = this->Internals->ContrastRange[0];
  range[1] = this->Internals->ContrastRange[1];
}
const char* vtkParallelSurfaceLICPass::GetLastStagePlan()
{
  return this->Internals->Plan.c_str();
}
double vtkParallelSurfaceLICPass::GetLastStageTime(const char* stage)
{
  auto it = this->Internals->Times.find(stage ? stage : "");
  return it == this->Internals->Times.end() ? 0.0 : it->second;
}

//------------------------------------------------------------------------------
void vtkParallelSurfaceLICPass::SetStripe(int ownBegin, int ownEnd, int projBegin, int projEnd)
{
  const int v[4] = { ownBegin, ownEnd, projBegin, projEnd };
  if (!this->StripeSet || !std::equal(v, v + 4, this->StripeRows))
  {
    std::copy(v, v + 4, this->StripeRows);
    this->StripeSet = true;
    this->Modified();
  }
}

//------------------------------------------------------------------------------
void vtkParallelSurfaceLICPass::ClearStripe()
{
  if (this->StripeSet)
  {
    this->StripeSet = false;
    this->Modified();
  }
}

//------------------------------------------------------------------------------

//------------------------------------------------------------------------------
void vtkParallelSurfaceLICPass::ReleaseGraphicsResources(vtkWindow* w)
{
  this->Internals->Release(w);
  if (this->DelegatePass)
  {
    this->DelegatePass->ReleaseGraphicsResources(w);
  }
}

//------------------------------------------------------------------------------
void vtkParallelSurfaceLICPass::Render(const vtkRenderState* s)
{
  vtkInternals& I = *this->Internals;
  this->NumberOfRenderedProps = 0;
  I.Times.clear();
  I.CpuTimes.clear();
  I.Error.clear();
  std::ostringstream plan;
  vtkRenderer* ren = s->GetRenderer();
  auto* renWin = vtkOpenGLRenderWindow::SafeDownCast(ren->GetRenderWindow());
  if (!renWin)
  {
    vtkErrorMacro("vtkParallelSurfaceLICPass needs an OpenGL render window.");
    return;
  }
  if (I.Context && I.Context != renWin)
  {
    this->ReleaseGraphicsResources(I.Context);
  }
  I.Context = renWin;

  if (!this->DelegatePass)
  {
    vtkNew<vtkRenderStepsPass> steps;
    this->SetDelegatePass(steps);
  }

  // Split the props: LIC props with usable vectors are ours, the rest go to the delegate.
  I.FrameWarnings.clear();
  I.EmptyLICProps = 0;
  std::vector<vtkProp*> others;
  std::vector<vtkActor*> licActors;
  const bool volumeMode = this->UsesVectorVolume();
  I.Surfaces->GetInput()->SetVectorRequirement(!volumeMode, this->VectorArrayName);
  for (int k = 0; k < s->GetPropArrayCount(); ++k)
  {
    vtkProp* prop = s->GetPropArray()[k];
    vtkActor* actor = vtkActor::SafeDownCast(prop);
    if (!actor || !I.LICProps->IsItemPresent(prop))
    {
      others.push_back(prop);
      continue;
    }
    auto* mapper = vtkPolyDataMapper::SafeDownCast(actor->GetMapper());
    std::string why;
    if (!mapper)
    {
      why = "its mapper is not a vtkPolyDataMapper";
    }
    else
    {
      mapper->Update();
      vtkPolyData* pd = I.SurfaceOf(actor);
      if (!pd)
      {
        why = "its mapper has no vtkPolyData (or composite of vtkPolyData) input";
      }
      else if (pd->GetNumberOfPoints() == 0)
      {
        // (a rank's piece of distributed data may be empty: not worth a warning)
        plan << "prop skipped: its surface is empty on this rank\n";
        others.push_back(prop);
        continue;
      }
      else if (pd->GetNumberOfPolys() == 0 && pd->GetNumberOfStrips() == 0)
      {
        // LIC applies to polygons and strips only: lines and vertices are drawn by the delegate,
        // as the Surface representation draws them (not worth a warning)
        plan << "prop drawn without LIC: it has no polygons (" << pd->GetNumberOfLines()
             << " lines, " << pd->GetNumberOfVerts() << " vertex cells)\n";
        others.push_back(prop);
        continue;
      }
      else if (!volumeMode)
      {
        vtkDataArray* vec = this->VectorArrayName.empty()
                              ? pd->GetPointData()->GetVectors()
                              : pd->GetPointData()->GetArray(this->VectorArrayName.c_str());
        if (!vec)
        {
          why = this->VectorArrayName.empty()
                  ? std::string("it has no active point vectors")
                  : "it has no point array '" + this->VectorArrayName + "'";
          const bool cellArray =
            this->VectorArrayName.empty()
              ? pd->GetCellData()->GetVectors() != nullptr
              : pd->GetCellData()->GetArray(this->VectorArrayName.c_str()) != nullptr;
          if (cellArray)
          {
            why += " (it is cell data: surface LIC needs point vectors, e.g. through Cell Data "
                   "to Point Data)";
          }
        }
        else if (vec->GetNumberOfComponents() != 3)
        {
          why = "its vector array '" + std::string(vec->GetName() ? vec->GetName() : "") +
                "' has " + std::to_string(vec->GetNumberOfComponents()) + " components, not 3";
        }
      }
    }
    if (!why.empty())
    {
      I.FrameWarnings += "Surface LIC skipped for a prop (drawn without LIC): " + why + ".\n";
      plan << "prop skipped: " << why << "\n";
      others.push_back(prop);
      continue;
    }
    licActors.push_back(actor);
    this->AddRemainder(actor, others, plan);
  }

  I.FrameActors = licActors;
  // visible LIC props with an empty surface (the renderer leaves a prop without bounds out of
  // the prop list)
  {
    vtkCollectionSimpleIterator cit;
    I.LICProps->InitTraversal(cit);
    while (vtkProp* prop = I.LICProps->GetNextProp(cit))
    {
      auto* actor = vtkActor::SafeDownCast(prop);
      if (actor && actor->GetVisibility() &&
          std::find(licActors.begin(), licActors.end(), actor) == licActors.end())
      {
        vtkPolyData* pd = I.SurfaceOf(actor);
        I.EmptyLICProps += (!pd || pd->GetNumberOfPoints() == 0) ? 1 : 0;
      }
    }
  }

  vtkMultiProcessController* ctrl = this->Controller;
  const int ranks = ctrl ? ctrl->GetNumberOfProcesses() : 1;
  const bool parallel = ranks > 1 && this->StripeCompositing && !this->StripeSet;
  // Both dynamic balancers feed on the ranks' per-stage CPU times, which are only right when each
  // stage ends with the GL work it queued (glFinish): unfinished, an asynchronous stage's work is
  // charged to whichever later stage waits for it (with EnhanceContrast off nothing in the LIC
  // stage waits, so the LIC was charged to the next frame's projection, a "fixed" cost, and the
  // pixel-counting controller handed one rank the whole image every other frame).
  I.MeasureFrame =
    this->MeasureStageTimes ||
    (parallel && (this->LoadBalancing == TIME_BASED || this->LoadBalancing == PIXEL_COUNTING));

  vtkRenderState s2(ren);
  s2.SetPropArrayAndCount(
    others.empty() ? nullptr : others.data(), static_cast<int>(others.size()));
  s2.SetFrameBuffer(s->GetFrameBuffer());
  s2.SetRequiredKeys(s->GetRequiredKeys());

  if (parallel)
  {
    this->RenderParallel(s, &s2, plan);
    this->ReportWarnings();
    I.Plan = plan.str();
    return;
  }
  plan << "sort-first: off ("
       << (!ctrl              ? "no controller"
            : ranks <= 1      ? "one rank: no compositing, no MPI traffic"
            : this->StripeSet ? "stripe set by SetStripe()"
                              : "StripeCompositing off")
       << ")\n";

  I.Tic(this->Measure());
  this->RenderDelegate(&s2, true);
  I.Toc(this->Measure(), "delegate");

  int w = 0, h = 0, x0 = 0, y0 = 0;
  ren->GetTiledSizeAndOrigin(&w, &h, &x0, &y0);
  int pb = 0, pe = h, ob = 0, oe = h;
  if (this->StripeSet)
  {
    ob = this->StripeRows[0];
    oe = this->StripeRows[1];
    pb = this->StripeRows[2];
    pe = this->StripeRows[3];
  }
  std::string error;
  try
  {
    if (this->InjectedFailure("exception", error))
    {
      throw std::runtime_error(error);
    }
    this->RenderLICStages(ren, ob, oe, pb, pe, false, plan, error);
  }
  catch (const std::exception& e)
  {
    error = std::string("exception: ") + e.what();
  }
  I.Error = error;
  I.Warning = I.FrameWarnings;
  if (licActors.empty() && I.EmptyLICProps > 0 && I.Warning.empty())
  {
    I.Warning = "Surface LIC: every LIC surface is empty (nothing to draw with LIC).\n";
  }
  this->ReportWarnings();
  if (!error.empty())
  {
    if (error != I.LastReportedError)
    {
      vtkErrorMacro("Surface LIC frame failed: " << error);
    }
    this->DrawPlainSurfaces(ren, { { ob, oe } }, plan);
  }
  this->RenderDelegate(&s2, false);
  I.LastReportedError = error;
  I.Plan = plan.str();
}

//------------------------------------------------------------------------------
void vtkParallelSurfaceLICPass::AddRemainder(
  vtkActor* actor, std::vector<vtkProp*>& others, std::ostream& plan)
{
  vtkInternals& I = *this->Internals;
  const std::string lacking = I.Surfaces->GetInput()->BlocksLacking(actor);
  if (!lacking.empty())
  {
    const std::string what = this->VectorArrayName.empty()
                               ? std::string("the active point vectors")
                               : "the point array '" + this->VectorArrayName + "'";
    I.FrameWarnings += "Surface LIC skipped for " + lacking +
                       " of a prop (drawn without LIC): " + "they lack " + what + ".\n";
  }
  if (vtkActor* rest = I.Surfaces->GetInput()->RemainderOf(actor))
  {
    // lines, vertices and blocks without the vectors: drawn by the delegate with the actor's
    // mapper settings, as the Surface representation draws them
    plan << "prop remainder drawn without LIC: "
         << (lacking.empty() ? std::string("its lines and vertices")
                             : lacking + " and any lines and vertices")
         << "\n";
    others.push_back(rest);
  }
}

//------------------------------------------------------------------------------
void vtkParallelSurfaceLICPass::RenderDelegate(const vtkRenderState* s, bool underLIC)
{
  // A vtkRenderStepsPass delegate (the default, and ParaView's) runs in two parts around the LIC
  // surfaces: camera, lights and opaque geometry under them, then translucent geometry, volumes
  // and 2D overlays (a scalar bar) over them, which the LIC's shading would otherwise overwrite
  // (translucent geometry writes no depth). Any other delegate runs whole, under the LIC.
  auto* steps = vtkRenderStepsPass::SafeDownCast(this->DelegatePass);
  if (!steps)
  {
    if (underLIC)
    {
      this->DelegatePass->Render(s);
      this->NumberOfRenderedProps += this->DelegatePass->GetNumberOfRenderedProps();
    }
    return;
  }
  vtkRenderPass* over[3] = { steps->GetTranslucentPass(), steps->GetVolumetricPass(),
    steps->GetOverlayPass() };
  if (underLIC)
  {
    vtkSmartPointer<vtkRenderPass> keep[3] = { over[0], over[1], over[2] };
    steps->SetTranslucentPass(nullptr);
    steps->SetVolumetricPass(nullptr);
    steps->SetOverlayPass(nullptr);
    steps->Render(s);
    this->NumberOfRenderedProps += steps->GetNumberOfRenderedProps();
    steps->SetTranslucentPass(keep[0]);
    steps->SetVolumetricPass(keep[1]);
    steps->SetOverlayPass(keep[2]);
    return;
  }
  for (vtkRenderPass* pass : over)
  {
    if (pass)
    {
      pass->Render(s);
      this->NumberOfRenderedProps += pass->GetNumberOfRenderedProps();
    }
  }
}

//------------------------------------------------------------------------------
void vtkParallelSurfaceLICPass::ReportWarnings()
{
  vtkInternals& I = *this->Internals;
  if (I.Warning != I.LastWarning && !I.Warning.empty())
  {
    std::string text = I.Warning;
    while (!text.empty() && text.back() == '\n')
    {
      text.pop_back();
    }
    vtkWarningMacro(<< text);
  }
  I.LastWarning = I.Warning;
}

const char* vtkParallelSurfaceLICPass::GetLastWarning()
{
  return this->Internals->Warning.c_str();
}

//------------------------------------------------------------------------------
void vtkParallelSurfaceLICPass::DrawPlainSurfaces(
  vtkRenderer* ren, const std::vector<std::pair<int, int>>& rows, std::ostream& plan)
{
  // A failed frame still shows the LIC surfaces, drawn by their own mappers without LIC, in the
  // rows whose LIC failed (the other rows keep their LIC).
  vtkInternals& I = *this->Internals;
  if (I.FrameActors.empty() || rows.empty() || !I.Context)
  {
    return;
  }
  int w = 0, h = 0, x0 = 0, y0 = 0;
  ren->GetTiledSizeAndOrigin(&w, &h, &x0, &y0);
  vtkOpenGLState* st = I.Context->GetState();
  vtkOpenGLState::ScopedglEnableDisable scissorSaver(st, GL_SCISSOR_TEST);
  vtkOpenGLState::ScopedglScissor scissorBoxSaver(st);
  vtkOpenGLState::ScopedglViewport viewportSaver(st);
  vtkOpenGLState::ScopedglDepthFunc depthFuncSaver(st);
  vtkOpenGLState::ScopedglDepthMask depthMaskSaver(st);
  st->vtkglViewport(x0, y0, w, h);
  st->vtkglEnable(GL_SCISSOR_TEST);
  st->vtkglEnable(GL_DEPTH_TEST);
  st->vtkglDepthFunc(GL_LEQUAL);
  st->vtkglDepthMask(GL_TRUE);
  std::ostringstream which;
  for (const auto& r : rows)
  {
    const int b = std::max(0, r.first), e = std::min(h, r.second);
    if (e <= b)
    {
      continue;
    }
    which << (which.tellp() > 0 ? ", " : "") << b << ".." << e;
    st->vtkglScissor(x0, y0 + b, w, e - b);
    for (vtkActor* actor : I.FrameActors)
    {
      actor->RenderOpaqueGeometry(ren);
    }
  }
  plan << "fallback: the LIC surfaces drawn without LIC in rows " << which.str()
       << " (the frame failed there)\n";
}

//------------------------------------------------------------------------------
// Layout of the frame broadcast from the root at the start of a parallel frame.
namespace {
enum LayoutSlot
{
  L_W = 0,
  L_H,
  L_CAM, // 16 camera values: position, focal point, view up, view angle, clipping range,
         // parallel projection, parallel scale, (2 spare)
  L_HAVE_NEXT = L_CAM + 16,
  L_SETTINGS, // psl::FrameSettings::Count values
  // then n + 1 boundaries, at L_SETTINGS + psl::FrameSettings::Count
};

// Rows of the blocks a rasteriser shades together (llvmpipe: 4x4 stamps, run as 4x2 halves).
// Stripe boundaries and buffer zones are multiples of it, so that no stripe pays for rows of its
// neighbours (about 5% of the LIC stage of a 40-row stripe otherwise, measured).
constexpr int BlockRows = 2;

// Pixel counting's weight of one pixel of a row against one covered pixel: projecting, shading,
// reading back and encoding a background pixel costs about 0.25% of the LIC of a covered one
// (llvmpipe, 800x800: ~4 ns against ~1.6 us).
constexpr double PixelCountRowCost = 0.0025;

std::map<std::string, double> ParseReport(const std::string& text, std::string& error,
  std::vector<double>* profile = nullptr, std::vector<std::string>* warnings = nullptr)
{
  std::map<std::string, double> out;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line))
  {
    const auto eq = line.find('=');
    if (eq == std::string::npos)
    {
      continue;
    }
    const std::string key = line.substr(0, eq);
    if (key == "error")
    {
      error += (error.empty() ? "" : "; ") + line.substr(eq + 1);
      continue;
    }
    if (key == "warning")
    {
      if (warnings)
      {
        warnings->push_back(line.substr(eq + 1));
      }
      continue;
    }
    if (key == "profile")
    {
      if (profile)
      {
        std::istringstream vals(line.substr(eq + 1));
        std::string v;
        while (std::getline(vals, v, ','))
        {
          profile->push_back(std::strtod(v.c_str(), nullptr));
        }
      }
      continue;
    }
    out[key] = std::strtod(line.c_str() + eq + 1, nullptr);
  }
  return out;
}
}

//------------------------------------------------------------------------------
psl::FrameSettings vtkParallelSurfaceLICPass::CurrentSettings() const
{
  psl::FrameSettings f;
#define PSL_COPY_IN(type, name) f.name = this->name;
  PSL_FRAME_SETTINGS(PSL_COPY_IN)
#undef PSL_COPY_IN
  return f;
}

//------------------------------------------------------------------------------
void vtkParallelSurfaceLICPass::ApplySettings(const psl::FrameSettings& f)
{
  // (members, not the setters: no Modified() inside a frame)
#define PSL_COPY_OUT(type, name) this->name = f.name;
  PSL_FRAME_SETTINGS(PSL_COPY_OUT)
#undef PSL_COPY_OUT
}

//------------------------------------------------------------------------------
void vtkParallelSurfaceLICPass::RenderParallel(
  const vtkRenderState* s, vtkRenderState* s2, std::ostream& plan)
{
  vtkInternals& I = *this->Internals;
  vtkMultiProcessController* ctrl = this->Controller;
  const int n = ctrl->GetNumberOfProcesses();
  const int rank = ctrl->GetLocalProcessId();
  vtkRenderer* ren = s->GetRenderer();
  vtkCamera* cam = ren->GetActiveCamera();
  int w = 0, h = 0, x0 = 0, y0 = 0;
  ren->GetTiledSizeAndOrigin(&w, &h, &x0, &y0);
  std::string error; // this rank's failure, if any

  // ---- 1. the root's camera, viewport and settings drive the frame (collective) ----
  const int L_BOUNDARIES = L_SETTINGS + psl::FrameSettings::Count;
  std::vector<double> layout(L_BOUNDARIES + n + 1, 0.0);
  if (rank == 0)
  {
    layout[L_W] = w;
    layout[L_H] = h;
    cam->GetPosition(&layout[L_CAM]);
    cam->GetFocalPoint(&layout[L_CAM + 3]);
    cam->GetViewUp(&layout[L_CAM + 6]);
    layout[L_CAM + 9] = cam->GetViewAngle();
    cam->GetClippingRange(&layout[L_CAM + 10]);
    layout[L_CAM + 12] = cam->GetParallelProjection();
    layout[L_CAM + 13] = cam->GetParallelScale();
    this->CurrentSettings().Write(&layout[L_SETTINGS]);
    const bool haveNext = this->LoadBalancing == TIME_BASED &&
                          static_cast<int>(I.NextBoundaries.size()) == n + 1 &&
                          I.NextBoundaries.back() == h;
    layout[L_HAVE_NEXT] = haveNext;
    for (int r = 0; haveNext && r <= n; ++r)
    {
      layout[L_BOUNDARIES + r] = I.NextBoundaries[r];
    }
  }
  I.SleepFrame = this->SleepsWhileWaiting();
  I.Tic(false);
  this->WaitForAllRanks();
  ctrl->Broadcast(layout.data(), static_cast<vtkIdType>(layout.size()), 0);
  I.Toc(false, "sync");
  const int W = static_cast<int>(layout[L_W]);
  const int H = static_cast<int>(layout[L_H]);
  if (rank != 0)
  {
    cam->SetPosition(&layout[L_CAM]);
    cam->SetFocalPoint(&layout[L_CAM + 3]);
    cam->SetViewUp(&layout[L_CAM + 6]);
    cam->SetViewAngle(layout[L_CAM + 9]);
    cam->SetClippingRange(&layout[L_CAM + 10]);
    cam->SetParallelProjection(layout[L_CAM + 12] != 0);
    cam->SetParallelScale(layout[L_CAM + 13]);
    psl::FrameSettings root;
    root.Read(&layout[L_SETTINGS]);
    if (root != this->CurrentSettings())
    {
      vtkWarningMacro(
        "Rank " << rank << ": LIC settings differ from the root's; using the root's.");
      this->ApplySettings(root);
    }
    if (W != w || H != h)
    {
      error = "viewport " + std::to_string(w) + "x" + std::to_string(h) +
              " differs from the root's " + std::to_string(W) + "x" + std::to_string(H);
    }
  }
  I.ParallelActive = true;
  I.ReductionsDone = 0;
  // one histogram reduction per stretch: the enhanced LIC's first pass, the LIC, the colour
  const int expectedReductions =
    (this->EnhancedLIC ? 1 : 0) +
    (this->EnhanceContrast == CONTRAST_LIC || this->EnhanceContrast == CONTRAST_LIC_AND_COLOR) +
    (this->EnhanceContrast == CONTRAST_COLOR || this->EnhanceContrast == CONTRAST_LIC_AND_COLOR);
  plan << "sort-first: on (rank " << rank << " of " << n << ", " << W << "x" << H << ")\n";

  // ---- 2. stripe boundaries ----
  std::vector<int> b;
  const int minH = std::max(1, this->MinimumStripeHeight);
  if (this->LoadBalancing == PIXEL_COUNTING)
  {
    // Replicated surfaces: the root alone renders the down-sampled count and broadcasts the
    // boundaries (the other ranks skip the count). Distributed surfaces: every rank counts its
    // own pieces and the root sums the counts (a reduction every rank joins, failed or not).
    const bool distributed = this->DistributedSurfaces;
    const int f = std::max(1, this->PixelCountFactor);
    const int cw = std::max(1, (W + f - 1) / f);
    const int ch = std::max(1, (H + f - 1) / f);
    std::vector<double> bb(n + 1, 0.0);
    std::ostringstream how;
    std::vector<double> rows(ch, 0.0);
    if (rank == 0 || distributed)
    {
      I.Tic(this->Measure());
      if (error.empty() && !this->InjectedFailure("count", error))
      {
        this->CountCoveredRows(ren, cw, ch, rows, error);
      }
      I.Toc(this->Measure(), "count");
    }
    if (distributed)
    {
      std::vector<double> sum(ch, 0.0);
      I.Tic(false);
      this->WaitForAllRanks();
      ctrl->Reduce(rows.data(), sum.data(), ch, vtkCommunicator::SUM_OP, 0);
      I.Toc(false, "sync");
      rows.swap(sum);
    }
    if (rank == 0)
    {
      double total = 0;
      for (double v : rows)
      {
        total += v;
      }
      // cost model of a row: its covered pixels (LIC) plus a small cost per pixel of width for the
      // rows a stripe projects, shades and reads back regardless of coverage
      std::vector<double> weights = psl::UpsampleRows(rows, H); // low-res pixels per row
      const double toFull = static_cast<double>(W) / cw;        // ... as full-resolution pixels
      const double perRow = total > 0 ? PixelCountRowCost * W : 0.0;
      for (double& v : weights)
      {
        v = v * toFull + perRow;
      }
      // Each rank's share of the weight: equal, corrected by what the last frames measured (the
      // root's extra work, per-pixel costs the count does not see), as pixels.
      double fullTotal = 0;
      for (double v : weights)
      {
        fullTotal += v;
      }
      // each rank's share: an equal part of the whole work (counted pixels plus the last frame's
      // fixed costs in pixels) less its own fixed cost, corrected by the integral controller
      const std::vector<double> shares = I.PixelBalancer.Shares(fullTotal, n);
      const double largest = I.PixelBalancer.LargestCorrection();
      const std::vector<int> bi = psl::BoundariesFromRowWeights(weights, shares, minH);
      I.TotalEstimatedPixels = fullTotal;
      std::copy(bi.begin(), bi.end(), bb.begin());
      how << "balance: pixel counting (" << (distributed ? "every rank its pieces, summed" : "root")
          << ": " << cw << "x" << ch << " unshaded " << I.CountPath << " render, 1/" << f
          << " per dimension, " << total << " covered; measured correction up to " << largest
          << " px a rank)\n";
    }
    else if (!distributed)
    {
      how << "count: skipped (the root counts; every rank holds the whole scene)\n";
    }
    I.Tic(false);
    this->WaitForAllRanks();
    ctrl->Broadcast(bb.data(), n + 1, 0);
    I.Toc(false, "sync");
    b.assign(n + 1, 0);
    for (int r = 0; r <= n; ++r)
    {
      b[r] = static_cast<int>(bb[r]);
    }
    if (rank != 0)
    {
      how << "balance: pixel counting (boundaries from the root)\n";
    }
    plan << how.str();
  }
  else if (this->LoadBalancing == TIME_BASED && layout[L_HAVE_NEXT] != 0)
  {
    b.resize(n + 1);
    for (int r = 0; r <= n; ++r)
    {
      b[r] = static_cast<int>(layout[L_BOUNDARIES + r]);
    }
    plan << "balance: time based (damping " << this->TimeBalanceDamping
         << ", from the last frame's stage times)\n";
  }
  else
  {
    b = psl::StaticBoundaries(H, n, minH);
    plan << "balance: "
         << (this->LoadBalancing == TIME_BASED ? "time based, first frame: static" : "static")
         << " (equal heights)\n";
  }
  // stripes start and end on the rasteriser's blocks of rows of their render targets (below)
  if (H >= 4 * n)
  {
    b = psl::AlignBoundaries(b, BlockRows);
  }
  I.LastBoundaries = b;
  const psl::RowRange own = psl::StripeRows(b, rank);
  psl::LICParams lp;
  lp.Steps = this->NumberOfSteps;
  lp.StepSize = this->StepSize;
  lp = psl::SanitizeParams(lp, 0.25);
  const double vmax = this->NormalizeVectors ? 1.0 : this->MaxVectorMagnitude;
  const int zone = psl::AlignUp(
    psl::BufferZoneRows(lp.Steps, lp.StepSize, vmax, this->BufferZoneScale), BlockRows);
  const psl::RowRange proj = psl::ProjectedRows(b, rank, zone);
  plan << "stripe: rows " << own.Begin << ".." << own.End << ", projected " << proj.Begin << ".."
       << proj.End << " (buffer zone " << zone << " rows where a neighbour exists)\n";

  // ---- 3. the root draws the other props of the whole frame (or every rank its own) ----
  if (rank == 0 || this->OtherPropsOnEveryRank)
  {
    I.Tic(this->Measure());
    this->RenderDelegate(s2, true);
    I.Toc(this->Measure(), "delegate");
    plan << (this->OtherPropsOnEveryRank
               ? "delegate: ran (this rank's other props; an image compositor merges the ranks)\n"
               : "delegate: ran (root: the other props of the whole frame)\n");
  }
  else
  {
    plan << "delegate: skipped (non-root rank: the root draws the other props)\n";
  }

  // ---- 3b. bricked vector field: project this rank's bricks, exchange, depth-composite ----
  // (the root's BrickedVectorField decides on every rank; ExchangeBrickPieces is collective and
  // returns false on every rank when no rank holds a brick)
  bool bricked = false;
  bool errorEverywhere = false; // a failure in the exchange leaves pieces missing in any stripe
  if (this->BrickedVectorField || this->DistributedSurfaces)
  {
    const bool before = error.empty();
    bricked = this->ExchangeBrickPieces(ren, b, zone, W, H, proj.Begin, proj.End, error, plan);
    errorEverywhere = before && !error.empty();
  }
  else
  {
    plan << "bricking: skipped (BrickedVectorField and DistributedSurfaces off)\n";
  }

  // ---- 4. LIC of this rank's stripe ----
  bool ran = false;
  if (!error.empty())
  {
    plan << "projection: skipped (" << error << ")\nlic: skipped\nshade: skipped\n";
  }
  else if (own.Empty())
  {
    plan << "projection: skipped (empty stripe)\nlic: skipped (empty stripe)\nshade: skipped "
            "(empty stripe)\n";
  }
  else
  {
    try
    {
      if (this->InjectedFailure("exception", error))
      {
        throw std::runtime_error(error);
      }
      I.Field.Mode = bricked ? FieldMode::FromField : FieldMode::Project;
      ran = this->RenderLICStages(
        ren, own.Begin, own.End, proj.Begin, proj.End, rank != 0, plan, error);
      I.Field.Mode = FieldMode::Project;
    }
    catch (const std::exception& e)
    {
      error = std::string("exception: ") + e.what();
      ran = false;
      I.Field.Mode = FieldMode::Project;
    }
  }
  while (I.ReductionsDone < expectedReductions)
  {
    // collectives this rank did not reach (failure or empty stripe): join them with no data
    std::vector<unsigned long long> none(psl::ContrastHistogram::Bins, 0);
    this->CallReduceHistogram(none.data(), static_cast<int>(none.size()));
  }

  // ---- 5. read back the shaded stripe (non-root) ----
  std::vector<unsigned char>& rgba = I.Scratch.StripeRGBA;
  std::vector<float>& depth = I.Scratch.StripeDepth;
  rgba.clear();
  depth.clear();
  if (rank != 0 && ran && error.empty() && !this->InjectedFailure("readback", error))
  {
    I.Tic(this->Measure());
    const int rows = own.End - own.Begin;
    rgba.resize(static_cast<std::size_t>(4) * W * rows);
    depth.resize(static_cast<std::size_t>(W) * rows);
    vtkOpenGLState* st = I.Context->GetState();
    st->PushReadFramebufferBinding();
    I.ShadeFBO->Bind(GL_READ_FRAMEBUFFER);
    vtkOpenGLFramebufferObject* fbo = I.ShadeFBO;
    I.ReadRows(W, own.Begin - proj.Begin, rows,
      { { [fbo]() { fbo->ActivateReadBuffer(0); }, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data() },
        { []() {}, GL_DEPTH_COMPONENT, GL_FLOAT, depth.data() } });
    st->PopReadFramebufferBinding();
    I.Toc(this->Measure(), "readback");
    plan << "readback: ran (" << W << "x" << rows << " RGBA8 + depth)\n";
  }
  else if (rank == 0)
  {
    plan << "readback: skipped (root: its stripe is already in the framebuffer)\n";
  }
  else
  {
    plan << "readback: skipped (" << (error.empty() ? "nothing rendered" : error) << ")\n";
  }

  // ---- 6. send stripes to the root (collective), with this rank's report ----
  std::ostringstream rep;
  rep.precision(9);
  rep << "rank=" << rank << "\nown.begin=" << own.Begin << "\nown.end=" << own.End
      << "\nproj.begin=" << proj.Begin << "\nproj.end=" << proj.End << "\n";
  for (const auto& kv : I.CpuTimes)
  {
    rep << "cpu." << kv.first << "=" << kv.second << "\n";
  }
  for (const auto& kv : I.Times)
  {
    rep << "wall." << kv.first << "=" << kv.second << "\n";
  }
  if (this->LoadBalancing == TIME_BASED && ran &&
      static_cast<int>(I.RowCoverage.size()) == own.End - own.Begin && !I.RowCoverage.empty() &&
      I.RowCoverage[0] >= 0)
  {
    rep << "profile=";
    for (std::size_t k = 0; k < I.RowCoverage.size(); ++k)
    {
      rep << (k ? "," : "") << I.RowCoverage[k];
    }
    rep << "\n";
  }
  {
    // memory: the vector field this rank holds (3D textures and host arrays) and its peak RSS
    double volumeBytes = 0, textureBytes = 0;
    for (vtkImageData* v :
      (this->BrickedVectorField
          ? this->LocalBricks()
          : std::vector<vtkImageData*>(this->VectorVolume ? 1 : 0, this->VectorVolume)))
    {
      int dims[3];
      v->GetDimensions(dims);
      volumeBytes += 12.0 * dims[0] * dims[1] * dims[2];
    }
    textureBytes = I.Surfaces->GetVolumeTextureBytes();
    rusage ru;
    getrusage(RUSAGE_SELF, &ru);
    rep << "brick.bytes=" << (bricked ? I.BrickBytesSent : 0.0)
        << "\nvolume.texture.bytes=" << textureBytes << "\nvolume.host.bytes=" << volumeBytes
        << "\nrss.peak.bytes=" << 1024.0 * static_cast<double>(ru.ru_maxrss) << "\n";
  }
  if (!error.empty())
  {
    rep << "error=" << error << "\nerror.everywhere=" << (errorEverywhere ? 1 : 0) << "\n";
  }
  {
    std::istringstream warnings(I.FrameWarnings);
    std::string line;
    while (std::getline(warnings, line))
    {
      rep << "warning=" << line << "\n";
    }
    rep << "lic.props=" << I.FrameActors.size() << "\nlic.empty=" << I.EmptyLICProps << "\n";
  }
  I.Compositer->SetController(ctrl);
  const bool send = rank != 0 && !rgba.empty();
  I.Tic(false);
  this->WaitForAllRanks();
  const bool gathered = I.Compositer->GatherStripes(W, H, send ? own.Begin : 0, send ? own.End : 0,
    send ? rgba.data() : nullptr, send ? depth.data() : nullptr, rep.str());
  I.Toc(false, "gather");
  if (rank != 0)
  {
    I.Times["encode"] = I.Compositer->GetLastEncodeTime();
    I.CpuTimes["encode"] = I.Compositer->GetLastEncodeCPUTime();
    plan << "send: " << (n > 1 ? "ran" : "skipped") << " (" << I.Compositer->GetLastBytesSent()
         << " bytes, raw " << I.Compositer->GetLastRawBytes() << ", "
         << (I.Compositer->GetCompressStripes() ? "compressed" : "uncompressed") << ")\n";
  }

  // ---- 7. root: composite the stripes, collect the statistics, plan the next frame ----
  std::string status;
  std::string notes;           // every rank's warnings
  std::vector<int> failedRows; // row ranges (begin, end) whose LIC failed
  bool allRowsFailed = false;  // ... or every row (a piece or a stripe lost on the way)
  if (rank == 0)
  {
    I.Tic(this->Measure());
    bool drawn = false;
    try
    {
      std::string injected;
      if (this->InjectedFailure("composite", injected))
      {
        throw std::runtime_error(injected);
      }
      drawn = this->DrawAssembled(ren, W, H);
    }
    catch (const std::exception& e)
    {
      // reported to every rank with the frame's status below, never thrown past a collective
      status += std::string("rank 0: composite failed: ") + e.what() + "\n";
      allRowsFailed = true;
    }
    I.Toc(this->Measure(), "composite");
    plan << "composite: " << (drawn ? "ran" : "skipped (no covered pixel from other ranks)")
         << " (rows " << I.Compositer->GetAssembledRowBegin() << ".."
         << I.Compositer->GetAssembledRowEnd() << ")\n";
    I.RankStats.assign(n, std::map<std::string, double>());
    std::vector<double> times(n, 0.0);
    std::vector<std::vector<double>> profiles(n);
    if (!error.empty())
    {
      status += "rank 0: " + error + "\n";
      failedRows.insert(failedRows.end(), { own.Begin, own.End });
      allRowsFailed = allRowsFailed || errorEverywhere;
    }
    for (int r = 0; r < n; ++r)
    {
      std::string rankError;
      profiles[r].clear();
      std::vector<std::string> warnings;
      I.RankStats[r] = ParseReport(I.Compositer->GetReport(r), rankError, &profiles[r], &warnings);
      for (const std::string& wline : warnings)
      {
        notes += "rank " + std::to_string(r) + ": " + wline + "\n";
      }
      I.RankStats[r]["bytes"] = I.Compositer->GetBytesReceivedFrom(r);
      // what the stripe would take raw (RGBA8 + float depth of every owned pixel)
      I.RankStats[r]["raw"] =
        r == 0 ? 0.0 : 8.0 * W * (I.RankStats[r]["own.end"] - I.RankStats[r]["own.begin"]);
      if (r > 0 && !rankError.empty())
      {
        status += "rank " + std::to_string(r) + ": " + rankError + "\n";
        const psl::RowRange rr = psl::StripeRows(b, r);
        failedRows.insert(failedRows.end(), { rr.Begin, rr.End });
        // (a failed exchange: its pieces are missing from every stripe they reach)
        allRowsFailed = allRowsFailed || I.RankStats[r]["error.everywhere"] > 0;
      }
    }
    I.RankStats[0]["cpu.composite"] = I.CpuTimes["composite"];
    I.RankStats[0]["wall.composite"] = I.Times["composite"];
    I.RankStats[0]["cpu.decode"] = I.Compositer->GetLastDecodeCPUTime();
    I.RankStats[0]["wall.decode"] = I.Compositer->GetLastDecodeTime();
    for (int r = 0; r < n; ++r)
    {
      // a rank's own work before the gather (the root's includes the other props), so that
      // time-based balancing equalises the critical path up to the assembly
      auto& st = I.RankStats[r];
      for (const char* stage : { "count", "delegate", "noise", "brick", "projection", "lic",
             "shade", "readback", "encode" })
      {
        times[r] += st[std::string("cpu.") + stage];
      }
      st["work"] = times[r];
    }
    if (!gathered)
    {
      status += I.Compositer->GetErrors();
      allRowsFailed = true; // a stripe that could not be received or decoded
    }
    if (allRowsFailed)
    {
      failedRows = { 0, H };
    }
    // the balancer's own cost: the model update below ("cpu.balance" / "wall.balance" of the root)
    const double balanceWall0 = psl::WallSeconds(), balanceCpu0 = psl::CpuSeconds();
    // what a rank pays wherever its stripe is: its bricks' projection and pieces (bricked), the
    // root's pixel count and other props; both balancing modes hand these rows elsewhere
    std::vector<double> fixed(n, 0.0);
    for (int r = 0; r < n; ++r)
    {
      auto& st = I.RankStats[r];
      fixed[r] = st["cpu.brick.project"] + st["cpu.brick.pack"] +
                 (r == 0 ? st["cpu.count"] + st["cpu.delegate"] : 0.0);
    }
    if (this->LoadBalancing == PIXEL_COUNTING && n > 1)
    {
      // the LIC work the count predicted against what each rank measured (psl_pixel_balancer.h)
      double lic = 0;
      for (int r = 0; r < n; ++r)
      {
        lic += I.RankStats[r]["cpu.lic"];
      }
      I.PixelBalancer.Update(times, fixed, lic, I.TotalEstimatedPixels);
    }
    if (this->LoadBalancing == TIME_BASED)
    {
      // each stripe's time spread over its rows by its measured covered pixels (plus the small
      // per-row cost of a background row), so that the learned cost has the image's resolution
      for (auto& prof : profiles)
      {
        for (double& v : prof)
        {
          v += PixelCountRowCost * W;
        }
      }
      I.NextBoundaries = I.TimeBalance.UpdateWithFixedCosts(
        b, times, profiles, fixed, this->TimeBalanceDamping, minH);
    }
    else
    {
      I.NextBoundaries.clear();
    }
    I.RankStats[0]["cpu.balance"] = psl::CpuSeconds() - balanceCpu0;
    I.RankStats[0]["wall.balance"] = psl::WallSeconds() - balanceWall0;
  }

  // ---- 8. every rank learns whether the frame failed anywhere, and its warnings (collective) ----
  // (the status in the first half of the message, the warnings in the second)
  const std::size_t half = 2048;
  std::vector<char> msg(2 * half, 0);
  if (rank == 0)
  {
    double props = 0, empty = 0;
    for (int r = 0; r < n; ++r)
    {
      props += I.RankStats[r]["lic.props"];
      empty += I.RankStats[r]["lic.empty"];
    }
    if (props == 0 && empty > 0 && notes.empty())
    {
      notes = "Surface LIC: every LIC surface is empty on every rank (nothing to draw with LIC).\n";
    }
    std::copy_n(status.begin(), std::min<std::size_t>(status.size(), half - 1), msg.begin());
    std::copy_n(notes.begin(), std::min<std::size_t>(notes.size(), half - 1), msg.begin() + half);
  }
  this->WaitForAllRanks();
  ctrl->Broadcast(msg.data(), static_cast<vtkIdType>(msg.size()), 0);
  I.Warning = msg.data() + half;
  I.Error = msg.data();
  while (!I.Error.empty() && I.Error.back() == '\n')
  {
    I.Error.pop_back();
  }
  if (!I.Error.empty())
  {
    // the rows whose LIC failed (only on failed frames: every rank knows from the status), drawn
    // without LIC by the root, and by every rank where every rank draws its own props
    // (the root's list has one range per failed rank at most)
    int count = static_cast<int>(failedRows.size());
    ctrl->Broadcast(&count, 1, 0);
    failedRows.resize(std::max(0, std::min(count, 2 * n)));
    if (!failedRows.empty())
    {
      ctrl->Broadcast(failedRows.data(), static_cast<vtkIdType>(failedRows.size()), 0);
    }
    if (rank == 0 || this->OtherPropsOnEveryRank)
    {
      std::vector<std::pair<int, int>> rows;
      for (std::size_t k = 0; k + 1 < failedRows.size(); k += 2)
      {
        rows.emplace_back(failedRows[k], failedRows[k + 1]);
      }
      this->DrawPlainSurfaces(ren, rows, plan);
    }
    plan << "frame: failed on some rank(s): " << I.Error << "\n";
    if (I.Error != I.LastReportedError)
    {
      vtkErrorMacro("Parallel surface LIC frame failed (reported on every rank):\n" << I.Error);
    }
  }
  if (rank == 0 || this->OtherPropsOnEveryRank)
  {
    this->RenderDelegate(s2, false);
  }
  I.LastReportedError = I.Error;
  I.ParallelActive = false;
}

//------------------------------------------------------------------------------
bool vtkParallelSurfaceLICPass::ExchangeBrickPieces(vtkRenderer* ren, const std::vector<int>& b,
  int zone, int W, int H, int pb, int pe, std::string& error, std::ostream& plan)
{
  // Every rank reaches every collective below, whatever fails locally.
  vtkInternals& I = *this->Internals;
  vtkMultiProcessController* ctrl = this->Controller;
  const int n = ctrl->GetNumberOfProcesses();
  const int rank = ctrl->GetLocalProcessId();
  auto* comm = vtkMPICommunicator::SafeDownCast(ctrl->GetCommunicator());

  // Distributed surfaces: each rank projects its own pieces of the LIC surfaces, all of them
  // (with the whole vector volume, or point vectors), and the pieces are composited as below.
  const bool distributed = this->DistributedSurfaces;
  if (distributed && this->BrickedVectorField && rank == 0)
  {
    vtkWarningMacro(
      "BrickedVectorField is ignored with DistributedSurfaces (a rank's surface "
      "pieces need not lie inside one brick); every rank uses its whole VectorVolume.");
  }
  I.Field.ClipToBricks = !distributed;

  // (1) every rank's bricks (extent, origin, spacing) to everyone; all validate the same list
  const std::vector<vtkImageData*> mine =
    distributed ? std::vector<vtkImageData*>() : this->LocalBricks();
  const int per = 12;
  std::vector<double> desc(per * mine.size());
  for (std::size_t k = 0; k < mine.size(); ++k)
  {
    int ext[6];
    mine[k]->GetExtent(ext);
    const double* o = mine[k]->GetOrigin();
    const double* sp = mine[k]->GetSpacing();
    for (int a = 0; a < 6; ++a)
    {
      desc[per * k + a] = ext[a];
    }
    for (int a = 0; a < 3; ++a)
    {
      desc[per * k + 6 + a] = o[a];
      desc[per * k + 9 + a] = sp[a];
    }
  }
  vtkIdType myLen = static_cast<vtkIdType>(desc.size());
  std::vector<vtkIdType> lens(n, 0), offs(n, 0);
  ctrl->AllGather(&myLen, lens.data(), 1);
  vtkIdType total = 0;
  for (int r = 0; r < n; ++r)
  {
    offs[r] = total;
    total += lens[r];
  }
  std::vector<double> all(static_cast<std::size_t>(std::max<vtkIdType>(total, 1)));
  double dummy = 0;
  ctrl->AllGatherV(
    desc.empty() ? &dummy : desc.data(), all.data(), myLen, lens.data(), offs.data());
  std::vector<psl::BrickGrid> grids;
  std::size_t firstMine = 0;
  for (int r = 0; r < n; ++r)
  {
    if (r == rank)
    {
      firstMine = grids.size();
    }
    for (vtkIdType k = 0; k < lens[r] / per; ++k)
    {
      const double* d = all.data() + offs[r] + per * k;
      psl::BrickGrid g;
      g.Rank = r;
      for (int a = 0; a < 3; ++a)
      {
        g.E.Lo[a] = static_cast<int>(d[2 * a]);
        g.E.Hi[a] = static_cast<int>(d[2 * a + 1]);
        g.Origin[a] = d[6 + a];
        g.Spacing[a] = d[9 + a];
      }
      grids.push_back(g);
    }
  }
  if (grids.empty() && !distributed)
  {
    plan << "bricking: skipped (no rank holds a vector volume brick)\n";
    return false;
  }
  std::vector<psl::Extent> global;
  psl::Extent whole;
  std::string verr;
  if (!distributed && !psl::ValidateBricks(grids, global, whole, verr))
  {
    // the same message on every rank (they validated the same list)
    if (error.empty())
    {
      error = verr;
    }
    if (rank == 0)
    {
      vtkErrorMacro(<< verr);
    }
    plan << "bricking: failed (" << verr << ")\n";
    return true;
  }
  for (std::size_t k = 0; k < mine.size(); ++k)
  {
    vtkPSLSurfaceGeometry::Volume& vt = I.Surfaces->GetVolume(k);
    const psl::Extent& e = global[firstMine + k];
    for (int a = 0; a < 3; ++a)
    {
      vt.Last[a] = e.Hi[a] == whole.Hi[a];
    }
    psl::ExtentBounds(grids[firstMine + k].E, mine[k]->GetOrigin(), mine[k]->GetSpacing(), vt.Own);
  }

  // (2) the rows this rank's bricks can reach on screen: the rows of the LIC surfaces' chunks
  // inside each brick (each chunk's world box clipped to the brick), much tighter than the
  // bricks' own boxes
  vtkNew<vtkMatrix4x4> wcdc;
  WorldToDevice(ren, wcdc);
  psl::RowRange reach;
  if (error.empty() && (!mine.empty() || distributed))
  {
    reach.Begin = H;
    reach.End = 0;
    const bool volumeMode = this->UsesVectorVolume();
    const double everywhere[6] = { -1e300, 1e300, -1e300, 1e300, -1e300, 1e300 };
    for (vtkActor* actor : I.FrameActors)
    {
      vtkPSLSurfaceGeometry::Surface& g =
        I.Surfaces->Build(actor, volumeMode, this->VectorArrayName);
      const double* m = actor->GetMatrix()->GetData();
      for (std::size_t v = 0; v < (distributed ? 1 : mine.size()); ++v)
      {
        for (std::size_t k = 0; k < g.ChunkBounds.size(); ++k)
        {
          double box[6];
          if (!g.ChunkWorldBox(k, m, distributed ? everywhere : I.Surfaces->GetVolume(v).Own, box))
          {
            continue;
          }
          const psl::RowRange r = psl::RowsOfBox(box, wcdc->GetData(), H);
          if (!r.Empty())
          {
            reach.Begin = std::min(reach.Begin, r.Begin);
            reach.End = std::max(reach.End, r.End);
          }
        }
      }
    }
    if (reach.End <= reach.Begin)
    {
      reach = psl::RowRange();
    }
  }
  // the whole exchange is the "brick" stage (the stages run inside it are not counted again)
  if (this->Measure())
  {
    glFinish();
  }
  const double brickWall0 = psl::WallSeconds(), brickCpu0 = psl::CpuSeconds();
  const auto savedTimes = I.Times;
  const auto savedCpuTimes = I.CpuTimes;
  bool projected = false;
  std::string perr;
  if (!reach.Empty())
  {
    I.Field.Mode = FieldMode::ProjectOnly;
    std::ostringstream sub;
    try
    {
      projected = this->RenderLICStages(
        ren, reach.Begin, reach.End, reach.Begin, reach.End, false, sub, perr);
    }
    catch (const std::exception& ex)
    {
      perr = std::string("exception: ") + ex.what();
    }
    I.Field.Mode = FieldMode::Project;
    if (!perr.empty() && error.empty())
    {
      error = perr;
    }
  }
  const double brickCpu1 = psl::CpuSeconds();

  // (3) one piece for every stripe the brick reaches: its projected rows, covered pixels only
  auto& sb = I.Scratch;
  std::vector<std::vector<std::uint8_t>>& out = sb.PiecesOut;
  out.resize(n);
  for (auto& o : out)
  {
    o.clear();
  }
  for (int t = 0; t < n && projected; ++t)
  {
    const psl::RowRange pt = psl::ProjectedRows(b, t, zone);
    int r0 = std::max(pt.Begin, reach.Begin), r1 = std::min(pt.End, reach.End);
    if (r1 <= r0)
    {
      continue;
    }
    // only the rows with covered pixels travel
    const std::size_t off = static_cast<std::size_t>(W) * (r0 - reach.Begin);
    int first = 0, tileRows = 0;
    if (!psl::PackCoveredRows(I.Field.Depth.data() + off, W, r1 - r0,
          { { I.Field.Vectors.data() + 2 * off, 8 }, { I.Field.Colors.data() + 4 * off, 4 },
            { I.Field.Depth.data() + off, 4 } },
          sb.Values, sb.Mask, first, tileRows))
    {
      continue;
    }
    r0 += first;
    r1 = r0 + tileRows;
    std::vector<float>& values = sb.Values;
    std::vector<std::uint8_t>& mask = sb.Mask;
    psl::TileHeader th;
    th.Y0 = r0;
    th.Width = W;
    th.Height = r1 - r0;
    th.Channels = 4;
    std::string err;
    if (!psl::EncodeTile(
          th, values.data(), mask.data(), out[t], err, psl::TileEncodeOptions(), &sb.Codec))
    {
      out[t].clear();
      error = "brick piece encoding failed: " + err;
    }
  }

  // (4) sizes to everyone, then the pieces point to point (waiting is not the brick's work)
  const double waitWall0 = psl::WallSeconds(), waitCpu0 = psl::CpuSeconds();
  const double packCpu = waitCpu0 - brickCpu1;
  std::vector<vtkIdType> sizes(n), matrix(static_cast<std::size_t>(n) * n);
  for (int t = 0; t < n; ++t)
  {
    sizes[t] = static_cast<vtkIdType>(out[t].size());
  }
  ctrl->AllGather(sizes.data(), matrix.data(), n);
  std::vector<std::vector<std::uint8_t>>& in = sb.PiecesIn;
  in.resize(n);
  for (auto& i : in)
  {
    i.clear();
  }
  std::vector<vtkMPICommunicator::Request> reqs;
  reqs.reserve(2 * n);
  const int tag = 0x50534c50; // "PSLP"
  double bytesSent = 0;
  for (int s = 0; s < n && comm; ++s)
  {
    const vtkIdType len = matrix[static_cast<std::size_t>(s) * n + rank];
    if (s != rank && len > 0)
    {
      in[s].resize(static_cast<std::size_t>(len));
      reqs.emplace_back();
      comm->NoBlockReceive(
        reinterpret_cast<char*>(in[s].data()), static_cast<int>(len), s, tag, reqs.back());
    }
  }
  for (int t = 0; t < n && comm; ++t)
  {
    if (t != rank && !out[t].empty())
    {
      reqs.emplace_back();
      comm->NoBlockSend(reinterpret_cast<const char*>(out[t].data()),
        static_cast<int>(out[t].size()), t, tag, reqs.back());
      bytesSent += static_cast<double>(out[t].size());
    }
  }
  WaitAllSleeping(reqs);
  const double waitWall = psl::WallSeconds() - waitWall0, waitCpu = psl::CpuSeconds() - waitCpu0;
  in[rank].swap(out[rank]);

  // (5) depth-composite the pieces into this stripe's projected field
  const int fh = pe - pb;
  const std::size_t px = static_cast<std::size_t>(W) * std::max(fh, 0);
  std::vector<float>& payload = sb.Payload;
  std::vector<float>& depth = sb.Depth;
  std::vector<int>& from = sb.From;
  payload.assign(3 * px, 0.0f);
  depth.assign(px, 1.0f);
  from.assign(px, -1);
  std::size_t pieces = 0, taken = 0;
  for (int s = 0; s < n; ++s)
  {
    if (in[s].empty())
    {
      continue;
    }
    psl::TileHeader th;
    std::vector<float>& values = sb.Values;
    std::vector<std::uint8_t>& mask = sb.Mask;
    std::string err;
    if (!psl::DecodeTile(
          in[s].data(), in[s].size(), th, values, mask, err, 1.0f, psl::TileLimits(), &sb.Codec) ||
        th.Channels != 4 || th.Width != W || th.Y0 < pb || th.Y0 + th.Height > pe)
    {
      error += (error.empty() ? "" : "; ") + std::string("piece from rank ") + std::to_string(s) +
               " rejected" + (err.empty() ? "" : ": " + err);
      continue;
    }
    const std::size_t tpx = static_cast<std::size_t>(W) * th.Height;
    std::vector<float>& pd = sb.PieceDepth;
    std::vector<float>& pp = sb.PiecePayload;
    pd.resize(tpx);
    pp.resize(3 * tpx);
    for (std::size_t i = 0; i < tpx; ++i)
    {
      pd[i] = mask[i] ? values[4 * i + 3] : 1.0f;
      std::memcpy(&pp[3 * i], &values[4 * i], 3 * sizeof(float));
    }
    const std::size_t o = static_cast<std::size_t>(W) * (th.Y0 - pb);
    taken += psl::DepthComposite(
      depth.data() + o, payload.data() + 3 * o, from.data() + o, tpx, pd.data(), pp.data(), 3, s);
    ++pieces;
  }
  I.Field.Vectors.resize(2 * px);
  I.Field.Colors.resize(4 * px);
  I.Field.Depth.assign(depth.begin(), depth.end()); // a copy: both keep their capacity
  for (std::size_t i = 0; i < px; ++i)
  {
    I.Field.Vectors[2 * i] = payload[3 * i];
    I.Field.Vectors[2 * i + 1] = payload[3 * i + 1];
    std::memcpy(&I.Field.Colors[4 * i], &payload[3 * i + 2], 4);
  }
  I.BrickBytesSent = bytesSent;
  I.Times = savedTimes;
  I.CpuTimes = savedCpuTimes;
  I.Times["brick"] += psl::WallSeconds() - brickWall0 - waitWall;
  const double brickCpu = psl::CpuSeconds() - brickCpu0 - waitCpu;
  I.CpuTimes["brick"] += brickCpu;
  // its parts: projection and readback, packing of the pieces, unpacking and compositing
  I.CpuTimes["brick.project"] += brickCpu1 - brickCpu0;
  I.CpuTimes["brick.pack"] += packCpu;
  I.CpuTimes["brick.composite"] += brickCpu - (brickCpu1 - brickCpu0) - packCpu;
  I.Times["sync"] += waitWall;
  I.CpuTimes["sync"] += waitCpu;
  if (distributed)
  {
    plan << "bricking: ran (distributed surfaces: this rank's pieces";
  }
  else
  {
    plan << "bricking: ran (" << mine.size() << " of " << grids.size() << " brick(s) here, whole "
         << whole.Lo[0] << ".." << whole.Hi[0] << " x " << whole.Lo[1] << ".." << whole.Hi[1]
         << " x " << whole.Lo[2] << ".." << whole.Hi[2];
  }
  plan << ", projected rows " << reach.Begin << ".." << reach.End << ", " << pieces
       << " piece(s) composited into rows " << pb << ".." << pe << ", " << taken
       << " pixels taken, " << bytesSent << " bytes sent)\n";
  return true;
}

//------------------------------------------------------------------------------
bool vtkParallelSurfaceLICPass::CountCoveredRows(
  vtkRenderer* ren, int cw, int ch, std::vector<double>& rows, std::string& error)
{
  vtkInternals& I = *this->Internals;
  {
    // small surfaces: rasterise the coverage on the CPU (cheaper than GL's set-up with llvmpipe)
    const bool volumeMode = this->UsesVectorVolume();
    std::size_t triangles = 0;
    bool host = true;
    for (vtkActor* actor : I.FrameActors)
    {
      vtkPSLSurfaceGeometry::Surface& g =
        I.Surfaces->Build(actor, volumeMode, this->VectorArrayName);
      triangles += g.IndexCount / 3;
      host = host && (g.IndexCount == 0 || !g.HostTriangles.empty());
    }
    if (host && triangles <= vtkPSLSurfaceGeometry::CpuCountMaxTriangles)
    {
      vtkNew<vtkMatrix4x4> wcdc, mcdc;
      WorldToDevice(ren, wcdc);
      std::vector<unsigned char> cov(static_cast<std::size_t>(cw) * ch, 0);
      for (vtkActor* actor : I.FrameActors)
      {
        vtkPSLSurfaceGeometry::Surface& g = *I.Surfaces->Find(actor);
        vtkMatrix4x4::Multiply4x4(wcdc, actor->GetMatrix(), mcdc);
        psl::RasteriseCoverage(g.HostPoints, g.HostTriangles, mcdc->GetData(), cw, ch, cov);
      }
      rows.assign(ch, 0.0);
      for (int y = 0; y < ch; ++y)
      {
        for (int x = 0; x < cw; ++x)
        {
          rows[y] += cov[static_cast<std::size_t>(y) * cw + x];
        }
      }
      I.CountPath = "CPU";
      return true;
    }
  }
  I.CountPath = "GL";
  vtkOpenGLRenderWindow* renWin = I.Context;
  vtkOpenGLState* st = renWin->GetState();
  if (!I.AllocateCountTarget(cw, ch))
  {
    error = "could not allocate the pixel-count target";
    return false;
  }
  vtkShaderProgram* prog =
    renWin->GetShaderCache()->ReadyShaderProgram(psl_count_vs, psl_count_fs, "");
  if (!prog)
  {
    error = "the pixel-count shader did not compile";
    return false;
  }
  vtkNew<vtkMatrix4x4> wcdc;
  WorldToDevice(ren, wcdc);
  SavedGLState savedState(st);
  st->PushFramebufferBindings();
  I.CountFBO->Bind();
  I.CountFBO->ActivateDrawBuffers(1);
  st->vtkglViewport(0, 0, cw, ch);
  st->vtkglDisable(GL_SCISSOR_TEST);
  st->vtkglDisable(GL_BLEND);
  st->vtkglDisable(GL_CULL_FACE);
  st->vtkglDisable(GL_DEPTH_TEST); // coverage only: no depth test, no depth writes
  st->vtkglDepthMask(GL_FALSE);
  st->vtkglClearColor(0, 0, 0, 0);
  st->vtkglClear(GL_COLOR_BUFFER_BIT);
  if (!I.VAO)
  {
    glGenVertexArrays(1, &I.VAO);
  }
  glBindVertexArray(I.VAO);
  const GLint locP = glGetAttribLocation(prog->GetHandle(), "vertexMC");
  const bool volumeMode = this->UsesVectorVolume();
  for (vtkActor* actor : I.FrameActors)
  {
    vtkPSLSurfaceGeometry::Surface& g = I.Surfaces->Build(actor, volumeMode, this->VectorArrayName);
    if (g.IndexCount == 0 || locP < 0)
    {
      continue;
    }
    vtkNew<vtkMatrix4x4> mcdc;
    vtkMatrix4x4::Multiply4x4(wcdc, actor->GetMatrix(), mcdc);
    float m[16];
    ToGL(mcdc, m);
    prog->SetUniformMatrix4x4("MCDC", m);
    g.Points->Bind();
    glEnableVertexAttribArray(locP);
    glVertexAttribPointer(locP, 3, GL_FLOAT, GL_FALSE, 0, nullptr);
    g.Indices->Bind();
    glDrawElements(GL_TRIANGLES, g.IndexCount, GL_UNSIGNED_INT, nullptr);
  }
  glBindVertexArray(0);
  glBindBuffer(GL_ARRAY_BUFFER, 0);
  std::vector<unsigned char> d(static_cast<std::size_t>(cw) * ch);
  st->PushReadFramebufferBinding();
  I.CountFBO->Bind(GL_READ_FRAMEBUFFER);
  I.CountFBO->ActivateReadBuffer(0);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, cw, ch, GL_RED, GL_UNSIGNED_BYTE, d.data());
  st->PopReadFramebufferBinding();
  st->PopFramebufferBindings();
  rows.assign(ch, 0.0);
  for (int y = 0; y < ch; ++y)
  {
    for (int x = 0; x < cw; ++x)
    {
      rows[y] += d[static_cast<std::size_t>(y) * cw + x] ? 1.0 : 0.0;
    }
  }
  return true;
}

//------------------------------------------------------------------------------
bool vtkParallelSurfaceLICPass::DrawAssembled(vtkRenderer* ren, int W, int H)
{
  vtkInternals& I = *this->Internals;
  const int rb = I.Compositer->GetAssembledRowBegin();
  const int re = I.Compositer->GetAssembledRowEnd();
  int w = 0, h = 0, x0 = 0, y0 = 0;
  ren->GetTiledSizeAndOrigin(&w, &h, &x0, &y0);
  if (re <= rb || w != W || h != H)
  {
    return false;
  }
  const int rows = re - rb;
  vtkOpenGLState* st = I.Context->GetState();
  auto setup = [&](vtkTextureObject* t) {
    t->SetContext(I.Context);
    t->SetWrapS(vtkTextureObject::ClampToEdge);
    t->SetWrapT(vtkTextureObject::ClampToEdge);
    t->SetMinificationFilter(vtkTextureObject::Nearest);
    t->SetMagnificationFilter(vtkTextureObject::Nearest);
  };
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  bool ok = true;
  if (I.AssembledSize[0] != W || I.AssembledSize[1] != H)
  {
    // full-size textures, allocated once per viewport size; each frame fills the rows it needs
    setup(I.AssembledColorTex);
    setup(I.AssembledDepthTex);
    ok = I.AssembledColorTex->Allocate2D(W, H, 4, VTK_UNSIGNED_CHAR) &&
         I.AssembledDepthTex->Allocate2D(W, H, 1, VTK_FLOAT);
    I.AssembledSize[0] = ok ? W : 0;
    I.AssembledSize[1] = ok ? H : 0;
  }
  // upload only the covered box: rows [rb, re), columns [cb, ce), into the textures' corner
  const int cb = I.Compositer->GetAssembledColumnBegin();
  const int ce = std::max(cb, I.Compositer->GetAssembledColumnEnd());
  const int cols = ce - cb;
  const std::size_t o = static_cast<std::size_t>(rb) * W + cb;
  if (ok && cols > 0)
  {
    glPixelStorei(GL_UNPACK_ROW_LENGTH, W);
    I.AssembledColorTex->Bind();
    glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, cols, rows, GL_RGBA, GL_UNSIGNED_BYTE,
      I.Compositer->GetAssembledRGBA().data() + 4 * o);
    I.AssembledDepthTex->Bind();
    glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, cols, rows, GL_RED, GL_FLOAT,
      I.Compositer->GetAssembledDepth().data() + o);
    glBindTexture(GL_TEXTURE_2D, 0);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
  }
  vtkOpenGLQuadHelper* q = ok ? I.Quad("composite", psl_composite_fs) : nullptr;
  if (!q || cols <= 0)
  {
    return false;
  }
  SavedGLState savedState(st);
  st->vtkglViewport(x0 + cb, y0 + rb, cols, rows);
  st->vtkglScissor(x0 + cb, y0 + rb, cols, rows);
  st->vtkglEnable(GL_SCISSOR_TEST);
  st->vtkglDisable(GL_BLEND);
  st->vtkglEnable(GL_DEPTH_TEST);
  st->vtkglDepthFunc(GL_LEQUAL);
  st->vtkglDepthMask(GL_TRUE);
  I.AssembledColorTex->Activate();
  I.AssembledDepthTex->Activate();
  const float offset[2] = { static_cast<float>(-(x0 + cb)), static_cast<float>(-(y0 + rb)) };
  q->Program->SetUniformi("colorTex", I.AssembledColorTex->GetTextureUnit());
  q->Program->SetUniformi("depthTex", I.AssembledDepthTex->GetTextureUnit());
  q->Program->SetUniform2f("fragOffset", offset);
  q->Program->SetUniformf("quadDepth", 0.0f);
  // in bands of rows, each scissored to the covered columns of its rows: the box's uncovered
  // corners are not shaded (one quad per row would cost more in triangle set-up than it saves)
  const std::vector<int>& spans = I.Compositer->GetAssembledRowSpans();
  const int band = 16;
  for (int y = rb; y < re; y += band)
  {
    const int ye = std::min(re, y + band);
    int a = ce, e = cb;
    for (int k = y; k < ye; ++k)
    {
      if (spans[2 * k + 1] > spans[2 * k])
      {
        a = std::min(a, spans[2 * k]);
        e = std::max(e, spans[2 * k + 1]);
      }
    }
    if (e > a)
    {
      st->vtkglScissor(x0 + a, y0 + y, e - a, ye - y);
      q->Render();
    }
  }
  I.AssembledDepthTex->Deactivate();
  I.AssembledColorTex->Deactivate();
  return true;
}

//------------------------------------------------------------------------------
void vtkParallelSurfaceLICPass::CallReduceHistogram(unsigned long long* counts, int n)
{
  vtkInternals& I = *this->Internals;
  const double w0 = psl::WallSeconds(), c0 = psl::CpuSeconds();
  this->ReduceHistogram(counts, n);
  ++I.ReductionsDone;
  I.ReduceWall += psl::WallSeconds() - w0;
  I.ReduceCpu += psl::CpuSeconds() - c0;
}

//------------------------------------------------------------------------------
void vtkParallelSurfaceLICPass::ReduceHistogram(unsigned long long* counts, int n)
{
  vtkInternals& I = *this->Internals;
  if (!I.ParallelActive || !this->Controller)
  {
    return;
  }
  std::vector<unsigned long long> in(counts, counts + n);
  this->WaitForAllRanks();
  this->Controller->AllReduce(in.data(), counts, n, vtkCommunicator::SUM_OP);
}

//------------------------------------------------------------------------------
bool vtkParallelSurfaceLICPass::SleepsWhileWaiting()
{
  if (this->SleepWhileWaiting >= 0)
  {
    return this->SleepWhileWaiting > 0;
  }
  // automatic: on when this host runs more ranks than it has cores (an oversubscribed pvserver),
  // where MPI's busy waiting would take the cores from the ranks that still work
  const char* vars[] = { "OMPI_COMM_WORLD_LOCAL_SIZE", "MPI_LOCALNRANKS",
    "MV2_COMM_WORLD_LOCAL_SIZE" };
  for (const char* v : vars)
  {
    if (const char* value = std::getenv(v))
    {
      const long local = std::strtol(value, nullptr, 10);
      const unsigned cores = std::thread::hardware_concurrency();
      return cores > 0 && local > static_cast<long>(cores);
    }
  }
  return false;
}

//------------------------------------------------------------------------------
void vtkParallelSurfaceLICPass::WaitForAllRanks()
{
  // A barrier made of non-blocking messages and short sleeps, entered just before a collective:
  // ranks that arrive early sleep instead of spinning in MPI, and the collective then finds
  // everyone there.
  auto* comm = this->Controller
                 ? vtkMPICommunicator::SafeDownCast(this->Controller->GetCommunicator())
                 : nullptr;
  vtkInternals& I = *this->Internals;
  if (!comm || !I.SleepFrame)
  {
    return;
  }
  const int n = this->Controller->GetNumberOfProcesses();
  const int rank = this->Controller->GetLocalProcessId();
  const int tagIn = 0x50534c31, tagOut = 0x50534c32; // "PSL1", "PSL2"
  auto waitAll = [](std::vector<vtkMPICommunicator::Request>& reqs) { WaitAllSleeping(reqs); };
  int token = 1;
  std::vector<int> in(n, 0);
  if (rank == 0)
  {
    std::vector<vtkMPICommunicator::Request> reqs(n - 1);
    for (int r = 1; r < n; ++r)
    {
      comm->NoBlockReceive(&in[r], 1, r, tagIn, reqs[r - 1]);
    }
    waitAll(reqs);
    std::vector<vtkMPICommunicator::Request> out(n - 1);
    for (int r = 1; r < n; ++r)
    {
      comm->NoBlockSend(&token, 1, r, tagOut, out[r - 1]);
    }
    waitAll(out);
  }
  else
  {
    std::vector<vtkMPICommunicator::Request> reqs(2);
    comm->NoBlockSend(&token, 1, 0, tagIn, reqs[0]);
    comm->NoBlockReceive(&in[0], 1, 0, tagOut, reqs[1]);
    waitAll(reqs);
  }
}

//------------------------------------------------------------------------------
bool vtkParallelSurfaceLICPass::InjectedFailure(const char* stage, std::string& error)
{
  if (this->DebugFailStage.empty() || this->DebugFailStage != stage)
  {
    return false;
  }
  const int rank = this->Controller ? this->Controller->GetLocalProcessId() : 0;
  if (this->DebugFailRank >= 0 && this->DebugFailRank != rank)
  {
    return false;
  }
  if (this->DebugFailStage == "glerror")
  {
    // a real OpenGL error (GL_INVALID_ENUM), which the stage's error check must catch
    glEnable(0x7FFF);
    return false;
  }
  if (this->DebugFailStage == "alloc")
  {
    // what a failed allocation of a working buffer throws
    throw std::bad_alloc();
  }
  error = "injected failure in stage '" + this->DebugFailStage + "'";
  return true;
}

//------------------------------------------------------------------------------
namespace {
// Clears the OpenGL error flags (earlier errors are not this stage's).
void ClearGLErrors()
{
  for (int k = 0; k < 16 && glGetError() != GL_NO_ERROR; ++k)
  {}
}

// The OpenGL errors raised since ClearGLErrors() as a frame error; false when there was none.
bool CheckGLErrors(const char* stage, std::string& error)
{
  std::ostringstream os;
  int count = 0;
  for (GLenum e = glGetError(); e != GL_NO_ERROR && count < 16; e = glGetError(), ++count)
  {
    os << (count ? ", " : "") << "0x" << std::hex << e;
  }
  if (count == 0)
  {
    return false;
  }
  error = std::string("OpenGL error ") + os.str() + " in stage '" + stage + "'";
  return true;
}
}

//------------------------------------------------------------------------------
bool vtkParallelSurfaceLICPass::RenderLICStages(vtkRenderer* ren, int ob, int oe, int pb, int pe,
  bool toShadeTarget, std::ostream& plan, std::string& error)
{
  vtkInternals& I = *this->Internals;
  vtkOpenGLRenderWindow* renWin = I.Context;
  const std::vector<vtkActor*>& licActors = I.FrameActors;
  const bool volumeMode = this->UsesVectorVolume();
  int w = 0, h = 0, x0 = 0, y0 = 0;
  ren->GetTiledSizeAndOrigin(&w, &h, &x0, &y0);
  // Rows of the viewport this renderer projects (pb..pe) and owns (ob..oe).
  ob = std::min(std::max(ob, 0), h);
  oe = std::min(std::max(oe, ob), h);
  pb = std::min(std::max(pb, 0), ob);
  pe = std::min(std::max(pe, oe), h);
  const int fh = pe - pb;
  const bool noProps = licActors.empty() && I.Field.Mode != FieldMode::FromField;
  if (noProps || w < 1 || h < 1 || oe <= ob)
  {
    const char* why = noProps            ? "no LIC prop"
                      : (w < 1 || h < 1) ? "empty viewport"
                                         : "empty stripe";
    plan << "projection: skipped (" << why << ")\nlic: skipped (" << why << ")\nshade: skipped ("
         << why << ")\n";
    return false;
  }
  ClearGLErrors();
  if (this->InjectedFailure("projection", error))
  {
    plan << "projection: failed (" << error << ")\n";
    return false;
  }

  vtkOpenGLState* st = renWin->GetState();
  if (!I.AllocateTargets(w, fh, h))
  {
    error = "could not allocate the LIC render targets (" + std::to_string(w) + "x" +
            std::to_string(fh) + ")";
    vtkErrorMacro(<< error);
    plan << "projection: failed (render targets)\n";
    return false;
  }
  I.Tic(this->Measure());
  I.UpdateNoise(0, 0, w, h, this->NoiseSeed); // once per viewport size and seed
  I.Toc(this->Measure(), "noise");
  const int capacity = I.Size[1]; // allocated rows of the render targets (>= fh)

  psl::LICParams params;
  params.Steps = this->NumberOfSteps;
  params.StepSize = this->StepSize;
  const psl::LICParams safe = psl::SanitizeParams(params, 0.25);
  if (safe.StepSize != params.StepSize && I.FrameWarnings.find("StepSize") == std::string::npos)
  {
    std::ostringstream w;
    w << "StepSize " << this->StepSize << " is not a positive finite number; using "
      << safe.StepSize << ".\n";
    I.FrameWarnings += w.str();
  }

  // Volume upload: VectorVolume, or (bricked projection) every brick of this rank.
  // (a composited field needs none)
  std::vector<vtkImageData*> frameVolumes;
  const bool clipToBricks = I.Field.Mode == FieldMode::ProjectOnly && I.Field.ClipToBricks;
  if (clipToBricks)
  {
    frameVolumes = this->LocalBricks();
  }
  else if (I.Field.Mode != FieldMode::FromField && volumeMode && this->VectorVolume)
  {
    frameVolumes.push_back(this->VectorVolume);
  }
  if (I.Field.Mode != FieldMode::FromField)
  {
    I.Surfaces->UploadVolumes(frameVolumes, this->VolumeArrayName, I.Context);
  }

  float wcvcF[16], vcdcF[16];
  vtkNew<vtkMatrix4x4> vcdc;
  FrameMatrices(ren, h, pb, pe, vcdc, wcvcF, vcdcF);
  vtkMatrix4x4* wcvc = ren->GetActiveCamera()->GetModelViewTransformMatrix();

  SavedGLState savedState(st);

  // ---- projection stage ----
  I.Tic(this->Measure());
  st->PushFramebufferBindings();
  I.ProjectionFBO->Bind();
  I.ProjectionFBO->ActivateDrawBuffers(1); // the vectors (the colours: RenderSurfaceColors)
  st->vtkglViewport(0, 0, w, fh);
  st->vtkglDisable(GL_SCISSOR_TEST);
  st->vtkglDisable(GL_BLEND);
  st->vtkglDisable(GL_CULL_FACE);
  st->vtkglEnable(GL_DEPTH_TEST);
  if (I.Field.Mode == FieldMode::FromField)
  {
    // bricked: the projected field was composited from the ranks' pieces; upload it (the state
    // above is what the projection leaves for the stages below)
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    I.VectorTex->Bind();
    glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, w, fh, GL_RG, GL_FLOAT, I.Field.Vectors.data());
    I.ColorTex->Bind();
    glTexSubImage2D(
      GL_TEXTURE_2D, 0, 0, 0, w, fh, GL_RGBA, GL_UNSIGNED_BYTE, I.Field.Colors.data());
    I.DepthTex->Bind();
    glTexSubImage2D(
      GL_TEXTURE_2D, 0, 0, 0, w, fh, GL_DEPTH_COMPONENT, GL_FLOAT, I.Field.Depth.data());
    glBindTexture(GL_TEXTURE_2D, 0);
    I.Toc(this->Measure(), "projection");
    plan << "projection: composited from the bricks' pieces (" << w << "x" << fh << " rows " << pb
         << ".." << pe << ")\n";
  }
  else
  {
    st->vtkglDepthFunc(GL_LESS);
    st->vtkglDepthMask(GL_TRUE);
    st->vtkglClearColor(0, 0, 0, 0);
    st->vtkglClearDepth(1.0);
    st->vtkglClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

    std::string projDefines = std::string("#define PSL_VECTOR_VOLUME ") + (volumeMode ? "1" : "0") +
                              "\n#define PSL_NORMALIZE " + (this->NormalizeVectors ? "1" : "0") +
                              "\n" + "#define PSL_BRICKED " + (clipToBricks ? "1" : "0") + "\n";
    vtkShaderProgram* proj = renWin->GetShaderCache()->ReadyShaderProgram(
      psl_projection_vs, WithDefines(psl_projection_fs, projDefines).c_str(), "");
    if (!proj)
    {
      st->PopFramebufferBindings();
      error = "the projection shader did not compile";
      vtkErrorMacro(<< error);
      plan << "projection: failed (shader)\n";
      return false;
    }
    if (!I.VAO)
    {
      glGenVertexArrays(1, &I.VAO);
    }
    glBindVertexArray(I.VAO);
    const float vpSize[2] = { static_cast<float>(w), static_cast<float>(fh) };
    const float one2[2] = { 1.0f, 1.0f };
    proj->SetUniformMatrix4x4("WCVC", wcvcF);
    proj->SetUniformMatrix4x4("VCDC", vcdcF);
    proj->SetUniform2f("viewportSize", vpSize);
    proj->SetUniform2f("projScale", one2);
    proj->SetUniformf("maxMagnitude", static_cast<float>(this->MaxVectorMagnitude));
    // one pass per volume: VectorVolume, or each of this rank's bricks, whose fragments only it
    // projects (half-open bounds); none with point vectors
    const bool brickOnly = clipToBricks;
    const std::size_t passes = brickOnly ? frameVolumes.size() : 1;
    auto bindVolume = [&](std::size_t v) {
      vtkPSLSurfaceGeometry::Volume* vt =
        v < frameVolumes.size() ? &I.Surfaces->GetVolume(v) : nullptr;
      if (brickOnly)
      {
        float lo[3], hi[3], last[3];
        for (int c = 0; c < 3; ++c)
        {
          lo[c] = static_cast<float>(vt->Own[2 * c]);
          hi[c] = static_cast<float>(vt->Own[2 * c + 1]);
          last[c] = vt->Last[c] ? 1.0f : 0.0f;
        }
        proj->SetUniform3f("ownLo", lo);
        proj->SetUniform3f("ownHi", hi);
        proj->SetUniform3f("ownLast", last);
      }
      if (vt && vt->Valid)
      {
        vt->Tex->Activate();
        proj->SetUniformi("volumeTex", vt->Tex->GetTextureUnit());
        proj->SetUniform3f("volumeOrigin", vt->Origin);
        proj->SetUniform3f("volumeInvSpacing", vt->InvSpacing);
        proj->SetUniform3f("volumeDims", vt->Dims);
      }
      else if (volumeMode)
      {
        // no usable volume: zero vectors (the sample position is outside any volume)
        const double far[3] = { 1e30, 1e30, 1e30 };
        const double one3[3] = { 1, 1, 1 };
        proj->SetUniform3f("volumeOrigin", far);
        proj->SetUniform3f("volumeInvSpacing", one3);
        proj->SetUniform3f("volumeDims", one3);
      }
      return vt && vt->Valid ? vt : nullptr;
    };

    const GLint locP = glGetAttribLocation(proj->GetHandle(), "vertexMC");
    const GLint locN = glGetAttribLocation(proj->GetHandle(), "normalMC");
    const GLint locV = glGetAttribLocation(proj->GetHandle(), "vectorMC");
    std::size_t drawnTriangles = 0;
    for (vtkActor* actor : licActors)
    {
      vtkPSLSurfaceGeometry::Surface& g =
        I.Surfaces->Build(actor, volumeMode, this->VectorArrayName);
      if (g.IndexCount == 0)
      {
        continue;
      }
      // matrices of this actor
      vtkMatrix4x4* mcwc = actor->GetMatrix();
      float mcwcF[16];
      ToGL(mcwc, mcwcF);
      vtkNew<vtkMatrix4x4> mcvc;
      vtkMatrix4x4::Multiply4x4(wcvc, mcwc, mcvc);
      vtkNew<vtkMatrix3x3> nm;
      for (int r = 0; r < 3; ++r)
      {
        for (int c = 0; c < 3; ++c)
        {
          nm->SetElement(r, c, mcvc->GetElement(r, c));
        }
      }
      nm->Invert();
      nm->Transpose();
      float nmF[9];
      for (int c = 0; c < 3; ++c)
      {
        for (int r = 0; r < 3; ++r)
        {
          nmF[c * 3 + r] = static_cast<float>(nm->GetElement(r, c));
        }
      }
      proj->SetUniformMatrix4x4("MCWC", mcwcF);
      proj->SetUniformMatrix3x3("normalMCVC", nmF);

      auto bindAttr = [&](GLint loc, vtkOpenGLBufferObject* buffer, int comps, GLenum type,
                        GLboolean norm) {
        if (loc < 0)
        {
          return;
        }
        buffer->Bind();
        glEnableVertexAttribArray(loc);
        glVertexAttribPointer(loc, comps, type, norm, 0, nullptr);
      };
      bindAttr(locP, g.Points, 3, GL_FLOAT, GL_FALSE);
      bindAttr(locN, g.Normals, 3, GL_FLOAT, GL_FALSE);
      bindAttr(locV, g.Vectors, 3, GL_FLOAT, GL_FALSE);
      g.Indices->Bind();
      // draw the runs of chunks that can reach the projected rows
      vtkNew<vtkMatrix4x4> mcdc;
      vtkMatrix4x4::Multiply4x4(vcdc, mcvc, mcdc);
      const std::size_t nc = g.ChunkBounds.size();
      for (std::size_t v = 0; v < passes; ++v)
      {
        vtkPSLSurfaceGeometry::Volume* bound = bindVolume(v);
        // bricked: also skip the chunks that lie outside the brick
        const double* own = brickOnly ? I.Surfaces->GetVolume(v).Own : nullptr;
        auto wanted = [&](std::size_t c) {
          return g.ChunkVisible(c, mcdc->GetData()) &&
                 (!own || g.ChunkInBox(c, mcwc->GetData(), own));
        };
        std::size_t k = 0;
        while (k < nc)
        {
          if (!wanted(k))
          {
            ++k;
            continue;
          }
          std::size_t e = k + 1;
          while (e < nc && wanted(e))
          {
            ++e;
          }
          const std::size_t first = k * 3 * vtkPSLSurfaceGeometry::Surface::ChunkTriangles;
          const std::size_t last = std::min(static_cast<std::size_t>(g.IndexCount),
            e * 3 * vtkPSLSurfaceGeometry::Surface::ChunkTriangles);
          glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(last - first), GL_UNSIGNED_INT,
            reinterpret_cast<const void*>(first * sizeof(unsigned int)));
          drawnTriangles += (last - first) / 3;
          k = e;
        }
        if (bound)
        {
          bound->Tex->Deactivate();
        }
      }
      ++this->NumberOfRenderedProps;
    }
    glBindVertexArray(0);
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    I.Toc(this->Measure(), "projection");
    I.Tic(this->Measure());
    // the mappers light with the renderer's lights (ParaView's light kit), which the delegate's
    // lights pass sets up only where the delegate runs
    this->UpdateLightGeometry(ren);
    this->UpdateLights(ren);
    const int coloured = I.RenderSurfaceColors(ren, licActors, w, h, pb, fh);
    I.Toc(this->Measure(), "colors");
    plan << "colors: ran (" << coloured << " prop(s) drawn by their own mappers)\n";
    plan << "projection: ran (" << licActors.size() << " prop(s), " << drawnTriangles
         << " triangles, "
         << (brickOnly     ? std::to_string(passes) + " brick(s)"
              : volumeMode ? std::string("vector volume")
                           : std::string("point vectors"))
         << ", " << w << "x" << fh
         << (fh != h ? " rows " + std::to_string(pb) + ".." + std::to_string(pe) : std::string())
         << ")\n";
  }
  if (I.Field.Mode == FieldMode::ProjectOnly)
  {
    // bricked: read the projected field of this brick back for the exchange
    const std::size_t px = static_cast<std::size_t>(w) * fh;
    I.Field.Vectors.resize(2 * px);
    I.Field.Colors.resize(4 * px);
    I.Field.Depth.resize(px);
    st->PushReadFramebufferBinding();
    I.ProjectionFBO->Bind(GL_READ_FRAMEBUFFER);
    vtkOpenGLFramebufferObject* fbo = I.ProjectionFBO;
    I.ReadRows(w, 0, fh,
      { { [fbo]() { fbo->ActivateReadBuffer(0); }, GL_RG, GL_FLOAT, I.Field.Vectors.data() },
        { [fbo]() { fbo->ActivateReadBuffer(1); }, GL_RGBA, GL_UNSIGNED_BYTE,
          I.Field.Colors.data() },
        { []() {}, GL_DEPTH_COMPONENT, GL_FLOAT, I.Field.Depth.data() } });
    st->PopReadFramebufferBinding();
    st->PopFramebufferBindings();
    return true;
  }
  if (this->InjectedFailure("lic", error) || this->InjectedFailure("glerror", error) ||
      CheckGLErrors("projection", error))
  {
    st->PopFramebufferBindings();
    plan << "lic: failed (" << error << ")\n";
    return false;
  }

  // ---- LIC stage ----
  I.Tic(this->Measure());
  const float fieldSize[2] = { static_cast<float>(w), static_cast<float>(fh) };
  const float invFieldSize[2] = { 1.0f / w, 1.0f / capacity };
  // LIC and high-pass run on the owned rows only (the buffer zones are read, not computed)
  st->vtkglScissor(0, ob - pb, w, oe - ob);
  const float zero2[2] = { 0.0f, 0.0f };
  st->vtkglDepthMask(GL_FALSE);
  st->vtkglDepthFunc(GL_GREATER); // a quad at depth 1 shades covered pixels only
  const std::string licDefines = "#define PSL_INTEGRATOR " + std::to_string(this->Integrator) +
                                 "\n#define PSL_KERNEL " + std::to_string(this->Kernel) +
                                 "\n#define PSL_ENDPOINT " + std::to_string(this->DebugLICOutput) +
                                 "\n";
  auto runLIC = [&](vtkTextureObject* noise) -> bool {
    I.LICFBO->Bind();
    I.LICFBO->ActivateDrawBuffers(1);
    st->vtkglDisable(GL_SCISSOR_TEST);
    st->vtkglClearColor(-1, -1, -1, -1);
    st->vtkglClear(GL_COLOR_BUFFER_BIT);
    st->vtkglEnable(GL_SCISSOR_TEST);
    vtkOpenGLQuadHelper* q = I.Quad("lic" + licDefines, WithDefines(psl_lic_fs, licDefines));
    if (!q)
    {
      return false;
    }
    I.VectorTex->Activate();
    noise->Activate();
    q->Program->SetUniformi("vectorTex", I.VectorTex->GetTextureUnit());
    q->Program->SetUniformi("noiseTex", noise->GetTextureUnit());
    q->Program->SetUniform2f("fieldSize", fieldSize);
    q->Program->SetUniform2f("invFieldSize", invFieldSize);
    // the noise of the whole viewport at this stripe's offset, or the (field-sized) high-pass image
    const bool viewportNoise = noise == I.NoiseTex.GetPointer();
    const float noiseOffset[2] = { 0.0f, viewportNoise ? static_cast<float>(pb) : 0.0f };
    const float invNoiseSize[2] = { 1.0f / w,
      1.0f / (viewportNoise ? static_cast<float>(h) : static_cast<float>(capacity)) };
    q->Program->SetUniform2f("noiseOffset", noiseOffset);
    q->Program->SetUniform2f("invNoiseSize", invNoiseSize);
    q->Program->SetUniform2f("fragOffset", zero2);
    q->Program->SetUniformi("steps", safe.Steps);
    q->Program->SetUniformf("stepSize", static_cast<float>(safe.StepSize));
    q->Program->SetUniformf("quadDepth", 1.0f);
    q->Render();
    noise->Deactivate();
    I.VectorTex->Deactivate();
    return true;
  };
  // bounding box of the covered pixels in field coordinates (x0, y0, x1, y1 exclusive), known once
  // the LIC has been read back for the contrast range; the shading is scissored to it
  int covered[4] = { 0, ob - pb, w, oe - pb };
  I.RowCoverage.assign(oe - ob, -1); // -1: not measured
  // The LIC values of the owned rows (the buffer zones are read, not computed), read back once
  // per stretch: the covered pixels per row (time-based balancing), their bounding box (the
  // shading is scissored to it) and the histogram a stretch is taken from.
  vtkNew<vtkFloatArray> licRows;
  auto readLIC = [&]() {
    I.ReadBack(I.LICFBO, 0, GL_RED, 1, w, oe - ob, licRows, ob - pb);
    const float* v = licRows->GetPointer(0);
    int bx0 = w, by0 = fh, bx1 = 0, by1 = 0;
    for (int y = ob - pb; y < oe - pb; ++y)
    {
      const float* row = v + static_cast<std::size_t>(y - (ob - pb)) * w;
      int first = -1, last = -1, count = 0;
      for (int x = 0; x < w; ++x)
      {
        if (row[x] >= 0)
        {
          first = first < 0 ? x : first;
          last = x;
          ++count;
        }
      }
      I.RowCoverage[y - (ob - pb)] = first >= 0 ? count : 0;
      if (first >= 0)
      {
        bx0 = std::min(bx0, first);
        bx1 = std::max(bx1, last + 1);
        by0 = std::min(by0, y);
        by1 = y + 1;
      }
    }
    const bool any = bx1 > bx0;
    covered[0] = any ? bx0 : 0;
    covered[1] = any ? by0 : 0;
    covered[2] = any ? bx1 : 0;
    covered[3] = any ? by1 : 0;
  };
  // the robust bounds of a histogram summed over the ranks
  auto globalBounds = [&](psl::ContrastHistogram& hist, double low, double high) {
    std::vector<unsigned long long> counts(hist.Count.begin(), hist.Count.end());
    this->CallReduceHistogram(counts.data(), static_cast<int>(counts.size()));
    std::copy(counts.begin(), counts.end(), hist.Count.begin());
    hist.RecountTotal();
    return psl::RobustBounds(hist, low, high);
  };
  auto licBounds = [&](double low, double high) {
    readLIC();
    psl::ContrastHistogram hist;
    psl::LICHistogramOf(licRows->GetPointer(0), static_cast<std::size_t>(w) * (oe - ob), hist);
    return globalBounds(hist, low, high);
  };
  auto stretchOf = [](const psl::ContrastBounds& b, float out[2]) {
    out[0] = b.Valid ? static_cast<float>(b.Lo) : 0.0f;
    out[1] = b.Valid ? static_cast<float>(1.0 / (b.Hi - b.Lo)) : 1.0f;
  };
  bool ok = runLIC(I.NoiseTex);
  plan << "lic: " << (ok ? "ran" : "failed (shader)") << " ("
       << (this->Integrator == RK4    ? "RK4"
            : this->Integrator == RK2 ? "RK2"
                                      : "Euler")
       << ", " << safe.Steps << " steps of " << safe.StepSize << " px each way, "
       << (this->Kernel == HANN ? "Hann" : "box") << " kernel)\n";
  if (ok && this->EnhancedLIC)
  {
    // the first pass is stretched to its full robust range (no factors), as the built-in does
    float stretch[2];
    stretchOf(licBounds(0.0, 0.0), stretch);
    I.HighPassFBO->Bind();
    I.HighPassFBO->ActivateDrawBuffers(1);
    st->vtkglDisable(GL_SCISSOR_TEST);
    st->vtkglClearColor(0, 0, 0, 0); // uncovered texels read as 0 by the second LIC pass
    st->vtkglClear(GL_COLOR_BUFFER_BIT);
    st->vtkglEnable(GL_SCISSOR_TEST);
    vtkOpenGLQuadHelper* q = I.Quad("highpass", psl_highpass_fs);
    if (q)
    {
      I.LICTex->Activate();
      q->Program->SetUniformi("licTex", I.LICTex->GetTextureUnit());
      q->Program->SetUniform2f("fieldSize", fieldSize);
      q->Program->SetUniform2f("fragOffset", zero2);
      q->Program->SetUniform2f("stretch", stretch);
      q->Program->SetUniformf("quadDepth", 1.0f);
      q->Render();
      I.LICTex->Deactivate();
      ok = runLIC(I.HighPassTex);
    }
    plan << "enhanced lic: " << (q && ok ? "ran" : "failed") << " (high-pass + second LIC)\n";
  }
  else
  {
    plan << "enhanced lic: skipped (EnhancedLIC off)\n";
  }
  const bool licContrast =
    this->EnhanceContrast == CONTRAST_LIC || this->EnhanceContrast == CONTRAST_LIC_AND_COLOR;
  const bool colorContrast =
    this->EnhanceContrast == CONTRAST_COLOR || this->EnhanceContrast == CONTRAST_LIC_AND_COLOR;
  psl::ContrastBounds licStretch;
  if (ok && licContrast)
  {
    licStretch =
      licBounds(this->LowLICContrastEnhancementFactor, this->HighLICContrastEnhancementFactor);
    plan << "contrast: ran (LIC: robust range of the covered pixels over all ranks, "
         << (licStretch.Valid
                ? "bounds " + std::to_string(licStretch.Lo) + " .. " + std::to_string(licStretch.Hi)
                : std::string("too narrow: not stretched"))
         << ")\n";
  }
  else
  {
    plan << "contrast: skipped (EnhanceContrast "
         << (this->EnhanceContrast == CONTRAST_OFF ? "off" : "Color Only") << ")\n";
    if (ok && (colorContrast || (I.ParallelActive && this->LoadBalancing == TIME_BASED)))
    {
      readLIC(); // the covered pixels per row, for time-based balancing and the colour stretch
    }
  }
  float stretch[2];
  stretchOf(licStretch, stretch);
  I.ContrastRange[0] = stretch[0];
  I.ContrastRange[1] = stretch[0] + 1.0 / stretch[1];
  psl::ContrastBounds colorStretch;
  if (ok && colorContrast)
  {
    psl::ContrastHistogram hist;
    I.LightnessHistogram(licRows->GetPointer(0), w, ob - pb, oe - ob, licStretch, this->ColorMode,
      this->LICIntensity, hist);
    colorStretch = globalBounds(
      hist, this->LowColorContrastEnhancementFactor, this->HighColorContrastEnhancementFactor);
    plan << "color contrast: ran (HSL lightness of the blended colour over all ranks, "
         << (colorStretch.Valid ? "bounds " + std::to_string(colorStretch.Lo) + " .. " +
                                    std::to_string(colorStretch.Hi)
                                : std::string("too narrow: not stretched"))
         << ")\n";
  }
  else
  {
    plan << "color contrast: skipped (EnhanceContrast "
         << (this->EnhanceContrast == CONTRAST_LIC ? "LIC Only" : "off") << ")\n";
  }
  I.Toc(this->Measure(), "lic");
  if (this->CaptureIntermediates)
  {
    I.ReadBack(I.ProjectionFBO, 0, GL_RG, 2, w, fh, I.CapturedVectors);
    I.ReadBack(I.ProjectionFBO, 0, GL_DEPTH_COMPONENT, 1, w, fh, I.CapturedDepth);
    I.ReadBack(I.LICFBO, 0, GL_RED, 1, w, fh, I.CapturedLIC);
    I.CapturedSize[0] = w;
    I.CapturedSize[1] = fh;
  }
  st->PopFramebufferBindings();

  // ---- shading stage ----
  if (this->InjectedFailure("shade", error) || this->InjectedFailure("alloc", error) ||
      CheckGLErrors("lic", error))
  {
    plan << "shade: failed (" << error << ")\n";
    return false;
  }
  I.Tic(this->Measure());
  float offset[2] = { static_cast<float>(-x0), static_cast<float>(-(y0 + pb)) };
  st->vtkglDepthMask(GL_TRUE);
  if (toShadeTarget)
  {
    // into this pass's own RGBA8 target, which shares the projection depth: a quad at depth 1
    // with GL_GREATER shades covered pixels only (no clear: uncovered pixels keep depth 1 and are
    // never sent)
    st->PushFramebufferBindings();
    I.ShadeFBO->Bind();
    I.ShadeFBO->ActivateDrawBuffers(1);
    st->vtkglViewport(0, 0, w, fh);
    offset[0] = 0.0f;
    offset[1] = 0.0f;
  }
  else
  {
    st->vtkglViewport(x0, y0 + pb, w, fh);
  }
  {
    // owned rows, cut to the covered pixels' bounding box (field coordinates)
    const int sx0 = covered[0], sx1 = std::max(covered[0], covered[2]);
    const int sy0 = std::max(covered[1], ob - pb);
    const int sy1 = std::max(sy0, std::min(covered[3], oe - pb));
    const int ox = toShadeTarget ? 0 : x0, oy = toShadeTarget ? 0 : y0 + pb;
    st->vtkglScissor(ox + sx0, oy + sy0, sx1 - sx0, sy1 - sy0);
  }
  st->vtkglEnable(GL_SCISSOR_TEST);
  st->vtkglEnable(GL_DEPTH_TEST);
  st->vtkglDepthFunc(toShadeTarget ? GL_GREATER : GL_LEQUAL);
  st->vtkglDepthMask(toShadeTarget ? GL_FALSE : GL_TRUE);
  const bool stretchLightness = colorStretch.Valid;
  const std::string shadeDefines = "#define PSL_COLOR_MODE " + std::to_string(this->ColorMode) +
                                   "\n#define PSL_WRITE_DEPTH " + (toShadeTarget ? "0" : "1") +
                                   "\n#define PSL_COLOR_CONTRAST " +
                                   (stretchLightness ? "1" : "0") + "\n";
  vtkOpenGLQuadHelper* q =
    ok ? I.Quad("shade" + shadeDefines, WithDefines(psl_shade_fs, shadeDefines)) : nullptr;
  if (q)
  {
    I.LICTex->Activate();
    I.ColorTex->Activate();
    I.DepthTex->Activate();
    q->Program->SetUniformi("licTex", I.LICTex->GetTextureUnit());
    q->Program->SetUniformi("colorTex", I.ColorTex->GetTextureUnit());
    q->Program->SetUniformi("depthTex", I.DepthTex->GetTextureUnit());
    q->Program->SetUniform2f("fragOffset", offset);
    q->Program->SetUniform2f("stretch", stretch);
    q->Program->SetUniformf("licIntensity", static_cast<float>(this->LICIntensity));
    if (stretchLightness)
    {
      float light[2];
      stretchOf(colorStretch, light);
      q->Program->SetUniform2f("lightStretch", light);
    }
    q->Program->SetUniformf("quadDepth", toShadeTarget ? 1.0f : 0.0f);
    q->Render();
    I.DepthTex->Deactivate();
    I.ColorTex->Deactivate();
    I.LICTex->Deactivate();
    plan << "shade: ran" << (toShadeTarget ? " (into the stripe target)" : "") << "\n";
  }
  else
  {
    plan << "shade: failed (LIC or shading shader)\n";
    error = "the LIC or shading shader did not compile";
  }
  if (toShadeTarget)
  {
    st->PopFramebufferBindings();
  }
  I.Toc(this->Measure(), "shade");
  if (q && CheckGLErrors("shade", error))
  {
    plan << "shade: failed (" << error << ")\n";
    return false;
  }
  return q != nullptr;
}

//------------------------------------------------------------------------------
void vtkParallelSurfaceLICPass::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "DelegatePass: " << this->DelegatePass << "\n";
  os << indent << "LICProps: " << this->Internals->LICProps->GetNumberOfItems() << "\n";
  os << indent << "VectorArrayName: " << this->VectorArrayName << "\n";
  os << indent << "VectorVolume: " << this->VectorVolume << "\n";
  os << indent << "VolumeArrayName: " << this->VolumeArrayName << "\n";
  os << indent << "NumberOfSteps: " << this->NumberOfSteps << "\n";
  os << indent << "StepSize: " << this->StepSize << "\n";
  os << indent << "Integrator: " << this->Integrator << "\n";
  os << indent << "Kernel: " << this->Kernel << "\n";
  os << indent << "NormalizeVectors: " << this->NormalizeVectors << "\n";
  os << indent << "MaxVectorMagnitude: " << this->MaxVectorMagnitude << "\n";
  os << indent << "EnhancedLIC: " << this->EnhancedLIC << "\n";
  os << indent << "EnhanceContrast: " << this->EnhanceContrast << "\n";
  os << indent << "LIC contrast factors (low, high): " << this->LowLICContrastEnhancementFactor
     << " " << this->HighLICContrastEnhancementFactor << "\n";
  os << indent << "Color contrast factors (low, high): " << this->LowColorContrastEnhancementFactor
     << " " << this->HighColorContrastEnhancementFactor << "\n";
  os << indent << "ColorMode: " << this->ColorMode << "\n";
  os << indent << "LICIntensity: " << this->LICIntensity << "\n";
  os << indent << "NoiseSeed: " << this->NoiseSeed << "\n";
  os << indent << "CaptureIntermediates: " << this->CaptureIntermediates << "\n";
  os << indent << "MeasureStageTimes: " << this->MeasureStageTimes << "\n";
  os << indent << "Controller: " << this->Controller << "\n";
  os << indent << "StripeCompositing: " << this->StripeCompositing << "\n";
  os << indent << "LoadBalancing: " << this->LoadBalancing << "\n";
  os << indent << "BufferZoneScale: " << this->BufferZoneScale << "\n";
  os << indent << "MinimumStripeHeight: " << this->MinimumStripeHeight << "\n";
  os << indent << "PixelCountFactor: " << this->PixelCountFactor << "\n";
  os << indent << "TimeBalanceDamping: " << this->TimeBalanceDamping << "\n";
  os << indent << "CompressStripes: " << this->GetCompressStripes() << "\n";
  os << indent << "SleepWhileWaiting: " << this->SleepWhileWaiting << "\n";
  os << indent << "BrickedVectorField: " << this->BrickedVectorField << "\n";
  os << indent << "DistributedSurfaces: " << this->DistributedSurfaces << "\n";
  os << indent << "OtherPropsOnEveryRank: " << this->OtherPropsOnEveryRank << "\n";
  os << indent << "Extra vector bricks: " << this->Internals->ExtraBricks.size() << "\n";
  os << indent << "DebugFailStage: " << this->DebugFailStage << " (rank " << this->DebugFailRank
     << ")\n";
  os << indent << "DebugLICOutput: " << this->DebugLICOutput << "\n";
  os << indent << "Stripe: "
     << (this->StripeSet
            ? "own rows " + std::to_string(this->StripeRows[0]) + ".." +
                std::to_string(this->StripeRows[1]) + ", projected " +
                std::to_string(this->StripeRows[2]) + ".." + std::to_string(this->StripeRows[3])
            : std::string("whole viewport"))
     << "\n";
  os << indent << "LastStagePlan:\n" << this->Internals->Plan;
}
