// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkPSLShadeStage
 * @brief   Last stage of surface LIC: the LIC blended with the surface colours, and the other
 *          ranks' stripes drawn into the root's framebuffer.
 *
 * Shade() blends the (stretched) LIC into the surface colours of the owned rows of a stripe, cut
 * to the covered pixels' box, optionally stretching the lightness (colour contrast). Into the
 * framebuffer it writes the surface depth as well, so later geometry composites with it; into
 * its own RGBA8 stripe target (a non-root rank's stripe) it shades covered pixels only, and
 * ReadStripe() reads them back for the compositer.
 *
 * DrawAssembled() draws the stripes that the compositer assembled on the root (colour and depth)
 * into the framebuffer, depth-tested, in bands of rows cut to their covered columns.
 */
#ifndef vtkPSLShadeStage_h
#define vtkPSLShadeStage_h

#include "PSLRenderPassesModule.h" // for export macro
#include "vtkNew.h"                // for vtkNew
#include "vtkObject.h"
#include "vtkWeakPointer.h" // for vtkWeakPointer

#include <memory> // for std::unique_ptr
#include <vector> // for std::vector

class vtkOpenGLFramebufferObject;
class vtkOpenGLRenderWindow;
class vtkPSLStripeCompositer;
class vtkTextureObject;
class vtkWindow;
namespace psl {
namespace gl {
class QuadCache;
}
/// The shading of a stripe (vtkPSLShadeStage::Shade()).
struct ShadeRequest
{
  vtkTextureObject* LIC = nullptr;    ///< the LIC values (R32F)
  vtkTextureObject* Colors = nullptr; ///< the surface colours (RGBA8)
  vtkTextureObject* Depth = nullptr;  ///< the projection's depth
  int Origin[2] = { 0, 0 };           ///< the viewport's origin in the framebuffer
  int Width = 0;                      ///< the viewport's width
  int RowBegin = 0, RowEnd = 0;       ///< the projected rows
  int OwnBegin = 0, OwnEnd = 0;       ///< the owned rows, shaded
  int Covered[4] = { 0, 0, 0, 0 };    ///< covered box in field coordinates (x0, y0, x1, y1)
  bool ToStripeTarget = false;        ///< into the stripe target, not the framebuffer
  int ColorMode = 0;                  ///< 0 blend, 1 multiply, 2 lightness
  double Intensity = 0.8;             ///< LICIntensity (blend)
  double Bias = 0.0;                  ///< MapModeBias (multiply)
  float LICCenter = 0.5f;             ///< the stretched LIC's mean (lightness)
  double MaskIntensity = 0.0;         ///< masked pixels (colour alpha 0): the mask colour's weight
  double MaskColor[3] = { 0.5, 0.5, 0.5 };
  float Stretch[2] = { 0.0f, 1.0f }; ///< the LIC stretch (offset, scale)
  bool StretchLightness = false;     ///< colour contrast
  float LightStretch[2] = { 0.0f, 1.0f };
};
}

class PSLRENDERPASSES_EXPORT vtkPSLShadeStage : public vtkObject
{
public:
  static vtkPSLShadeStage* New();
  vtkTypeMacro(vtkPSLShadeStage, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  using Request = psl::ShadeRequest;

  /// The stripe target: width x capacity RGBA8, sharing the projection's depth.
  bool Allocate(vtkOpenGLRenderWindow* context, int width, int capacity, vtkTextureObject* depth);

  /// Shade a stripe (see the class description). False if the shader did not compile.
  bool Shade(const Request& r);

  /// Read `rows` rows from row y0 of the stripe target: RGBA8 and depth.
  void ReadStripe(int w, int y0, int rows, unsigned char* rgba, float* depth);

  /**
   * Draw the compositer's assembled stripes into a viewport of w x h at `origin` (the root).
   * False when there is nothing to draw (no covered pixel, or sizes that do not match).
   */
  bool DrawAssembled(vtkPSLStripeCompositer* c, const int origin[2], int w, int h);

  /// Release the GPU resources; with `contextLost` without GL calls.
  void ReleaseGraphicsResources(vtkWindow* w, bool contextLost);

protected:
  vtkPSLShadeStage();
  ~vtkPSLShadeStage() override;

private:
  vtkPSLShadeStage(const vtkPSLShadeStage&) = delete;
  void operator=(const vtkPSLShadeStage&) = delete;

  bool UploadAssembled(vtkPSLStripeCompositer* c, int w, int h);

  vtkWeakPointer<vtkOpenGLRenderWindow> Context;
  vtkNew<vtkTextureObject> StripeColorTex; // RGBA8 stripe output (non-root)
  vtkNew<vtkOpenGLFramebufferObject> StripeFBO;
  vtkNew<vtkTextureObject> AssembledColorTex; // root: the other ranks' stripes
  vtkNew<vtkTextureObject> AssembledDepthTex;
  std::unique_ptr<psl::gl::QuadCache> Quads;
  bool Allocated = false;
  int Size[2] = { 0, 0 };
  vtkTextureObject* Depth = nullptr;
  int AssembledSize[2] = { 0, 0 };
};

#endif
