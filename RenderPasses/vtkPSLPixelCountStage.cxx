// SPDX-License-Identifier: BSD-3-Clause
#include "vtkPSLPixelCountStage.h"

#include "vtkActor.h"
#include "vtkMatrix4x4.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLBufferObject.h"
#include "vtkOpenGLFramebufferObject.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLShaderCache.h"
#include "vtkOpenGLVertexArrayObject.h"
#include "vtkPSLGLUtilities.h"
#include "vtkPSLSurfaceGeometry.h"
#include "vtkRenderer.h"
#include "vtkShaderProgram.h"
#include "vtkTextureObject.h"

#include "psl_coverage.h"

#include "psl_count_fs.h"
#include "psl_count_vs.h"

vtkStandardNewMacro(vtkPSLPixelCountStage);

//------------------------------------------------------------------------------
vtkPSLPixelCountStage::vtkPSLPixelCountStage() = default;
vtkPSLPixelCountStage::~vtkPSLPixelCountStage() = default;

//------------------------------------------------------------------------------
bool vtkPSLPixelCountStage::Count(vtkOpenGLRenderWindow* context, vtkRenderer* ren,
  const std::vector<vtkActor*>& actors, vtkPSLSurfaceGeometry* geometry, bool volumeMode,
  const std::string& vectorArray, int cw, int ch, std::vector<double>& rows, std::string& error)
{
  if (this->Context != context)
  {
    this->ReleaseGraphicsResources(this->Context, false);
    this->Context = context;
  }
  // small surfaces: rasterise the coverage on the CPU (cheaper than GL's set-up with llvmpipe)
  std::size_t triangles = 0;
  bool host = true;
  for (vtkActor* actor : actors)
  {
    vtkPSLSurfaceGeometry::Surface& g = geometry->Build(actor, volumeMode, vectorArray);
    triangles += g.IndexCount / 3;
    host = host && (g.IndexCount == 0 || !g.HostTriangles.empty());
  }
  if (!host || triangles > vtkPSLSurfaceGeometry::CpuCountMaxTriangles)
  {
    this->Path = "GL";
    return this->CountOnGPU(ren, actors, geometry, volumeMode, vectorArray, cw, ch, rows, error);
  }
  vtkNew<vtkMatrix4x4> wcdc, mcdc;
  psl::gl::WorldToDevice(ren, wcdc);
  std::vector<unsigned char> cov(static_cast<std::size_t>(cw) * ch, 0);
  for (vtkActor* actor : actors)
  {
    vtkPSLSurfaceGeometry::Surface& g = *geometry->Find(actor);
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
  this->Path = "CPU";
  return true;
}

//------------------------------------------------------------------------------
bool vtkPSLPixelCountStage::Allocate(int w, int h)
{
  if (this->Size[0] == w && this->Size[1] == h)
  {
    return true;
  }
  this->ColorTex->SetContext(this->Context);
  this->DepthTex->SetContext(this->Context);
  bool ok = this->ColorTex->Allocate2D(w, h, 1, VTK_UNSIGNED_CHAR);
  ok = ok && this->DepthTex->AllocateDepth(w, h, vtkTextureObject::Float32);
  if (!ok)
  {
    return false;
  }
  this->FBO->SetContext(this->Context);
  vtkOpenGLState* st = this->Context->GetState();
  st->PushFramebufferBindings();
  ok = psl::gl::AttachTargets(this->FBO, { this->ColorTex }, this->DepthTex);
  st->PopFramebufferBindings();
  if (ok)
  {
    this->Size[0] = w;
    this->Size[1] = h;
  }
  return ok;
}

//------------------------------------------------------------------------------
bool vtkPSLPixelCountStage::CountOnGPU(vtkRenderer* ren, const std::vector<vtkActor*>& actors,
  vtkPSLSurfaceGeometry* geometry, bool volumeMode, const std::string& vectorArray, int cw, int ch,
  std::vector<double>& rows, std::string& error)
{
  vtkOpenGLState* st = this->Context->GetState();
  if (!this->Allocate(cw, ch))
  {
    error = "could not allocate the pixel-count target";
    return false;
  }
  vtkShaderProgram* prog =
    this->Context->GetShaderCache()->ReadyShaderProgram(psl_count_vs, psl_count_fs, "");
  if (!prog)
  {
    error = "the pixel-count shader did not compile";
    return false;
  }
  vtkNew<vtkMatrix4x4> wcdc;
  psl::gl::WorldToDevice(ren, wcdc);
  psl::gl::SavedState saved(st);
  st->PushFramebufferBindings();
  this->FBO->Bind();
  this->FBO->ActivateDrawBuffers(1);
  st->vtkglViewport(0, 0, cw, ch);
  st->vtkglDisable(GL_SCISSOR_TEST);
  st->vtkglDisable(GL_BLEND);
  st->vtkglDisable(GL_CULL_FACE);
  st->vtkglDisable(GL_DEPTH_TEST); // coverage only: no depth test, no depth writes
  st->vtkglDepthMask(GL_FALSE);
  st->vtkglClearColor(0, 0, 0, 0);
  st->vtkglClear(GL_COLOR_BUFFER_BIT);
  this->VAO->Bind();
  for (vtkActor* actor : actors)
  {
    vtkPSLSurfaceGeometry::Surface& g = geometry->Build(actor, volumeMode, vectorArray);
    if (g.IndexCount == 0 || !this->VAO->AddAttributeArray(prog, g.Points, "vertexMC", 0,
                               3 * sizeof(float), VTK_FLOAT, 3, false))
    {
      continue;
    }
    vtkNew<vtkMatrix4x4> mcdc;
    vtkMatrix4x4::Multiply4x4(wcdc, actor->GetMatrix(), mcdc);
    float m[16];
    psl::gl::ToGL(mcdc, m);
    prog->SetUniformMatrix4x4("MCDC", m);
    g.Indices->Bind();
    glDrawElements(GL_TRIANGLES, g.IndexCount, GL_UNSIGNED_INT, nullptr);
  }
  this->VAO->Release();
  glBindBuffer(GL_ARRAY_BUFFER, 0);
  std::vector<unsigned char> d(static_cast<std::size_t>(cw) * ch);
  st->PushReadFramebufferBinding();
  this->FBO->Bind(GL_READ_FRAMEBUFFER);
  this->FBO->ActivateReadBuffer(0);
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
void vtkPSLPixelCountStage::ReleaseGraphicsResources(vtkWindow* w, bool contextLost)
{
  this->Size[0] = this->Size[1] = 0;
  if (contextLost || !w)
  {
    return;
  }
  this->ColorTex->ReleaseGraphicsResources(w);
  this->DepthTex->ReleaseGraphicsResources(w);
  this->FBO->ReleaseGraphicsResources(w);
  this->VAO->ReleaseGraphicsResources();
}

//------------------------------------------------------------------------------
void vtkPSLPixelCountStage::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Target: " << this->Size[0] << "x" << this->Size[1] << "\n";
  os << indent << "LastPath: " << this->Path << "\n";
}
