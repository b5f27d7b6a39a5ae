// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file   vtkPSLGLUtilities.h
 * @brief  Small OpenGL helpers shared by the surface-LIC stages (private to the module).
 *
 * The saved GL state of a stage, matrices for glUniformMatrix*, shader defines, error checks,
 * reading rows of a framebuffer back, and a cache of full-screen quad programs.
 */
#ifndef vtkPSLGLUtilities_h
#define vtkPSLGLUtilities_h

#include "vtkOpenGLState.h"
#include "vtk_glew.h"

#include <functional>
#include <initializer_list>
#include <map>
#include <memory>
#include <string>
#include <vector>

class vtkFloatArray;
class vtkMatrix4x4;
class vtkOpenGLFramebufferObject;
class vtkOpenGLQuadHelper;
class vtkOpenGLRenderWindow;
class vtkRenderer;
class vtkTextureObject;
class vtkWindow;

namespace psl {
namespace gl {
/// The GL state the stages change, saved on construction and restored on destruction.
struct SavedState
{
  explicit SavedState(vtkOpenGLState* st);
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

/// Column-major float copy of a (row-major, untransposed) vtkMatrix4x4, for glUniformMatrix4fv.
void ToGL(vtkMatrix4x4* m, float out[16]);

/// A shader source with its "//PSL::Defines" line replaced by `defines`.
std::string WithDefines(const char* source, const std::string& defines);

/// The camera's world-to-device matrix (the projection after the model-view transform).
void WorldToDevice(vtkRenderer* ren, vtkMatrix4x4* wcdc);

/**
 * The camera's world-to-view and view-to-device matrices (vcdc, and both column-major for GL),
 * the latter restricted to rows [pb, pe) of an h-row viewport: normalised device y of those rows
 * maps to [-1, 1], so a stripe's projection has the full viewport's sample positions.
 */
void FrameMatrices(
  vtkRenderer* ren, int h, int pb, int pe, vtkMatrix4x4* vcdc, float wcvcF[16], float vcdcF[16]);

/// Clear the OpenGL error flags (earlier errors are not this stage's).
void ClearErrors();

/// The OpenGL errors raised since ClearErrors() as a frame error; false when there was none.
bool CheckErrors(const char* stage, std::string& error);

/// One glReadPixels of ReadRows(): from the read buffer chosen by `Select`.
struct ReadRequest
{
  std::function<void()> Select;
  GLenum Format, Type;
  void* Destination;
};

/**
 * Read the rows y0..y0+h of the bound read framebuffer into client memory. (A pixel pack buffer
 * kept from frame to frame was tried: llvmpipe's path through it is about 40% slower.)
 */
void ReadRows(int w, int y0, int h, const std::vector<ReadRequest>& reads);

/// Read w x h values of one attachment (or the depth) of `fbo` from row y0 into `out`.
void ReadBack(vtkOpenGLRenderWindow* context, vtkOpenGLFramebufferObject* fbo, int attachment,
  GLenum format, int comps, int w, int h, vtkFloatArray* out, int y0 = 0);

/**
 * Bind `fbo` and attach `colors` (attachments 0, 1, ...) and `depth`, with every colour
 * attachment a draw buffer; false if the framebuffer is incomplete. The caller saves and restores
 * the framebuffer bindings.
 */
bool AttachTargets(vtkOpenGLFramebufferObject* fbo, std::initializer_list<vtkTextureObject*> colors,
  vtkTextureObject* depth);

/// Give a texture its context, clamp-to-edge wrapping and a linear or nearest filter.
void SetUpTexture(vtkTextureObject* t, vtkOpenGLRenderWindow* context, bool linear);

/// Full-screen quad programs by key (a shader and its defines), built on first use.
class QuadCache
{
public:
  QuadCache();
  ~QuadCache();
  /// The quad of `key` with fragment shader `fs` (built when missing), ready; null if it failed.
  vtkOpenGLQuadHelper* Get(
    vtkOpenGLRenderWindow* context, const std::string& key, const std::string& fs);
  /// Release the programs; with `contextLost` without GL calls (left to the process's exit).
  void Release(vtkWindow* w, bool contextLost);

private:
  std::map<std::string, std::unique_ptr<vtkOpenGLQuadHelper>> Quads;
};
}
}

#endif
