// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkPSLProjectionStage
 * @brief   First stage of surface LIC: the screen-space vector field and the surface colours.
 *
 * For the projected rows [RowBegin, RowEnd) of a Width x Height viewport it renders, into its
 * own targets (Width x capacity, rows from RowBegin):
 *
 * - the vectors: each LIC surface's vectors (point vectors, or sampled per fragment from a 3D
 *   vector volume) projected onto the screen, with the window depth. They are drawn by a
 *   vtkOpenGLPolyDataMapper per surface with shader replacements (Shaders/psl_vectors_*.glsl: the
 *   vectors and normals as mapped vertex attributes, the lighting replaced by the projection), as
 *   VTK's surface LIC mapper draws its vectors, at the cost of the stage's own buffers. A rank's
 *   bricks are drawn by the stage's own shader (psl_projection_*.glsl) from its own buffers, in
 *   runs of the chunks that lie inside each brick and can reach the rows: the mapper would draw
 *   the whole surface once per brick (2-3x the time; psl_bench_projection, docs/design.md);
 * - the colours: the LIC actors drawn by their own mappers (DrawColors()), so the surface has
 *   exactly the Surface representation's colours and lighting; or, where WhyNotOneDraw() allows
 *   it (Request::OneDraw), in the vectors' draw by a mapper whose colouring and property mirror
 *   the actor's (vtkPSLColorVectors.h): one draw of the triangles instead of two.
 *
 * A sort-last exchange reads the field back (ReadField()) and hands the composited one in
 * (UploadField()). The targets keep a capacity so that stripes of changing heights do not
 * reallocate them; the later stages share the depth texture.
 */
#ifndef vtkPSLProjectionStage_h
#define vtkPSLProjectionStage_h

#include "PSLRenderPassesModule.h" // for export macro
#include "vtkNew.h"                // for vtkNew
#include "vtkObject.h"
#include "vtkSmartPointer.h" // for vtkSmartPointer
#include "vtkWeakPointer.h"  // for vtkWeakPointer

#include <algorithm> // for std::min, std::max
#include <map>       // for std::map
#include <string>    // for std::string
#include <vector>    // for std::vector

class vtkActor;
class vtkFloatArray;
class vtkOpenGLFramebufferObject;
class vtkOpenGLRenderWindow;
class vtkOpenGLVertexArrayObject;
class vtkPSLSurfaceGeometry;
class vtkRenderer;
class vtkShaderProgram;
class vtkTextureObject;
class vtkWindow;

namespace psl {
struct ContrastBounds;
struct ContrastHistogram;
struct ProjectedField;
}

class PSLRENDERPASSES_EXPORT vtkPSLProjectionStage : public vtkObject
{
public:
  static vtkPSLProjectionStage* New();
  vtkTypeMacro(vtkPSLProjectionStage, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// What to project.
  struct Request
  {
    vtkRenderer* Renderer = nullptr;
    const std::vector<vtkActor*>* Actors = nullptr;
    vtkPSLSurfaceGeometry* Geometry = nullptr;
    std::string VectorArray;      ///< point vectors (the active ones when empty)
    bool VolumeMode = false;      ///< sample the vectors from the geometry's volumes
    std::size_t Volumes = 0;      ///< the frame's volumes (uploaded; none: zero vectors)
    bool BricksOnly = false;      ///< project each volume's own fragments only (a rank's bricks)
    bool Normalize = true;        ///< normalise the vectors
    double MaxMagnitude = 1.0;    ///< the magnitude mapped to full length when not normalised
    int Width = 0, Height = 0;    ///< the viewport
    int RowBegin = 0, RowEnd = 0; ///< the projected rows
    /// The columns drawn ([begin, end), end -1: the whole width): a rank's bricks reach only
    /// part of the viewport; the rest stays cleared (uncovered).
    int ColumnBegin = 0, ColumnEnd = -1;
    /// The drawn columns clamped to the viewport, as a scissor box's x and width.
    void Columns(int& x, int& w) const
    {
      const int e = this->ColumnEnd < 0 ? this->Width : std::min(this->ColumnEnd, this->Width);
      x = std::min(std::max(this->ColumnBegin, 0), this->Width);
      w = std::max(0, e - x);
    }
    bool MaskOnSurface = true; ///< the mask flag's magnitude (psl::MaskMagnitude) ...
    double MaskThreshold = 0;  ///< ... and threshold: masked where the magnitude <= it
    bool MaskByArray = false;  ///< compare the surface's mask array instead (mapper path)
    /// How the vectors are drawn: Auto (the mapper, bricks by the stage's own buffers), or
    /// always by the Mapper or by the stage's Own buffers (for the benchmark).
    enum class DrawPath
    {
      Auto,
      Mapper,
      Own
    };
    DrawPath Path = DrawPath::Auto;
    /// Draw the colours with the vectors, one draw a surface (vtkPSLColorVectors.h), where
    /// WhyNotOneDraw() is empty; the renderer's lights must be set up. Default off: DrawColors()
    /// draws them before.
    bool OneDraw = false;
  };

  /**
   * Why the request's surfaces cannot have their colours drawn with their vectors (OneDraw);
   * empty when they can: none draws its vectors from the stage's own buffers, and every actor
   * qualifies (psl::onedraw::WhyNotOneDraw()).
   */
  static std::string WhyNotOneDraw(const Request& r);

  /**
   * Make the targets Width x rows or taller (up to maxRows: a capacity, never shrunk while the
   * width stays). False if they could not be allocated.
   */
  bool Allocate(vtkOpenGLRenderWindow* context, int width, int rows, int maxRows);
  /// The allocated rows of the targets (>= the rows asked for).
  int GetCapacity() const { return this->Size[1]; }

  /**
   * Project the vectors (see the class description), after DrawColors() (with OneDraw: the
   * colours too): each fragment's mask flag (psl_mask.h: alpha 0 where masked) goes into the
   * colours' alpha. Returns false with
   * `error` set when the shader did not compile. `triangles` and `props`: what was drawn.
   */
  bool Project(const Request& r, std::size_t& triangles, int& props, std::string& error);

  /**
   * Draw the actors' colours by their own mappers into the colour target (the viewport shifted
   * down by the first projected row). The renderer's lights must be set up. Returns the number of
   * props drawn. `keepMask`: the alpha (the mask flags of an uploaded field) is kept.
   */
  int DrawColors(const Request& r, bool keepMask = false);

  /// Clear the colour target (no colours: a rank's bricks send their vectors and mask flags only,
  /// the stripe's owner draws the colours).
  void ClearColors();

  /// Upload a composited w x rows field into the targets (instead of Project()).
  void UploadField(const psl::ProjectedField& field, int w, int rows);

  /// Read the w x rows field back (after Project() and DrawColors()).
  void ReadField(psl::ProjectedField& field, int w, int rows);

  /**
   * Read the RGBA8 surface colours of `rows` rows from row y0 back into `rgba` (alpha below 128:
   * masked), after Project() and DrawColors().
   */
  void ReadColors(int w, int y0, int rows, std::vector<unsigned char>& rgba);

  /// Read the vectors (2 components) or the depth of w x rows pixels into `out`.
  void ReadVectors(int w, int rows, vtkFloatArray* out);
  void ReadDepth(int w, int rows, vtkFloatArray* out);

  ///@{
  /// The targets: vectors (RG32F, linear), colours (RGBA8), depth (32F).
  vtkTextureObject* GetVectorTexture() { return this->VectorTex; }
  vtkTextureObject* GetColorTexture() { return this->ColorTex; }
  vtkTextureObject* GetDepthTexture() { return this->DepthTex; }
  ///@}

  /// Forget what the stage keeps of an actor (its opaque twin), or of every actor (null).
  void Forget(vtkActor* actor);

  /// Release the GPU resources; with `contextLost` without GL calls.
  void ReleaseGraphicsResources(vtkWindow* w, bool contextLost);

protected:
  vtkPSLProjectionStage();
  ~vtkPSLProjectionStage() override;

private:
  vtkPSLProjectionStage(const vtkPSLProjectionStage&) = delete;
  void operator=(const vtkPSLProjectionStage&) = delete;

  void BindTargets();
  // Each surface drawn by its vector mapper (vtkOpenGLPolyDataMapper with shader replacements),
  // into the bound targets.
  void ProjectByMappers(const Request& r, bool whole, std::size_t& triangles, int& props);
  // A rank's bricks (any field with DrawPath::Own): the stage's own shader and buffers.
  bool ProjectOwn(const Request& r, std::size_t& triangles, int& props, std::string& error);
  // A stripe drawn by the mappers is drawn into targets of the whole viewport's size at the
  // stripe's own rows (scissored), then copied into the stripe's targets: the rasteriser then
  // sees the window coordinates of the whole image and interpolates the fragments' vectors and
  // colours bit for bit as for the whole image (with a viewport shifted by the stripe's offset
  // llvmpipe's attribute set-up rounds differently). False for the whole viewport, the stage's
  // own draw, or when the targets cannot be allocated.
  bool DrawsAtWholeViewport(const Request& r, bool keepMask);
  void CopyStripeRows(const Request& r);
  // The actor whose colours DrawColors() draws: `actor`, or for a translucent one an opaque twin
  // (its mapper, a copy of its property at Opacity 1): the LIC's colours are the opaque ones.
  vtkActor* ColorActor(vtkActor* actor);

  vtkWeakPointer<vtkOpenGLRenderWindow> Context;
  vtkNew<vtkTextureObject> VectorTex;
  vtkNew<vtkTextureObject> ColorTex;
  vtkNew<vtkTextureObject> DepthTex;
  vtkNew<vtkTextureObject> ColorDepthTex; // the colour pass's own depth
  vtkNew<vtkOpenGLFramebufferObject> ProjectionFBO;
  vtkNew<vtkOpenGLFramebufferObject> ColorFBO;
  // the whole viewport's targets (DrawsAtWholeViewport()), allocated on first use
  vtkNew<vtkTextureObject> WholeVectorTex;
  vtkNew<vtkTextureObject> WholeColorTex;
  vtkNew<vtkTextureObject> WholeDepthTex;
  vtkNew<vtkTextureObject> WholeColorDepthTex;
  vtkNew<vtkOpenGLFramebufferObject> WholeProjectionFBO;
  vtkNew<vtkOpenGLFramebufferObject> WholeColorFBO;
  int WholeSize[2] = { 0, 0 };
  bool WholeColors = false; // this frame's colours were drawn into the whole targets
  vtkNew<vtkOpenGLVertexArrayObject> VAO;
  vtkShaderProgram* VAOProgram = nullptr; // the program the VAO's attributes are bound for
  struct OpaqueTwin
  {
    vtkSmartPointer<vtkActor> Actor;
    vtkMTimeType Copied = 0; // the actor's property's time when it was copied
  };
  std::map<vtkActor*, OpaqueTwin> OpaqueTwins; // ColorActor()
  bool Allocated = false;
  int Size[2] = { 0, 0 };
};

#endif
