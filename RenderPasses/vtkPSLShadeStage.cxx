// SPDX-License-Identifier: BSD-3-Clause
#include "vtkPSLShadeStage.h"

#include "vtkObjectFactory.h"
#include "vtkOpenGLFramebufferObject.h"
#include "vtkOpenGLQuadHelper.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkPSLGLUtilities.h"
#include "vtkPSLStripeCompositer.h"
#include "vtkShaderProgram.h"
#include "vtkTextureObject.h"

#include "psl_composite_fs.h"
#include "psl_shade_fs.h"

#include <algorithm>
#include <string>

vtkStandardNewMacro(vtkPSLShadeStage);

//------------------------------------------------------------------------------
vtkPSLShadeStage::vtkPSLShadeStage()
  : Quads(new psl::gl::QuadCache)
{}
vtkPSLShadeStage::~vtkPSLShadeStage() = default;

//------------------------------------------------------------------------------
bool vtkPSLShadeStage::Allocate(
  vtkOpenGLRenderWindow* context, int w, int h, vtkTextureObject* depth)
{
  if (this->Allocated && this->Context == context && this->Size[0] == w && this->Size[1] == h &&
      this->Depth == depth)
  {
    return true;
  }
  this->Context = context;
  psl::gl::SetUpTexture(this->StripeColorTex, context, false);
  bool ok = this->StripeColorTex->Allocate2D(w, h, 4, VTK_UNSIGNED_CHAR);
  if (ok)
  {
    this->StripeFBO->SetContext(context);
    vtkOpenGLState* st = context->GetState();
    st->PushFramebufferBindings();
    ok = psl::gl::AttachTargets(this->StripeFBO, { this->StripeColorTex }, depth);
    st->PopFramebufferBindings();
  }
  this->Allocated = ok;
  this->Size[0] = w;
  this->Size[1] = h;
  this->Depth = depth;
  return ok;
}

//------------------------------------------------------------------------------
bool vtkPSLShadeStage::Shade(const Request& r)
{
  vtkOpenGLState* st = this->Context->GetState();
  psl::gl::SavedState saved(st);
  const bool toStripe = r.ToStripeTarget;
  const int fh = r.RowEnd - r.RowBegin;
  float offset[2] = { static_cast<float>(-r.Origin[0]),
    static_cast<float>(-(r.Origin[1] + r.RowBegin)) };
  st->PushFramebufferBindings();
  if (toStripe)
  {
    // into the stripe target, which shares the projection depth: a quad at depth 1 with
    // GL_GREATER shades covered pixels only (no clear: uncovered pixels keep depth 1 and are
    // never sent)
    this->StripeFBO->Bind();
    this->StripeFBO->ActivateDrawBuffers(1);
    st->vtkglViewport(0, 0, r.Width, fh);
    offset[0] = offset[1] = 0.0f;
  }
  else
  {
    st->vtkglViewport(r.Origin[0], r.Origin[1] + r.RowBegin, r.Width, fh);
  }
  {
    // the owned rows, cut to the covered pixels' bounding box (field coordinates)
    const int sx0 = r.Covered[0], sx1 = std::max(r.Covered[0], r.Covered[2]);
    const int sy0 = std::max(r.Covered[1], r.OwnBegin - r.RowBegin);
    const int sy1 = std::max(sy0, std::min(r.Covered[3], r.OwnEnd - r.RowBegin));
    const int ox = toStripe ? 0 : r.Origin[0], oy = toStripe ? 0 : r.Origin[1] + r.RowBegin;
    st->vtkglScissor(ox + sx0, oy + sy0, sx1 - sx0, sy1 - sy0);
  }
  st->vtkglEnable(GL_SCISSOR_TEST);
  st->vtkglDisable(GL_BLEND);
  st->vtkglDisable(GL_CULL_FACE);
  st->vtkglEnable(GL_DEPTH_TEST);
  st->vtkglDepthFunc(toStripe ? GL_GREATER : GL_LEQUAL);
  st->vtkglDepthMask(toStripe ? GL_FALSE : GL_TRUE);
  const std::string defines = "#define PSL_COLOR_MODE " + std::to_string(r.ColorMode) +
                              "\n#define PSL_WRITE_DEPTH " + (toStripe ? "0" : "1") +
                              "\n#define PSL_COLOR_CONTRAST " + (r.StretchLightness ? "1" : "0") +
                              "\n";
  vtkOpenGLQuadHelper* q =
    this->Quads->Get(this->Context, "shade" + defines, psl::gl::WithDefines(psl_shade_fs, defines));
  if (q)
  {
    r.LIC->Activate();
    r.Colors->Activate();
    r.Depth->Activate();
    q->Program->SetUniformi("licTex", r.LIC->GetTextureUnit());
    q->Program->SetUniformi("colorTex", r.Colors->GetTextureUnit());
    q->Program->SetUniformi("depthTex", r.Depth->GetTextureUnit());
    q->Program->SetUniform2f("fragOffset", offset);
    q->Program->SetUniform2f("stretch", r.Stretch);
    q->Program->SetUniformf("licIntensity", static_cast<float>(r.Intensity));
    q->Program->SetUniformf("mapModeBias", static_cast<float>(r.Bias));
    if (r.ColorMode == 2)
    {
      q->Program->SetUniformf("licCenter", r.LICCenter);
    }
    q->Program->SetUniformf("maskIntensity", static_cast<float>(r.MaskIntensity));
    q->Program->SetUniform3f("maskColor", r.MaskColor);
    if (r.StretchLightness)
    {
      q->Program->SetUniform2f("lightStretch", r.LightStretch);
    }
    q->Program->SetUniformf("quadDepth", toStripe ? 1.0f : 0.0f);
    q->Render();
    r.Depth->Deactivate();
    r.Colors->Deactivate();
    r.LIC->Deactivate();
  }
  st->PopFramebufferBindings();
  return q != nullptr;
}

//------------------------------------------------------------------------------
void vtkPSLShadeStage::ReadStripe(int w, int y0, int rows, unsigned char* rgba, float* depth)
{
  vtkOpenGLState* st = this->Context->GetState();
  st->PushReadFramebufferBinding();
  this->StripeFBO->Bind(GL_READ_FRAMEBUFFER);
  vtkOpenGLFramebufferObject* fbo = this->StripeFBO;
  psl::gl::ReadRows(w, y0, rows,
    { { [fbo]() { fbo->ActivateReadBuffer(0); }, GL_RGBA, GL_UNSIGNED_BYTE, rgba },
      { []() {}, GL_DEPTH_COMPONENT, GL_FLOAT, depth } });
  st->PopReadFramebufferBinding();
}

//------------------------------------------------------------------------------
bool vtkPSLShadeStage::UploadAssembled(vtkPSLStripeCompositer* c, int W, int H)
{
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  if (this->AssembledSize[0] != W || this->AssembledSize[1] != H)
  {
    // full-size textures, allocated once per viewport size; each frame fills the rows it needs
    psl::gl::SetUpTexture(this->AssembledColorTex, this->Context, false);
    psl::gl::SetUpTexture(this->AssembledDepthTex, this->Context, false);
    const bool ok = this->AssembledColorTex->Allocate2D(W, H, 4, VTK_UNSIGNED_CHAR) &&
                    this->AssembledDepthTex->Allocate2D(W, H, 1, VTK_FLOAT);
    this->AssembledSize[0] = ok ? W : 0;
    this->AssembledSize[1] = ok ? H : 0;
    if (!ok)
    {
      return false;
    }
  }
  // only the covered box: rows [rb, re), columns [cb, ce), into the textures' corner
  const int rb = c->GetAssembledRowBegin(), re = c->GetAssembledRowEnd();
  const int cb = c->GetAssembledColumnBegin();
  const int cols = std::max(cb, c->GetAssembledColumnEnd()) - cb;
  const std::size_t o = static_cast<std::size_t>(rb) * W + cb;
  if (cols > 0)
  {
    glPixelStorei(GL_UNPACK_ROW_LENGTH, W);
    this->AssembledColorTex->Bind();
    glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, cols, re - rb, GL_RGBA, GL_UNSIGNED_BYTE,
      c->GetAssembledRGBA().data() + 4 * o);
    this->AssembledDepthTex->Bind();
    glTexSubImage2D(
      GL_TEXTURE_2D, 0, 0, 0, cols, re - rb, GL_RED, GL_FLOAT, c->GetAssembledDepth().data() + o);
    glBindTexture(GL_TEXTURE_2D, 0);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
  }
  return true;
}

//------------------------------------------------------------------------------
bool vtkPSLShadeStage::DrawAssembled(vtkPSLStripeCompositer* c, const int origin[2], int W, int H)
{
  const int rb = c->GetAssembledRowBegin(), re = c->GetAssembledRowEnd();
  if (re <= rb || !this->UploadAssembled(c, W, H))
  {
    return false;
  }
  const int cb = c->GetAssembledColumnBegin();
  const int ce = std::max(cb, c->GetAssembledColumnEnd());
  vtkOpenGLQuadHelper* q = this->Quads->Get(this->Context, "composite", psl_composite_fs);
  if (!q || ce <= cb)
  {
    return false;
  }
  const int x0 = origin[0], y0 = origin[1];
  vtkOpenGLState* st = this->Context->GetState();
  psl::gl::SavedState saved(st);
  st->vtkglViewport(x0 + cb, y0 + rb, ce - cb, re - rb);
  st->vtkglScissor(x0 + cb, y0 + rb, ce - cb, re - rb);
  st->vtkglEnable(GL_SCISSOR_TEST);
  st->vtkglDisable(GL_BLEND);
  st->vtkglEnable(GL_DEPTH_TEST);
  st->vtkglDepthFunc(GL_LEQUAL);
  st->vtkglDepthMask(GL_TRUE);
  this->AssembledColorTex->Activate();
  this->AssembledDepthTex->Activate();
  const float offset[2] = { static_cast<float>(-(x0 + cb)), static_cast<float>(-(y0 + rb)) };
  q->Program->SetUniformi("colorTex", this->AssembledColorTex->GetTextureUnit());
  q->Program->SetUniformi("depthTex", this->AssembledDepthTex->GetTextureUnit());
  q->Program->SetUniform2f("fragOffset", offset);
  q->Program->SetUniformf("quadDepth", 0.0f);
  // in bands of rows, each scissored to the covered columns of its rows: the box's uncovered
  // corners are not shaded (one quad per row would cost more in triangle set-up than it saves)
  const std::vector<int>& spans = c->GetAssembledRowSpans();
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
  this->AssembledDepthTex->Deactivate();
  this->AssembledColorTex->Deactivate();
  return true;
}

//------------------------------------------------------------------------------
void vtkPSLShadeStage::ReleaseGraphicsResources(vtkWindow* w, bool contextLost)
{
  this->Quads->Release(w, contextLost);
  this->Allocated = false;
  this->Size[0] = this->Size[1] = 0;
  this->AssembledSize[0] = this->AssembledSize[1] = 0;
  this->Depth = nullptr;
  if (contextLost)
  {
    return;
  }
  this->StripeColorTex->ReleaseGraphicsResources(w);
  this->StripeFBO->ReleaseGraphicsResources(w);
  this->AssembledColorTex->ReleaseGraphicsResources(w);
  this->AssembledDepthTex->ReleaseGraphicsResources(w);
}

//------------------------------------------------------------------------------
void vtkPSLShadeStage::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Stripe target: " << (this->Allocated ? "" : "not allocated, ") << this->Size[0]
     << "x" << this->Size[1] << "\n";
  os << indent << "Assembled textures: " << this->AssembledSize[0] << "x" << this->AssembledSize[1]
     << "\n";
}
