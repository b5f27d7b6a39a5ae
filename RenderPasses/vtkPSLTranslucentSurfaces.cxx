// SPDX-License-Identifier: BSD-3-Clause
#include "vtkPSLTranslucentSurfaces.h"

#include "vtkActor.h"
#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkCompositePolyDataMapper2.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLFramebufferObject.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLState.h"
#include "vtkPSLGLUtilities.h"
#include "vtkPolyData.h"
#include "vtkProperty.h"
#include "vtkRenderState.h"
#include "vtkRenderer.h"
#include "vtkShaderProgram.h"
#include "vtkShaderProperty.h"
#include "vtkSmartPointer.h"
#include "vtkTextureObject.h"
#include "vtkWeakPointer.h"
#include "vtk_glew.h"

#include "psl_skin_fs.h"

#include <algorithm>
#include <map>

namespace {
// the skin's declarations, before VTK's own (//VTK::CustomUniforms::Dec is kept for them)
const char* SkinDeclarations = "//VTK::CustomUniforms::Dec\n"
                               "uniform sampler2D pslImage;\n"
                               "uniform sampler2D pslDepth;\n"
                               "uniform int pslUseImage;\n"
                               "uniform float pslDepthTolerance;\n";
// the nearest layer's depth (the projection's draw) and a skin fragment's (its mapper's) differ
// by rounding only; a wider tolerance takes a second layer close behind the first (a rim, a
// silhouette) for the nearest one (measured in docs/drop-in.md)
const float DepthTolerance = 1e-6f;
}

struct vtkPSLTranslucentSurfaces::vtkInternals
{
  struct Skin
  {
    vtkSmartPointer<vtkActor> Actor;
    vtkSmartPointer<vtkCompositePolyDataMapper2> Mapper;
    vtkWeakPointer<vtkMapper> Source; // the mapper whose settings were copied, at Copied
    vtkMTimeType Copied = 0;
  };
  std::map<vtkActor*, Skin> Skins;
  std::vector<vtkActor*> OpaqueSkins;
  std::vector<vtkProp*> TranslucentSkins;
  vtkWeakPointer<vtkOpenGLRenderWindow> Context;
  vtkNew<vtkTextureObject> Color;
  vtkNew<vtkTextureObject> Depth;
  vtkNew<vtkOpenGLFramebufferObject> FBO;
  vtkNew<vtkCallbackCommand> Uniforms; // sets the skins' uniforms when their shader is bound
  int Size[2] = { 0, 0 };
  bool Bound = false;   // the image is the draw framebuffer
  bool InUse = false;   // the textures are active for the skins
  bool WithLIC = false; // the skins take the LIC image's colour

  static void SetUniforms(vtkObject*, unsigned long, void* clientData, void* callData)
  {
    auto* self = static_cast<vtkInternals*>(clientData);
    auto* program = static_cast<vtkShaderProgram*>(callData);
    if (!program || !program->IsUniformUsed("pslUseImage"))
    {
      return;
    }
    const bool use = self->InUse && self->WithLIC;
    program->SetUniformi("pslUseImage", use ? 1 : 0);
    program->SetUniformf("pslDepthTolerance", DepthTolerance);
    if (use)
    {
      program->SetUniformi("pslImage", self->Color->GetTextureUnit());
      program->SetUniformi("pslDepth", self->Depth->GetTextureUnit());
    }
  }

  bool Allocate(vtkOpenGLRenderWindow* context, int w, int h)
  {
    if (this->Context == context && this->Size[0] == w && this->Size[1] == h)
    {
      return true;
    }
    this->Context = context;
    psl::gl::SetUpTexture(this->Color, context, false);
    psl::gl::SetUpTexture(this->Depth, context, false);
    bool ok = this->Color->Allocate2D(w, h, 4, VTK_UNSIGNED_CHAR);
    ok = ok && this->Depth->AllocateDepth(w, h, vtkTextureObject::Float32);
    if (ok)
    {
      this->FBO->SetContext(context);
      vtkOpenGLState* st = context->GetState();
      st->PushFramebufferBindings();
      ok = psl::gl::AttachTargets(this->FBO, { this->Color }, this->Depth);
      st->PopFramebufferBindings();
    }
    this->Size[0] = ok ? w : 0;
    this->Size[1] = ok ? h : 0;
    return ok;
  }
};

vtkStandardNewMacro(vtkPSLTranslucentSurfaces);

//------------------------------------------------------------------------------
vtkPSLTranslucentSurfaces::vtkPSLTranslucentSurfaces()
  : Internals(new vtkInternals)
{
  this->Internals->Uniforms->SetClientData(this->Internals.get());
  this->Internals->Uniforms->SetCallback(&vtkInternals::SetUniforms);
}
vtkPSLTranslucentSurfaces::~vtkPSLTranslucentSurfaces() = default;

//------------------------------------------------------------------------------
bool vtkPSLTranslucentSurfaces::IsTranslucent(vtkActor* actor)
{
  return actor && actor->GetVisibility() && actor->GetProperty()->GetOpacity() < 1.0;
}

//------------------------------------------------------------------------------
bool vtkPSLTranslucentSurfaces::HasTranslucentProps(const vtkRenderState* s)
{
  for (int k = 0; k < s->GetPropArrayCount(); ++k)
  {
    if (s->GetPropArray()[k]->HasTranslucentPolygonalGeometry())
    {
      return true;
    }
  }
  return false;
}

//------------------------------------------------------------------------------
void vtkPSLTranslucentSurfaces::BeginFrame(bool active)
{
  this->Active = active;
  this->Internals->OpaqueSkins.clear();
  this->Internals->TranslucentSkins.clear();
}

//------------------------------------------------------------------------------
vtkActor* vtkPSLTranslucentSurfaces::SkinOf(vtkActor* actor, vtkPolyData* surface)
{
  vtkInternals::Skin& s = this->Internals->Skins[actor];
  auto* src = vtkMapper::SafeDownCast(actor->GetMapper());
  if (!s.Actor)
  {
    s.Mapper = vtkSmartPointer<vtkCompositePolyDataMapper2>::New();
    s.Mapper->AddObserver(vtkCommand::UpdateShaderEvent, this->Internals->Uniforms);
    s.Actor = vtkSmartPointer<vtkActor>::New();
    s.Actor->SetMapper(s.Mapper);
    vtkShaderProperty* sp = s.Actor->GetShaderProperty();
    sp->AddFragmentShaderReplacement("//VTK::CustomUniforms::Dec", true, SkinDeclarations, false);
    sp->AddFragmentShaderReplacement(
      "//VTK::TCoord::Impl", true, std::string("//VTK::TCoord::Impl\n") + psl_skin_fs, false);
  }
  if (src && (s.Source != src || s.Copied < src->GetMTime() ||
               s.Mapper->GetInputDataObject(0, 0) != surface))
  {
    // vtkMapper's part (the colouring: lookup table, scalar mode and array, colour mode, range,
    // interpolation before mapping, coincident topology); the input is the LIC surface
    s.Mapper->vtkMapper::ShallowCopy(src);
    s.Mapper->SetInputDataObject(0, surface);
    s.Source = src;
    s.Copied = src->GetMTime();
  }
  s.Actor->SetProperty(actor->GetProperty());
  s.Actor->SetBackfaceProperty(actor->GetBackfaceProperty());
  s.Actor->SetTexture(actor->GetTexture());
  s.Actor->SetUserMatrix(actor->GetMatrix());
  if (IsTranslucent(actor))
  {
    this->Internals->TranslucentSkins.push_back(s.Actor);
  }
  else
  {
    this->Internals->OpaqueSkins.push_back(s.Actor);
  }
  return s.Actor;
}

//------------------------------------------------------------------------------
bool vtkPSLTranslucentSurfaces::BeginImage(
  vtkOpenGLRenderWindow* context, vtkRenderer* ren, std::string& error)
{
  vtkInternals& I = *this->Internals;
  int w = 0, h = 0, x0 = 0, y0 = 0;
  ren->GetTiledSizeAndOrigin(&w, &h, &x0, &y0);
  const int* size = context->GetSize();
  const int iw = std::max(size[0], x0 + w), ih = std::max(size[1], y0 + h);
  if (!I.Allocate(context, iw, ih))
  {
    error = "the LIC image of the translucent surfaces (" + std::to_string(iw) + "x" +
            std::to_string(ih) + ") could not be allocated";
    return false;
  }
  vtkOpenGLState* st = context->GetState();
  st->PushFramebufferBindings();
  I.FBO->Bind();
  I.FBO->ActivateDrawBuffers(1);
  const float zero[4] = { 0, 0, 0, 0 }, far = 1.0f;
  vtkOpenGLState::ScopedglEnableDisable scissor(st, GL_SCISSOR_TEST);
  st->vtkglDisable(GL_SCISSOR_TEST);
  vtkOpenGLState::ScopedglDepthMask mask(st);
  st->vtkglDepthMask(GL_TRUE);
  glClearBufferfv(GL_COLOR, 0, zero);
  glClearBufferfv(GL_DEPTH, 0, &far);
  I.Bound = true;
  return true;
}

//------------------------------------------------------------------------------
void vtkPSLTranslucentSurfaces::EndImage()
{
  if (this->Internals->Bound)
  {
    this->Internals->Context->GetState()->PopFramebufferBindings();
    this->Internals->Bound = false;
  }
}

//------------------------------------------------------------------------------
void vtkPSLTranslucentSurfaces::GetImageSize(int size[2]) const
{
  size[0] = this->Internals->Size[0];
  size[1] = this->Internals->Size[1];
}

//------------------------------------------------------------------------------
void vtkPSLTranslucentSurfaces::ReadImage(
  std::vector<unsigned char>& rgba, std::vector<float>& depth)
{
  vtkInternals& I = *this->Internals;
  const int w = I.Size[0], h = I.Size[1];
  rgba.resize(static_cast<std::size_t>(4) * w * h);
  depth.resize(static_cast<std::size_t>(w) * h);
  if (!I.Context || w == 0)
  {
    return;
  }
  vtkOpenGLState* st = I.Context->GetState();
  st->PushReadFramebufferBinding();
  I.FBO->Bind(GL_READ_FRAMEBUFFER);
  vtkOpenGLFramebufferObject* fbo = I.FBO;
  psl::gl::ReadRows(w, 0, h,
    { { [fbo]() { fbo->ActivateReadBuffer(0); }, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data() },
      { []() {}, GL_DEPTH_COMPONENT, GL_FLOAT, depth.data() } });
  st->PopReadFramebufferBinding();
}

//------------------------------------------------------------------------------
bool vtkPSLTranslucentSurfaces::WriteImage(vtkOpenGLRenderWindow* context, int w, int h,
  const std::vector<unsigned char>& rgba, const std::vector<float>& depth)
{
  vtkInternals& I = *this->Internals;
  const std::size_t n = static_cast<std::size_t>(w) * h;
  if (rgba.size() != 4 * n || depth.size() != n || !I.Allocate(context, w, h))
  {
    return false;
  }
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  I.Color->Bind();
  glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
  I.Depth->Bind();
  glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, w, h, GL_DEPTH_COMPONENT, GL_FLOAT, depth.data());
  glBindTexture(GL_TEXTURE_2D, 0);
  return true;
}

//------------------------------------------------------------------------------
int vtkPSLTranslucentSurfaces::DrawOpaqueSkins(vtkRenderer* ren, bool withLIC)
{
  vtkInternals& I = *this->Internals;
  I.WithLIC = withLIC && I.Size[0] > 0;
  if (I.WithLIC)
  {
    I.Color->Activate();
    I.Depth->Activate();
  }
  I.InUse = true;
  int drawn = 0;
  for (vtkActor* skin : I.OpaqueSkins)
  {
    drawn += skin->RenderOpaqueGeometry(ren) > 0 ? 1 : 0;
  }
  return drawn;
}

//------------------------------------------------------------------------------
void vtkPSLTranslucentSurfaces::Finish()
{
  vtkInternals& I = *this->Internals;
  if (I.InUse && I.WithLIC)
  {
    I.Depth->Deactivate();
    I.Color->Deactivate();
  }
  I.InUse = false;
}

//------------------------------------------------------------------------------
const std::vector<vtkProp*>& vtkPSLTranslucentSurfaces::GetTranslucentSkins() const
{
  return this->Internals->TranslucentSkins;
}

//------------------------------------------------------------------------------
void vtkPSLTranslucentSurfaces::Forget(vtkProp* actor)
{
  if (actor)
  {
    this->Internals->Skins.erase(static_cast<vtkActor*>(actor));
  }
  else
  {
    this->Internals->Skins.clear();
  }
}

//------------------------------------------------------------------------------
void vtkPSLTranslucentSurfaces::ReleaseGraphicsResources(vtkWindow* w, bool contextLost)
{
  vtkInternals& I = *this->Internals;
  I.Size[0] = I.Size[1] = 0;
  I.Context = nullptr;
  if (contextLost)
  {
    return;
  }
  for (auto& kv : I.Skins)
  {
    kv.second.Actor->ReleaseGraphicsResources(w);
  }
  I.Color->ReleaseGraphicsResources(w);
  I.Depth->ReleaseGraphicsResources(w);
  I.FBO->ReleaseGraphicsResources(w);
}

//------------------------------------------------------------------------------
void vtkPSLTranslucentSurfaces::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Active: " << this->Active << "\n";
  os << indent << "Skins: " << this->Internals->Skins.size() << "\n";
  os << indent << "LIC image: " << this->Internals->Size[0] << "x" << this->Internals->Size[1]
     << "\n";
}
