// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkPSLTranslucentSurfaces
 * @brief   LIC surfaces drawn by their own mappers from the frame's LIC image, so that a LIC
 *          surface with an Opacity below 1 blends as the Surface representation blends
 *          (private to the module).
 *
 * In a frame with a translucent LIC surface the stages shade into this class's LIC image (an
 * offscreen colour and depth target the size of the framebuffer) instead of the framebuffer: the
 * shaded colour and the depth of the nearest LIC layer at each pixel. Each LIC surface is then
 * drawn by its skin: a shadow actor with a copy of the surface's mapper settings, its property
 * and matrix, whose fragment shader (Shaders/psl_skin_fs.glsl, appended after VTK's colouring)
 * takes the LIC image's colour where the fragment is that nearest layer and keeps its own alpha.
 * The opaque skins are drawn right after the LIC (DrawOpaqueSkins()); the translucent ones join
 * the delegate's props, so VTK's translucent pass (ParaView's depth peeling, or plain blending)
 * composites them with the other translucent geometry. Deeper layers of a LIC surface (its back
 * behind a translucent front, or a LIC surface behind a translucent one) are drawn without LIC.
 *
 * Parallel frames use it also when any rank's view has other translucent geometry: each rank then
 * holds the LIC surfaces under its own translucent pieces, as ParaView's compositing of
 * translucent geometry expects (not the LIC on the root only). Other frames do not use it.
 */
#ifndef vtkPSLTranslucentSurfaces_h
#define vtkPSLTranslucentSurfaces_h

#include "PSLRenderPassesModule.h" // for export macro
#include "vtkObject.h"

#include <memory> // for std::unique_ptr
#include <string> // for std::string
#include <vector> // for std::vector

class vtkActor;
class vtkOpenGLRenderWindow;
class vtkPolyData;
class vtkProp;
class vtkRenderState;
class vtkRenderer;
class vtkWindow;

class PSLRENDERPASSES_EXPORT vtkPSLTranslucentSurfaces : public vtkObject
{
public:
  static vtkPSLTranslucentSurfaces* New();
  vtkTypeMacro(vtkPSLTranslucentSurfaces, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// True when `actor` is visible with an Opacity below 1.
  static bool IsTranslucent(vtkActor* actor);
  /// True when a prop of the render state has translucent polygonal geometry.
  static bool HasTranslucentProps(const vtkRenderState* s);

  /**
   * Start a frame: `active` when the frame has a translucent LIC surface (the caller decides it
   * the same way on every rank). Forgets the last frame's skins.
   */
  void BeginFrame(bool active);
  bool GetActive() const { return this->Active; }
  /// A parallel frame's choice, agreed by the ranks (see vtkPSLParallelFrame::Render()).
  void SetActive(bool active) { this->Active = active; }

  /**
   * The skin of LIC actor `actor` whose LIC surface is `surface` (see the class description),
   * with the actor's current mapper settings, property and matrix; it is drawn this frame if the
   * frame is active (the opaque ones by DrawOpaqueSkins(), the translucent ones by the caller).
   */
  vtkActor* SkinOf(vtkActor* actor, vtkPolyData* surface);

  /**
   * Bind the LIC image as the draw framebuffer, cleared (colour 0, depth 1), sized to `ren`'s
   * window; false (and `error`) if it could not be allocated. EndImage() restores the bindings.
   */
  bool BeginImage(vtkOpenGLRenderWindow* context, vtkRenderer* ren, std::string& error);
  void EndImage();

  /// The LIC image's size, and its colour (RGBA8) and depth read back or replaced (a rank that
  /// receives the root's image).
  void GetImageSize(int size[2]) const;
  void ReadImage(std::vector<unsigned char>& rgba, std::vector<float>& depth);
  bool WriteImage(vtkOpenGLRenderWindow* context, int w, int h,
    const std::vector<unsigned char>& rgba, const std::vector<float>& depth);

  /**
   * Make the LIC image available to the skins (`withLIC` false: the skins draw without LIC, the
   * fallback of a failed frame) and draw the opaque skins; Finish() releases the image after the
   * delegate drew the translucent ones. Returns the number of opaque skins drawn.
   */
  int DrawOpaqueSkins(vtkRenderer* ren, bool withLIC);
  void Finish();

  /// The translucent skins of this frame (for the delegate's prop list).
  const std::vector<vtkProp*>& GetTranslucentSkins() const;

  /// Forget the skin of an actor (a LIC prop removed from the pass), or of every actor (null).
  void Forget(vtkProp* actor);

  /// Release the GPU resources; with `contextLost` without GL calls.
  void ReleaseGraphicsResources(vtkWindow* w, bool contextLost);

protected:
  vtkPSLTranslucentSurfaces();
  ~vtkPSLTranslucentSurfaces() override;

private:
  vtkPSLTranslucentSurfaces(const vtkPSLTranslucentSurfaces&) = delete;
  void operator=(const vtkPSLTranslucentSurfaces&) = delete;

  struct vtkInternals;
  std::unique_ptr<vtkInternals> Internals;
  bool Active = false;
};

#endif
