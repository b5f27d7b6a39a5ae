// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkPSLPixelCountStage
 * @brief   Pixel counting for load balancing: the covered pixels per row of a down-sampled,
 *          unshaded render of the LIC surfaces.
 *
 * Small surfaces (whose host copies vtkPSLSurfaceGeometry keeps) are rasterised on the CPU
 * (psl::RasteriseCoverage: cheaper than a software rasteriser's triangle set-up); larger ones are
 * drawn with GL into a cw x ch target of this stage and read back.
 */
#ifndef vtkPSLPixelCountStage_h
#define vtkPSLPixelCountStage_h

#include "PSLRenderPassesModule.h" // for export macro
#include "vtkNew.h"                // for vtkNew
#include "vtkObject.h"
#include "vtkWeakPointer.h" // for vtkWeakPointer

#include <string> // for std::string
#include <vector> // for std::vector

class vtkActor;
class vtkOpenGLFramebufferObject;
class vtkOpenGLRenderWindow;
class vtkOpenGLVertexArrayObject;
class vtkPSLSurfaceGeometry;
class vtkRenderer;
class vtkTextureObject;
class vtkWindow;

class PSLRENDERPASSES_EXPORT vtkPSLPixelCountStage : public vtkObject
{
public:
  static vtkPSLPixelCountStage* New();
  vtkTypeMacro(vtkPSLPixelCountStage, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /**
   * The covered pixels of each of the ch rows of a cw x ch grid over the viewport, for the LIC
   * actors' surfaces (built through `geometry` as the projection builds them). False with `error`
   * set when the GL path could not run.
   */
  bool Count(vtkOpenGLRenderWindow* context, vtkRenderer* ren, const std::vector<vtkActor*>& actors,
    vtkPSLSurfaceGeometry* geometry, bool volumeMode, const std::string& vectorArray, int cw,
    int ch, std::vector<double>& rows, std::string& error);

  /// How the last count was rasterised: "CPU" or "GL".
  const char* GetLastPath() const { return this->Path; }

  /// Release the GPU resources; with `contextLost` without GL calls.
  void ReleaseGraphicsResources(vtkWindow* w, bool contextLost);

protected:
  vtkPSLPixelCountStage();
  ~vtkPSLPixelCountStage() override;

private:
  vtkPSLPixelCountStage(const vtkPSLPixelCountStage&) = delete;
  void operator=(const vtkPSLPixelCountStage&) = delete;

  bool Allocate(int cw, int ch);
  bool CountOnGPU(vtkRenderer* ren, const std::vector<vtkActor*>& actors,
    vtkPSLSurfaceGeometry* geometry, bool volumeMode, const std::string& vectorArray, int cw,
    int ch, std::vector<double>& rows, std::string& error);

  vtkWeakPointer<vtkOpenGLRenderWindow> Context;
  vtkNew<vtkTextureObject> ColorTex;
  vtkNew<vtkTextureObject> DepthTex;
  vtkNew<vtkOpenGLFramebufferObject> FBO;
  vtkNew<vtkOpenGLVertexArrayObject> VAO;
  int Size[2] = { 0, 0 };
  const char* Path = "";
};

#endif
