// SPDX-License-Identifier: BSD-3-Clause
#include "vtkPSLProjectionStage.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkCommand.h"
#include "vtkFloatArray.h"
#include "vtkMatrix3x3.h"
#include "vtkMatrix4x4.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLBufferObject.h"
#include "vtkOpenGLFramebufferObject.h"
#include "vtkOpenGLPolyDataMapper.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLShaderCache.h"
#include "vtkOpenGLShaderProperty.h"
#include "vtkOpenGLVertexArrayObject.h"
#include "vtkOpenGLVertexBufferObject.h"
#include "vtkPSLColorVectors.h"
#include "vtkPSLGLUtilities.h"
#include "vtkPSLSurfaceGeometry.h"
#include "vtkPSLSurfaceInput.h"
#include "vtkPSLVectorMapper.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkProperty.h"
#include "vtkRenderer.h"
#include "vtkShaderProgram.h"
#include "vtkTextureObject.h"

#include "psl_contrast.h"
#include "psl_field.h"

#include "psl_image_velocity.h"
#include "psl_projection_fs.h"
#include "psl_projection_vs.h"
#include "psl_vector_volume.h"
#include "psl_vectors_fs.h"
#include "psl_vectors_vs.h"

#include <algorithm>
#include <string>
#include <utility>

namespace {

using Volume = vtkPSLSurfaceGeometry::Volume;

// Set the vector volume's uniforms (psl_vector_volume.glsl) of `program` for volume `vt` (its
// texture active), or for none: zero vectors (the sample position is outside any volume).
void SetVolumeUniforms(vtkShaderProgram* program, const Volume* vt, bool bricked)
{
  if (bricked && vt)
  {
    float lo[3], hi[3], last[3];
    for (int c = 0; c < 3; ++c)
    {
      lo[c] = static_cast<float>(vt->Own[2 * c]);
      hi[c] = static_cast<float>(vt->Own[2 * c + 1]);
      last[c] = vt->Last[c] ? 1.0f : 0.0f;
    }
    program->SetUniform3f("pslOwnLo", lo);
    program->SetUniform3f("pslOwnHi", hi);
    program->SetUniform3f("pslOwnLast", last);
  }
  if (vt && vt->Valid)
  {
    program->SetUniformi("pslVolumeTex", vt->Tex->GetTextureUnit());
    program->SetUniform3f("pslVolumeOrigin", vt->Origin);
    program->SetUniform3f("pslVolumeInvSpacing", vt->InvSpacing);
    program->SetUniform3f("pslVolumeDims", vt->Dims);
    return;
  }
  const double far[3] = { 1e30, 1e30, 1e30 };
  const double one3[3] = { 1, 1, 1 };
  program->SetUniform3f("pslVolumeOrigin", far);
  program->SetUniform3f("pslVolumeInvSpacing", one3);
  program->SetUniform3f("pslVolumeDims", one3);
}

// Volume v of the frame (its texture activated when valid), or null when the frame has none.
Volume* ActivateVolume(const vtkPSLProjectionStage::Request& r, std::size_t v)
{
  Volume* vt = v < r.Volumes ? &r.Geometry->GetVolume(v) : nullptr;
  if (vt && vt->Valid)
  {
    vt->Tex->Activate();
  }
  return vt;
}

void DeactivateVolume(Volume* vt)
{
  if (vt && vt->Valid)
  {
    vt->Tex->Deactivate();
  }
}

// The uniforms of a surface's vector mapper (psl_vectors_*.glsl), set when its shader is bound.
class VectorUniforms : public vtkCommand
{
public:
  static VectorUniforms* New() { return new VectorUniforms; }
  float MCVC[16] = {};
  float MCWC[16] = {};
  float WCVC[16] = {};
  float NormalMCVC[9] = {};
  float VCDC[16] = {};
  float Viewport[2] = { 1, 1 };
  int Normalize = 1;
  float MaxMagnitude = 1;
  int MaskOnSurface = 1;
  int MaskByArray = 0;
  int FlatNormals = 0; // the surface has no point normals
  float MaskThreshold = 0;
  bool VolumeMode = false, Bricked = false;
  const Volume* Vol = nullptr; // the volume of this draw (volume mode)
  void Execute(vtkObject*, unsigned long, void* callData) override
  {
    auto* program = static_cast<vtkShaderProgram*>(callData);
    program->SetUniformMatrix4x4("pslMCVC", this->MCVC);
    program->SetUniformMatrix4x4("pslMCWC", this->MCWC);
    program->SetUniformMatrix3x3("pslNormalMCVC", this->NormalMCVC);
    program->SetUniformMatrix4x4("pslVCDC", this->VCDC);
    program->SetUniform2f("pslViewport", this->Viewport);
    program->SetUniformi("pslNormalize", this->Normalize);
    program->SetUniformf("pslMaxMagnitude", this->MaxMagnitude);
    program->SetUniformi("pslMaskOnSurface", this->MaskOnSurface);
    program->SetUniformf("pslMaskThreshold", this->MaskThreshold);
    program->SetUniformi("pslMaskByArray", this->MaskByArray);
    program->SetUniformi("pslFlatNormals", this->FlatNormals);
    if (this->VolumeMode)
    {
      program->SetUniformMatrix4x4("pslWCVC", this->WCVC);
      SetVolumeUniforms(program, this->Vol, this->Bricked);
    }
  }
};

// A shader source with its "//PSL::ImageVelocity" and "//PSL::VectorVolume" lines replaced by
// psl_image_velocity.glsl and psl_vector_volume.glsl.
std::string WithSharedParts(const char* source)
{
  std::string s(source);
  for (const auto& part : { std::make_pair(std::string("//PSL::ImageVelocity"), psl_image_velocity),
         std::make_pair(std::string("//PSL::VectorVolume"), psl_vector_volume) })
  {
    const std::size_t at = s.find(part.first);
    if (at != std::string::npos)
    {
      s.replace(at, part.first.size(), part.second);
    }
  }
  return s;
}

// The "//PSL::Dec" and "//PSL::Impl" parts of a replacement source.
std::string Part(const char* source, bool impl)
{
  const std::string s = WithSharedParts(source), mark = "//PSL::Impl";
  const std::size_t at = s.find(mark);
  return impl ? s.substr(at + mark.size()) : s.substr(0, at);
}

// The shader variants of the vector mapper: point vectors, a vector volume, a rank's bricks.
enum VectorVariant
{
  PointVectors = 0,
  VolumeVectors = 1,
  BrickVectors = 2
};

// A mapper for the vector draws: a vtkOpenGLPolyDataMapper with the stage's vertex attributes
// mapped and positions as given (not shifted and scaled by each piece's own bounds: a distributed
// surface's pieces must rasterise exactly as the whole surface does), drawn by a new actor, its
// uniforms set by `uniforms`.
vtkSmartPointer<vtkActor> NewVectorActor(vtkCommand* uniforms)
{
  vtkNew<vtkPSLVectorMapper> mapper;
  mapper->SetVBOShiftScaleMethod(vtkOpenGLVertexBufferObject::DISABLE_SHIFT_SCALE);
  mapper->MapDataArrayToVertexAttribute(
    "pslVectorMC", "pslVectors", vtkDataObject::FIELD_ASSOCIATION_POINTS, -1);
  mapper->MapDataArrayToVertexAttribute(
    "pslNormalMC", "pslNormals", vtkDataObject::FIELD_ASSOCIATION_POINTS, -1);
  mapper->MapDataArrayToVertexAttribute(
    "pslMaskMC", "pslMask", vtkDataObject::FIELD_ASSOCIATION_POINTS, -1);
  mapper->AddObserver(vtkCommand::UpdateShaderEvent, uniforms);
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  return actor;
}

// The projection's shader replacements (psl_vectors_*.glsl) of shader variant `variant` on
// `actor`. Without colours they replace the mapper's lighting; with colours (one draw) they
// follow VTK's colouring and lighting, whose colour they move to the colour target.
void SetVectorReplacements(vtkActor* actor, int variant, bool withColors)
{
  auto* sp = vtkOpenGLShaderProperty::SafeDownCast(actor->GetShaderProperty());
  sp->ClearAllShaderReplacements();
  const std::string defines = std::string("#define PSL_VECTOR_VOLUME ") +
                              (variant != PointVectors ? "1" : "0") + "\n#define PSL_BRICKED " +
                              (variant == BrickVectors ? "1" : "0") + "\n#define PSL_WITH_COLORS " +
                              (withColors ? "1" : "0") + "\n";
  sp->AddVertexShaderReplacement(
    "//VTK::Normal::Dec", true, "//VTK::Normal::Dec\n" + Part(psl_vectors_vs, false), false);
  sp->AddVertexShaderReplacement(
    "//VTK::Normal::Impl", true, "//VTK::Normal::Impl\n" + Part(psl_vectors_vs, true), false);
  sp->AddFragmentShaderReplacement("//VTK::Normal::Dec", true,
    "//VTK::Normal::Dec\n" + defines + Part(psl_vectors_fs, false), false);
  if (withColors)
  {
    // after the colour is final (textures applied, transparent fragments discarded)
    sp->AddFragmentShaderReplacement(
      "//VTK::Picking::Impl", true, "//VTK::Picking::Impl\n" + Part(psl_vectors_fs, true), false);
  }
  else
  {
    sp->AddFragmentShaderReplacement("//VTK::Light::Impl", true, Part(psl_vectors_fs, true), false);
  }
}

// The vector mapper of `slot` (created with `uniforms` when missing, `created` then true), its
// replacements those of `variant` (replaced when it changes), its input `input`.
vtkActor* PrepareSlot(vtkSmartPointer<vtkActor>& slot, int& slotVariant, int variant,
  bool withColors, vtkPolyData* input, vtkCommand* uniforms, bool& created)
{
  created = !slot;
  if (created)
  {
    slot = NewVectorActor(uniforms);
  }
  if (slotVariant != variant)
  {
    SetVectorReplacements(slot, variant, withColors);
    slotVariant = variant;
  }
  vtkMapper* mapper = slot->GetMapper();
  if (mapper->GetInputDataObject(0, 0) != input)
  {
    mapper->SetInputDataObject(0, input);
  }
  return slot;
}

// The actor that draws a surface's image-space vectors: a vtkOpenGLPolyDataMapper of the
// surface's VectorInput, its lighting replaced by the projection of the shader variant
// `variant`.
vtkActor* PrepareVectorMapper(vtkPSLSurfaceGeometry::Surface& g, int variant)
{
  if (!g.VectorUniforms)
  {
    g.VectorUniforms = vtkSmartPointer<VectorUniforms>::New();
  }
  bool created = false;
  vtkActor* drawn = PrepareSlot(
    g.VectorActor, g.VectorVariant, variant, false, g.VectorInput, g.VectorUniforms, created);
  if (created)
  {
    drawn->GetMapper()->ScalarVisibilityOff();
    drawn->GetProperty()->LightingOff(); // the vectors replace the lighting
  }
  return drawn;
}

// The actor that draws a surface's colours and vectors in one draw (vtkPSLColorVectors.h): its
// mapper's colouring and its property those of `actor`, whose LIC surface is `surface`.
vtkActor* PrepareOneDrawMapper(
  vtkPSLSurfaceGeometry::Surface& g, vtkActor* actor, vtkPolyData* surface, int variant)
{
  if (!g.VectorUniforms)
  {
    g.VectorUniforms = vtkSmartPointer<VectorUniforms>::New();
  }
  bool created = false;
  vtkActor* drawn = PrepareSlot(g.ColorVectorActor, g.ColorVectorVariant, variant, true,
    psl::onedraw::ColorVectorInput(g, surface), g.VectorUniforms, created);
  psl::onedraw::MirrorColoring(actor, drawn);
  // the position and normal that VTK's lit shader interpolates anyway (vtkPSLVectorMapper.h);
  // the normal only while the stage's normals are the surface's own
  auto* mapper = static_cast<vtkPSLVectorMapper*>(drawn->GetMapper());
  if (created)
  {
    mapper->ShareViewVaryingsOn();
  }
  mapper->SetShareNormals(g.NormalsFromInput);
  return drawn;
}

// The normal matrix (inverse transpose of the model-view's 3x3), column-major.
void NormalMatrix(vtkMatrix4x4* mcvc, float out[9])
{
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
  for (int c = 0; c < 3; ++c)
  {
    for (int r = 0; r < 3; ++r)
    {
      out[c * 3 + r] = static_cast<float>(nm->GetElement(r, c));
    }
  }
}

// Draw the runs of a surface's chunks that pass `wanted`; returns the triangles drawn.
template<typename Wanted>
std::size_t DrawChunks(const vtkPSLSurfaceGeometry::Surface& g, Wanted wanted)
{
  const std::size_t nc = g.ChunkBounds.size();
  const std::size_t per = 3 * vtkPSLSurfaceGeometry::Surface::ChunkTriangles;
  std::size_t drawn = 0;
  for (std::size_t k = 0; k < nc;)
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
    const std::size_t first = k * per;
    const std::size_t last = std::min(static_cast<std::size_t>(g.IndexCount), e * per);
    glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(last - first), GL_UNSIGNED_INT,
      reinterpret_cast<const void*>(first * sizeof(unsigned int)));
    drawn += (last - first) / 3;
    k = e;
  }
  return drawn;
}
}

vtkStandardNewMacro(vtkPSLProjectionStage);

//------------------------------------------------------------------------------
vtkPSLProjectionStage::vtkPSLProjectionStage() = default;
vtkPSLProjectionStage::~vtkPSLProjectionStage() = default;

//------------------------------------------------------------------------------
bool vtkPSLProjectionStage::Allocate(vtkOpenGLRenderWindow* context, int w, int h, int maxH)
{
  if (this->Allocated && this->Context == context && this->Size[0] == w && h <= this->Size[1])
  {
    return true; // never shrunk: at most the viewport, and a bricked frame alternates sizes
  }
  this->Context = context;
  h = std::max(h, std::min(maxH, h + h / 8 + 16));
  psl::gl::SetUpTexture(this->VectorTex, context, true);
  psl::gl::SetUpTexture(this->ColorTex, context, false);
  psl::gl::SetUpTexture(this->DepthTex, context, false);
  psl::gl::SetUpTexture(this->ColorDepthTex, context, false);
  bool ok = this->VectorTex->Allocate2D(w, h, 2, VTK_FLOAT);
  ok = ok && this->ColorTex->Allocate2D(w, h, 4, VTK_UNSIGNED_CHAR);
  ok = ok && this->DepthTex->AllocateDepth(w, h, vtkTextureObject::Float32);
  ok = ok && this->ColorDepthTex->AllocateDepth(w, h, vtkTextureObject::Float32);
  if (!ok)
  {
    this->Allocated = false;
    return false;
  }
  this->ProjectionFBO->SetContext(context);
  this->ColorFBO->SetContext(context);
  vtkOpenGLState* st = context->GetState();
  st->PushFramebufferBindings();
  ok = psl::gl::AttachTargets(
    this->ProjectionFBO, { this->VectorTex, this->ColorTex }, this->DepthTex);
  ok = psl::gl::AttachTargets(this->ColorFBO, { this->ColorTex }, this->ColorDepthTex) && ok;
  st->PopFramebufferBindings();
  this->Allocated = ok;
  this->Size[0] = w;
  this->Size[1] = h;
  return ok;
}

//------------------------------------------------------------------------------
void vtkPSLProjectionStage::BindTargets()
{
  vtkOpenGLState* st = this->Context->GetState();
  this->ProjectionFBO->Bind();
  this->ProjectionFBO->ActivateDrawBuffers(1); // the vectors (the colours: DrawColors())
  st->vtkglDisable(GL_SCISSOR_TEST);
  st->vtkglDisable(GL_BLEND);
  st->vtkglDisable(GL_CULL_FACE);
  st->vtkglEnable(GL_DEPTH_TEST);
}

//------------------------------------------------------------------------------
bool vtkPSLProjectionStage::Project(
  const Request& r, std::size_t& triangles, int& props, std::string& error)
{
  triangles = 0;
  props = 0;
  vtkOpenGLState* st = this->Context->GetState();
  const int w = r.Width, fh = r.RowEnd - r.RowBegin;
  psl::gl::SavedState saved(st);
  st->PushFramebufferBindings();
  // (the colours of a two-draw frame are where DrawColors() drew them)
  const bool whole = r.OneDraw ? this->DrawsAtWholeViewport(r, false) : this->WholeColors;
  const int y0 = whole ? r.RowBegin : 0;
  this->BindTargets();
  vtkOpenGLFramebufferObject* fbo = whole ? this->WholeProjectionFBO : this->ProjectionFBO;
  fbo->Bind();
  st->vtkglViewport(0, 0, w, fh);
  st->vtkglDepthFunc(GL_LESS);
  st->vtkglDepthMask(GL_TRUE);
  // the vectors into attachment 0; each fragment's mask flag (psl_mask.h) into the alpha of the
  // colours (attachment 1, drawn by DrawColors() before), whose RGB is kept: only the vectors and
  // the depth are cleared (the stripe's rows of the whole targets)
  fbo->ActivateDrawBuffers(2);
  st->vtkglScissor(0, y0, w, fh);
  st->vtkglEnable(GL_SCISSOR_TEST);
  const float zero[4] = { 0, 0, 0, 0 }, far = 1.0f;
  glClearBufferfv(GL_COLOR, 0, zero);
  glClearBufferfv(GL_DEPTH, 0, &far);
  if (r.OneDraw)
  {
    glClearBufferfv(GL_COLOR, 1, zero); // the colours are drawn here too
  }
  else
  {
    glColorMaski(1, GL_FALSE, GL_FALSE, GL_FALSE, GL_TRUE);
  }
  int cx = 0, cw = 0;
  r.Columns(cx, cw);
  st->vtkglScissor(cx, y0, cw, fh); // (after the clears: the other columns stay uncovered)
  const bool own =
    r.Path == Request::DrawPath::Own || (r.Path == Request::DrawPath::Auto && r.BricksOnly);
  bool ok = true;
  if (!own)
  {
    this->ProjectByMappers(r, whole, triangles, props);
  }
  else
  {
    ok = this->ProjectOwn(r, triangles, props, error);
  }
  glColorMaski(1, GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  if (whole)
  {
    this->CopyStripeRows(r);
  }
  this->WholeColors = false;
  st->PopFramebufferBindings();
  return ok;
}

//------------------------------------------------------------------------------
bool vtkPSLProjectionStage::ProjectOwn(
  const Request& r, std::size_t& triangles, int& props, std::string& error)
{
  // the stage's own shader and buffers (bricks; any field with DrawPath::Own),
  // into the bound and cleared targets, with a frustum restricted to the projected rows
  float wcvcF[16], vcdcF[16];
  vtkNew<vtkMatrix4x4> vcdc;
  psl::gl::FrameMatrices(r.Renderer, r.Height, r.RowBegin, r.RowEnd, vcdc, wcvcF, vcdcF);
  vtkMatrix4x4* wcvc = r.Renderer->GetActiveCamera()->GetModelViewTransformMatrix();
  const int w = r.Width, fh = r.RowEnd - r.RowBegin;
  vtkOpenGLState* st = this->Context->GetState();
  const std::string defines = std::string("#define PSL_VECTOR_VOLUME ") +
                              (r.VolumeMode ? "1" : "0") + "\n#define PSL_NORMALIZE " +
                              (r.Normalize ? "1" : "0") + "\n#define PSL_BRICKED " +
                              (r.BricksOnly ? "1" : "0") + "\n";
  vtkShaderProgram* proj = this->Context->GetShaderCache()->ReadyShaderProgram(psl_projection_vs,
    psl::gl::WithDefines(WithSharedParts(psl_projection_fs).c_str(), defines).c_str(), "");
  if (!proj)
  {
    error = "the projection shader did not compile";
    return false;
  }
  if (proj != this->VAOProgram)
  {
    // a VAO holds the attribute locations of one program (the brick projection has its own)
    this->VAO->ShaderProgramChanged();
    this->VAOProgram = proj;
  }
  this->VAO->Bind();
  const float vpSize[2] = { static_cast<float>(w), static_cast<float>(fh) };
  const float one2[2] = { 1.0f, 1.0f };
  proj->SetUniformMatrix4x4("WCVC", wcvcF);
  proj->SetUniformMatrix4x4("VCDC", vcdcF);
  proj->SetUniform2f("viewportSize", vpSize);
  proj->SetUniform2f("projScale", one2);
  proj->SetUniformf("maxMagnitude", static_cast<float>(r.MaxMagnitude));
  proj->SetUniformi("pslMaskOnSurface", r.MaskOnSurface ? 1 : 0);
  proj->SetUniformf("pslMaskThreshold", static_cast<float>(r.MaskThreshold));
  // one pass per volume: VectorVolume, or each of this rank's bricks, whose fragments only it
  // projects (half-open bounds); none with point vectors
  const std::size_t passes = r.BricksOnly ? r.Volumes : 1;
  for (vtkActor* actor : *r.Actors)
  {
    vtkPSLSurfaceGeometry::Surface& g = r.Geometry->Build(actor, r.VolumeMode, r.VectorArray);
    if (g.IndexCount == 0)
    {
      continue;
    }
    vtkMatrix4x4* mcwc = actor->GetMatrix();
    float mcwcF[16], nmF[9];
    psl::gl::ToGL(mcwc, mcwcF);
    vtkNew<vtkMatrix4x4> mcvc, mcdc;
    vtkMatrix4x4::Multiply4x4(wcvc, mcwc, mcvc);
    vtkMatrix4x4::Multiply4x4(vcdc, mcvc, mcdc);
    NormalMatrix(mcvc, nmF);
    proj->SetUniformMatrix4x4("MCWC", mcwcF);
    proj->SetUniformMatrix3x3("normalMCVC", nmF);
    proj->SetUniformi("flatNormals", g.NormalsFromInput ? 0 : 1);
    const int stride = 3 * sizeof(float);
    // (an attribute the shader does not read, as the vectors with a vector volume, is left out)
    for (auto& a : { std::make_pair("vertexMC", g.Points.GetPointer()),
           std::make_pair("normalMC", g.Normals.GetPointer()),
           std::make_pair("vectorMC", g.Vectors.GetPointer()) })
    {
      if (proj->IsAttributeUsed(a.first))
      {
        this->VAO->AddAttributeArray(proj, a.second, a.first, 0, stride, VTK_FLOAT, 3, false);
      }
    }
    g.Indices->Bind();
    for (std::size_t v = 0; v < passes; ++v)
    {
      Volume* bound = ActivateVolume(r, v);
      if (r.VolumeMode)
      {
        SetVolumeUniforms(proj, bound, r.BricksOnly);
      }
      // the chunks that can reach the projected rows (bricked: and lie inside the brick)
      const double* own = r.BricksOnly ? r.Geometry->GetVolume(v).Own : nullptr;
      triangles += DrawChunks(g, [&](std::size_t c) {
        return g.ChunkVisible(c, mcdc->GetData()) &&
               (!own || g.ChunkInBox(c, mcwc->GetData(), own));
      });
      DeactivateVolume(bound);
    }
    ++props;
  }
  this->VAO->Release();
  glBindBuffer(GL_ARRAY_BUFFER, 0);
  return true;
}

//------------------------------------------------------------------------------
void vtkPSLProjectionStage::ProjectByMappers(
  const Request& r, bool whole, std::size_t& triangles, int& props)
{
  // the projected rows of the whole viewport's image, as DrawColors() draws them (so a stripe's
  // pixels are the whole image's): in the whole targets, or (without them) with the viewport
  // shifted by the stripe's offset; vtkOpenGLPolyDataMapper draws each surface's triangles
  vtkOpenGLState* st = this->Context->GetState();
  st->vtkglViewport(0, whole ? 0 : -r.RowBegin, r.Width, r.Height);
  int cx = 0, cw = 0;
  r.Columns(cx, cw);
  st->vtkglScissor(cx, whole ? r.RowBegin : 0, cw, r.RowEnd - r.RowBegin);
  st->vtkglEnable(GL_SCISSOR_TEST);
  st->vtkglEnable(GL_DEPTH_TEST);
  st->vtkglDisable(GL_BLEND);
  vtkCamera* cam = r.Renderer->GetActiveCamera();
  float vcdc[16];
  psl::gl::ToGL(cam->GetProjectionTransformMatrix(r.Renderer->GetTiledAspectRatio(), -1, 1), vcdc);
  vtkMatrix4x4* wcvc = cam->GetModelViewTransformMatrix();
  const int variant = !r.VolumeMode ? PointVectors : r.BricksOnly ? BrickVectors : VolumeVectors;
  // one draw per volume: VectorVolume, or each of this rank's bricks (whose fragments only it
  // projects); one with point vectors
  const std::size_t passes = r.BricksOnly ? r.Volumes : 1;
  for (vtkActor* actor : *r.Actors)
  {
    vtkPSLSurfaceGeometry::Surface& g = r.Geometry->Build(actor, r.VolumeMode, r.VectorArray);
    if (g.IndexCount == 0 || !g.VectorInput)
    {
      continue;
    }
    vtkActor* drawn =
      r.OneDraw ? PrepareOneDrawMapper(g, actor, r.Geometry->GetInput()->SurfaceOf(actor), variant)
                : PrepareVectorMapper(g, variant);
    auto* u = static_cast<VectorUniforms*>(g.VectorUniforms.GetPointer());
    vtkNew<vtkMatrix4x4> mcvc;
    vtkMatrix4x4::Multiply4x4(wcvc, actor->GetMatrix(), mcvc);
    psl::gl::ToGL(mcvc, u->MCVC);
    psl::gl::ToGL(actor->GetMatrix(), u->MCWC);
    psl::gl::ToGL(wcvc, u->WCVC);
    NormalMatrix(mcvc, u->NormalMCVC);
    std::copy(vcdc, vcdc + 16, u->VCDC);
    u->Viewport[0] = static_cast<float>(r.Width);
    u->Viewport[1] = static_cast<float>(r.Height);
    u->Normalize = r.Normalize ? 1 : 0;
    u->MaxMagnitude = static_cast<float>(r.MaxMagnitude);
    u->MaskOnSurface = r.MaskOnSurface ? 1 : 0;
    u->MaskThreshold = static_cast<float>(r.MaskThreshold);
    u->MaskByArray =
      r.MaskByArray && g.MaskProblem.empty() && g.VectorInput->GetPointData()->GetArray("pslMask")
        ? 1
        : 0;
    u->FlatNormals = g.NormalsFromInput ? 0 : 1;
    u->VolumeMode = r.VolumeMode;
    u->Bricked = r.BricksOnly;
    static_cast<vtkPSLVectorMapper*>(drawn->GetMapper())->SetInterpolateMask(u->MaskByArray != 0);
    drawn->SetUserMatrix(actor->GetMatrix());
    for (std::size_t v = 0; v < passes; ++v)
    {
      Volume* bound = r.VolumeMode ? ActivateVolume(r, v) : nullptr;
      u->Vol = bound;
      drawn->RenderOpaqueGeometry(r.Renderer);
      DeactivateVolume(bound);
      triangles += static_cast<std::size_t>(g.IndexCount / 3);
    }
    ++props;
  }
  st->vtkglDisable(GL_SCISSOR_TEST);
}

//------------------------------------------------------------------------------
std::string vtkPSLProjectionStage::WhyNotOneDraw(const Request& r)
{
  if (r.BricksOnly || r.Path == Request::DrawPath::Own)
  {
    return "the vectors are drawn from the stage's own buffers";
  }
  for (vtkActor* actor : *r.Actors)
  {
    const std::string why = psl::onedraw::WhyNotOneDraw(actor, r.Geometry->GetInput());
    if (!why.empty())
    {
      return why;
    }
  }
  return std::string();
}

//------------------------------------------------------------------------------
void vtkPSLProjectionStage::ClearColors()
{
  vtkOpenGLState* st = this->Context->GetState();
  psl::gl::SavedState saved(st);
  st->PushFramebufferBindings();
  this->ColorFBO->Bind();
  this->ColorFBO->ActivateDrawBuffers(1);
  st->vtkglDisable(GL_SCISSOR_TEST);
  st->vtkglColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  st->vtkglClearColor(0, 0, 0, 0);
  st->vtkglClear(GL_COLOR_BUFFER_BIT);
  st->PopFramebufferBindings();
}

//------------------------------------------------------------------------------
int vtkPSLProjectionStage::DrawColors(const Request& r, bool keepMask)
{
  vtkOpenGLState* st = this->Context->GetState();
  const int fh = r.RowEnd - r.RowBegin;
  psl::gl::SavedState saved(st);
  st->PushFramebufferBindings();
  // (the projection that follows copies the whole targets' rows into the stripe's)
  const bool whole = this->DrawsAtWholeViewport(r, keepMask);
  this->WholeColors = whole;
  const int y0 = whole ? r.RowBegin : 0;
  vtkOpenGLFramebufferObject* fbo = whole ? this->WholeColorFBO : this->ColorFBO;
  fbo->Bind();
  fbo->ActivateDrawBuffers(1);
  st->vtkglScissor(0, y0, r.Width, fh);
  st->vtkglEnable(GL_SCISSOR_TEST);
  st->vtkglClearColor(0, 0, 0, 0);
  st->vtkglClearDepth(1.0);
  st->vtkglDepthMask(GL_TRUE);
  st->vtkglColorMask(GL_TRUE, GL_TRUE, GL_TRUE, keepMask ? GL_FALSE : GL_TRUE);
  st->vtkglClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  // the stripe's rows of the full-viewport image; the mappers' own depth test decides visibility
  st->vtkglViewport(0, whole ? 0 : -r.RowBegin, r.Width, r.Height);
  int cx = 0, cw = 0;
  r.Columns(cx, cw);
  st->vtkglScissor(cx, y0, cw, fh);
  st->vtkglEnable(GL_SCISSOR_TEST);
  st->vtkglEnable(GL_DEPTH_TEST);
  st->vtkglDepthFunc(GL_LEQUAL);
  st->vtkglDisable(GL_BLEND);
  int drawn = 0;
  for (vtkActor* actor : *r.Actors)
  {
    drawn += this->ColorActor(actor)->RenderOpaqueGeometry(r.Renderer) > 0 ? 1 : 0;
  }
  st->vtkglColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  st->PopFramebufferBindings();
  return drawn;
}

//------------------------------------------------------------------------------
bool vtkPSLProjectionStage::DrawsAtWholeViewport(const Request& r, bool keepMask)
{
  const bool own =
    r.Path == Request::DrawPath::Own || (r.Path == Request::DrawPath::Auto && r.BricksOnly);
  if (own || keepMask || (r.RowBegin == 0 && r.RowEnd == r.Height))
  {
    return false;
  }
  const int w = r.Width, h = r.Height;
  if (this->WholeSize[0] == w && this->WholeSize[1] == h)
  {
    return true;
  }
  vtkOpenGLRenderWindow* context = this->Context;
  for (vtkTextureObject* t : { this->WholeVectorTex.GetPointer(), this->WholeColorTex.GetPointer(),
         this->WholeDepthTex.GetPointer(), this->WholeColorDepthTex.GetPointer() })
  {
    psl::gl::SetUpTexture(t, context, false);
  }
  bool ok = this->WholeVectorTex->Allocate2D(w, h, 2, VTK_FLOAT);
  ok = ok && this->WholeColorTex->Allocate2D(w, h, 4, VTK_UNSIGNED_CHAR);
  ok = ok && this->WholeDepthTex->AllocateDepth(w, h, vtkTextureObject::Float32);
  ok = ok && this->WholeColorDepthTex->AllocateDepth(w, h, vtkTextureObject::Float32);
  if (ok)
  {
    this->WholeProjectionFBO->SetContext(context);
    this->WholeColorFBO->SetContext(context);
    vtkOpenGLState* st = context->GetState();
    st->PushFramebufferBindings();
    ok = psl::gl::AttachTargets(
      this->WholeProjectionFBO, { this->WholeVectorTex, this->WholeColorTex }, this->WholeDepthTex);
    ok = psl::gl::AttachTargets(
           this->WholeColorFBO, { this->WholeColorTex }, this->WholeColorDepthTex) &&
         ok;
    st->PopFramebufferBindings();
  }
  this->WholeSize[0] = ok ? w : 0;
  this->WholeSize[1] = ok ? h : 0;
  return ok;
}

//------------------------------------------------------------------------------
void vtkPSLProjectionStage::CopyStripeRows(const Request& r)
{
  // the stripe's rows of the whole targets into the stripe's: the vectors, the colours, the depth
  vtkOpenGLState* st = this->Context->GetState();
  const int w = r.Width, b = r.RowBegin, e = r.RowEnd, fh = e - b;
  st->vtkglDisable(GL_SCISSOR_TEST);
  this->WholeProjectionFBO->Bind(GL_READ_FRAMEBUFFER);
  this->ProjectionFBO->Bind(GL_DRAW_FRAMEBUFFER);
  for (unsigned int k = 0; k < 2; ++k)
  {
    // (through the framebuffer objects: vtkOpenGLState caches the draw and read buffers)
    this->WholeProjectionFBO->ActivateReadBuffer(k);
    this->ProjectionFBO->ActivateDrawBuffer(k);
    glBlitFramebuffer(0, b, w, e, 0, 0, w, fh, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  }
  glBlitFramebuffer(0, b, w, e, 0, 0, w, fh, GL_DEPTH_BUFFER_BIT, GL_NEAREST);
  this->ProjectionFBO->ActivateDrawBuffers(2);
}

//------------------------------------------------------------------------------
void vtkPSLProjectionStage::Forget(vtkActor* actor)
{
  if (actor)
  {
    this->OpaqueTwins.erase(actor);
  }
  else
  {
    this->OpaqueTwins.clear();
  }
}

//------------------------------------------------------------------------------
vtkActor* vtkPSLProjectionStage::ColorActor(vtkActor* actor)
{
  if (actor->GetProperty()->GetOpacity() >= 1.0)
  {
    return actor;
  }
  OpaqueTwin& twin = this->OpaqueTwins[actor];
  if (!twin.Actor)
  {
    twin.Actor = vtkSmartPointer<vtkActor>::New();
  }
  twin.Actor->SetMapper(actor->GetMapper());
  // (copied when the actor's property changed: a copy every frame would modify the twin's)
  if (twin.Copied < actor->GetProperty()->GetMTime())
  {
    twin.Actor->GetProperty()->DeepCopy(actor->GetProperty());
    twin.Actor->GetProperty()->SetOpacity(1.0);
    twin.Copied = actor->GetProperty()->GetMTime();
  }
  twin.Actor->SetBackfaceProperty(actor->GetBackfaceProperty());
  twin.Actor->SetTexture(actor->GetTexture());
  twin.Actor->SetUserMatrix(actor->GetMatrix());
  return twin.Actor;
}

//------------------------------------------------------------------------------
void vtkPSLProjectionStage::UploadField(const psl::ProjectedField& field, int w, int fh)
{
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  this->VectorTex->Bind();
  glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, w, fh, GL_RG, GL_FLOAT, field.Vectors.data());
  this->ColorTex->Bind();
  glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, w, fh, GL_RGBA, GL_UNSIGNED_BYTE, field.Colors.data());
  this->DepthTex->Bind();
  glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, w, fh, GL_DEPTH_COMPONENT, GL_FLOAT, field.Depth.data());
  glBindTexture(GL_TEXTURE_2D, 0);
}

//------------------------------------------------------------------------------
void vtkPSLProjectionStage::ReadField(psl::ProjectedField& field, int w, int fh)
{
  field.Resize(static_cast<std::size_t>(w) * fh);
  vtkOpenGLState* st = this->Context->GetState();
  st->PushReadFramebufferBinding();
  this->ProjectionFBO->Bind(GL_READ_FRAMEBUFFER);
  vtkOpenGLFramebufferObject* fbo = this->ProjectionFBO;
  psl::gl::ReadRows(w, 0, fh,
    { { [fbo]() { fbo->ActivateReadBuffer(0); }, GL_RG, GL_FLOAT, field.Vectors.data() },
      { [fbo]() { fbo->ActivateReadBuffer(1); }, GL_RGBA, GL_UNSIGNED_BYTE, field.Colors.data() },
      { []() {}, GL_DEPTH_COMPONENT, GL_FLOAT, field.Depth.data() } });
  st->PopReadFramebufferBinding();
}

//------------------------------------------------------------------------------
void vtkPSLProjectionStage::ReadColors(int w, int y0, int rows, std::vector<unsigned char>& rgba)
{
  rgba.resize(static_cast<std::size_t>(4) * w * std::max(rows, 0));
  vtkOpenGLState* st = this->Context->GetState();
  st->PushReadFramebufferBinding();
  this->ProjectionFBO->Bind(GL_READ_FRAMEBUFFER);
  vtkOpenGLFramebufferObject* fbo = this->ProjectionFBO;
  psl::gl::ReadRows(w, y0, rows,
    { { [fbo]() { fbo->ActivateReadBuffer(1); }, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data() } });
  st->PopReadFramebufferBinding();
}

//------------------------------------------------------------------------------
void vtkPSLProjectionStage::ReadVectors(int w, int rows, vtkFloatArray* out)
{
  psl::gl::ReadBack(this->Context, this->ProjectionFBO, 0, GL_RG, 2, w, rows, out);
}
void vtkPSLProjectionStage::ReadDepth(int w, int rows, vtkFloatArray* out)
{
  psl::gl::ReadBack(this->Context, this->ProjectionFBO, 0, GL_DEPTH_COMPONENT, 1, w, rows, out);
}

//------------------------------------------------------------------------------
void vtkPSLProjectionStage::ReleaseGraphicsResources(vtkWindow* w, bool contextLost)
{
  this->Allocated = false;
  this->Size[0] = this->Size[1] = 0;
  this->WholeSize[0] = this->WholeSize[1] = 0;
  this->VAOProgram = nullptr;
  if (contextLost)
  {
    return;
  }
  this->VectorTex->ReleaseGraphicsResources(w);
  this->ColorTex->ReleaseGraphicsResources(w);
  this->DepthTex->ReleaseGraphicsResources(w);
  this->ColorDepthTex->ReleaseGraphicsResources(w);
  this->ProjectionFBO->ReleaseGraphicsResources(w);
  this->ColorFBO->ReleaseGraphicsResources(w);
  for (vtkTextureObject* t : { this->WholeVectorTex.GetPointer(), this->WholeColorTex.GetPointer(),
         this->WholeDepthTex.GetPointer(), this->WholeColorDepthTex.GetPointer() })
  {
    t->ReleaseGraphicsResources(w);
  }
  this->WholeProjectionFBO->ReleaseGraphicsResources(w);
  this->WholeColorFBO->ReleaseGraphicsResources(w);
  this->VAO->ReleaseGraphicsResources();
  this->VAOProgram = nullptr;
}

//------------------------------------------------------------------------------
void vtkPSLProjectionStage::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Targets: " << (this->Allocated ? "" : "not allocated, ") << this->Size[0] << "x"
     << this->Size[1] << " (capacity)\n";
}
