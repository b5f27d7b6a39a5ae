// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkPSLVectorMapper
 * @brief   The projection stage's mapper of a surface's image-space vectors (private to the
 *          module).
 *
 * A vtkOpenGLPolyDataMapper whose shaders the projection stage extends with shader replacements
 * (Shaders/psl_vectors_*.glsl). In the one draw of the colours and the vectors
 * (vtkPSLColorVectors.h) VTK's lit shader already interpolates the fragment's view position and,
 * with point normals, its normal; with ShareViewVaryings on, the projection reads those instead of
 * its own copies once VTK has written its shaders (psl::ShareViewVaryings(), which keeps the
 * copies wherever VTK's sources differ from what it expects). Each interpolated value costs
 * llvmpipe per triangle (docs/paraview-scaling.md).
 */
#ifndef vtkPSLVectorMapper_h
#define vtkPSLVectorMapper_h

#include "vtkOpenGLPolyDataMapper.h"

class vtkPSLVectorMapper : public vtkOpenGLPolyDataMapper
{
public:
  static vtkPSLVectorMapper* New();
  vtkTypeMacro(vtkPSLVectorMapper, vtkOpenGLPolyDataMapper);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * Whether the projection reads VTK's interpolated view position (and, with ShareNormals, its
   * normal) where VTK's shader has them. ShareNormals: the stage's normals are the input's point
   * normals, which VTK reads too. Both default to off.
   */
  vtkSetMacro(ShareViewVaryings, bool);
  vtkGetMacro(ShareViewVaryings, bool);
  vtkBooleanMacro(ShareViewVaryings, bool);
  vtkSetMacro(ShareNormals, bool);
  vtkGetMacro(ShareNormals, bool);
  ///@}

  ///@{
  /**
   * Whether the fragment shader reads the interpolated mask array (masking by an array); off,
   * the value is a constant and not interpolated (psl::DropMaskValue()). Default on.
   */
  vtkSetMacro(InterpolateMask, bool);
  vtkGetMacro(InterpolateMask, bool);
  ///@}

  ///@{
  /// What the last shader build shared (false before the first build).
  bool GetSharedPosition() const { return this->SharedPosition; }
  bool GetSharedNormal() const { return this->SharedNormal; }
  ///@}

protected:
  vtkPSLVectorMapper() = default;
  ~vtkPSLVectorMapper() override = default;

  void ReplaceShaderValues(
    std::map<vtkShader::Type, vtkShader*> shaders, vtkRenderer* ren, vtkActor* act) override;

  bool ShareViewVaryings = false;
  bool ShareNormals = false;
  bool InterpolateMask = true;
  bool SharedPosition = false;
  bool SharedNormal = false;

private:
  vtkPSLVectorMapper(const vtkPSLVectorMapper&) = delete;
  void operator=(const vtkPSLVectorMapper&) = delete;
};

#endif
