/**
 * @class   vtkPSLTeapotSource
 * @brief   Generates the Utah (Newell) teapot as a smooth triangle mesh with point normals.
 *
 * vtkPSLTeapotSource is a source (no inputs) producing vtkPolyData: the 32 bicubic Bezier
 * patches of the classic public-domain Newell teapot data set (rim, body, lid, handle, spout and,
 * optionally, the bottom), each sampled on a (Resolution+1) x (Resolution+1) grid and split into
 * triangles. Vertices are welded along the patch seams and carry analytic, unit, outward normals
 * (averaged across the seams), stored as the point array "Normals", which is set as the active
 * normals. Triangles are wound counter-clockwise seen from outside.
 *
 * The teapot is generated in the data set's own frame, which is kept: +Z is up (the main
 * rotation axis), the spout points to +X and the handle to -X, the bottom centre is at the
 * origin. Its extent there is about x in [-3, 3.43], y in [-2, 2], z in [0, 3.15]. Each point p is
 * then placed at Center + Scale * p. A negative Scale mirrors the teapot through Center; the
 * winding and the normals are flipped so that they stay outward.
 *
 * The mesh has Ns = 32 (28 without the bottom) patches, 2 * Ns * R^2 - 8 * R triangles
 * (2 * Ns * R^2 - 4 * R without the bottom; the degenerate triangles at the lid's and the
 * bottom's poles are dropped) and 32 R^2 + 4 R + 2 points (28 R^2 + 8 R + 1 without the bottom),
 * R = Resolution. The data set is not closed (the lid does not touch the rim, the spout is open).
 *
 * Piece requests are honoured: for piece p of N the patches are split into N contiguous blocks
 * and piece p outputs the triangles of block p (so every patch is in exactly one piece, and a
 * piece is empty when N exceeds the number of patches). Normals are those of the whole teapot,
 * so seams between pieces shade smoothly.
 */

#ifndef vtkPSLTeapotSource_h
#define vtkPSLTeapotSource_h

#include "PSLFiltersModule.h" // For export macro
#include "vtkPolyDataAlgorithm.h"

class PSLFILTERS_EXPORT vtkPSLTeapotSource : public vtkPolyDataAlgorithm
{
public:
  static vtkPSLTeapotSource* New();
  vtkTypeMacro(vtkPSLTeapotSource, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * Number of quads along each patch edge, clamped to [1, 1024]. Default 8
   * (4032 triangles with the bottom).
   */
  vtkSetClampMacro(Resolution, int, 1, 1024);
  vtkGetMacro(Resolution, int);
  ///@}

  ///@{
  /**
   * Whether to include the four bottom patches. Without them the body is open at z = 0.15.
   * Default true.
   */
  vtkSetMacro(IncludeBottom, vtkTypeBool);
  vtkGetMacro(IncludeBottom, vtkTypeBool);
  vtkBooleanMacro(IncludeBottom, vtkTypeBool);
  ///@}

  ///@{
  /**
   * Where the teapot's own origin (the centre of its bottom) is placed. Default (0, 0, 0).
   */
  vtkSetVector3Macro(Center, double);
  vtkGetVector3Macro(Center, double);
  ///@}

  ///@{
  /**
   * Uniform scale factor applied about the teapot's own origin before it is moved to Center.
   * Default 1 (the teapot is then 3.15 units tall).
   */
  vtkSetMacro(Scale, double);
  vtkGetMacro(Scale, double);
  ///@}

protected:
  vtkPSLTeapotSource();
  ~vtkPSLTeapotSource() override = default;

  int RequestInformation(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;
  int RequestData(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;

  int Resolution;
  vtkTypeBool IncludeBottom;
  double Center[3];
  double Scale;

private:
  vtkPSLTeapotSource(const vtkPSLTeapotSource&) = delete;
  void operator=(const vtkPSLTeapotSource&) = delete;
};

#endif
