// SPDX-License-Identifier: BSD-3-Clause
#include "vtkPSLGLUtilities.h"

#include "vtkCamera.h"
#include "vtkFloatArray.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkOpenGLFramebufferObject.h"
#include "vtkOpenGLQuadHelper.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLShaderCache.h"
#include "vtkRenderer.h"
#include "vtkShaderProgram.h"
#include "vtkTextureObject.h"

#include "psl_quad_vs.h"

#include <sstream>

namespace psl {
namespace gl {
SavedState::SavedState(vtkOpenGLState* st)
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

std::string WithDefines(const char* source, const std::string& defines)
{
  std::string s(source);
  vtkShaderProgram::Substitute(s, "//PSL::Defines", defines, false);
  return s;
}

void WorldToDevice(vtkRenderer* ren, vtkMatrix4x4* wcdc)
{
  vtkCamera* cam = ren->GetActiveCamera();
  vtkNew<vtkMatrix4x4> vcdc;
  vcdc->DeepCopy(cam->GetProjectionTransformMatrix(ren->GetTiledAspectRatio(), -1, 1));
  vtkMatrix4x4::Multiply4x4(vcdc, cam->GetModelViewTransformMatrix(), wcdc);
}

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

void ClearErrors()
{
  for (int k = 0; k < 16 && glGetError() != GL_NO_ERROR; ++k)
  {}
}

bool CheckErrors(const char* stage, std::string& error)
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

void ReadRows(int w, int y0, int h, const std::vector<ReadRequest>& reads)
{
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  for (const auto& r : reads)
  {
    r.Select();
    glReadPixels(0, y0, w, h, r.Format, r.Type, r.Destination);
  }
}

void ReadBack(vtkOpenGLRenderWindow* context, vtkOpenGLFramebufferObject* fbo, int attachment,
  GLenum format, int comps, int w, int h, vtkFloatArray* out, int y0)
{
  out->SetNumberOfComponents(comps);
  out->SetNumberOfTuples(static_cast<vtkIdType>(w) * h);
  vtkOpenGLState* st = context->GetState();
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

bool AttachTargets(vtkOpenGLFramebufferObject* fbo, std::initializer_list<vtkTextureObject*> colors,
  vtkTextureObject* depth)
{
  fbo->Bind();
  unsigned int k = 0;
  for (vtkTextureObject* t : colors)
  {
    fbo->AddColorAttachment(k++, t);
  }
  fbo->AddDepthAttachment(depth);
  fbo->ActivateDrawBuffers(k);
  return fbo->CheckFrameBufferStatus(GL_FRAMEBUFFER) != 0;
}

void SetUpTexture(vtkTextureObject* t, vtkOpenGLRenderWindow* context, bool linear)
{
  t->SetContext(context);
  t->SetWrapS(vtkTextureObject::ClampToEdge);
  t->SetWrapT(vtkTextureObject::ClampToEdge);
  t->SetMinificationFilter(linear ? vtkTextureObject::Linear : vtkTextureObject::Nearest);
  t->SetMagnificationFilter(linear ? vtkTextureObject::Linear : vtkTextureObject::Nearest);
}

QuadCache::QuadCache() = default;
QuadCache::~QuadCache() = default;

vtkOpenGLQuadHelper* QuadCache::Get(
  vtkOpenGLRenderWindow* context, const std::string& key, const std::string& fs)
{
  auto& q = this->Quads[key];
  if (!q)
  {
    q.reset(new vtkOpenGLQuadHelper(context, psl_quad_vs, fs.c_str(), ""));
  }
  else
  {
    context->GetShaderCache()->ReadyShaderProgram(q->Program);
  }
  return q->Program ? q.get() : nullptr;
}

void QuadCache::Release(vtkWindow* w, bool contextLost)
{
  for (auto& q : this->Quads)
  {
    if (contextLost)
    {
      q.second.release(); // releasing would make the dead context current
    }
    else
    {
      q.second->ReleaseGraphicsResources(w);
    }
  }
  this->Quads.clear();
}
}
}
