// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkPSLSurfaceGeometry
 * @brief   The LIC surfaces and vector volumes of a frame, as the GPU stages read them.
 *
 * One object per render pass. It holds:
 *
 * - the input classification (vtkPSLSurfaceInput): which part of a LIC actor's input is drawn
 *   with LIC, and why an actor is not (Classify());
 * - per LIC actor, its surface in buffer objects (points, normals, vectors, triangle indices):
 *   polygons fan-triangulated and strips unrolled, area-weighted normals where the input has no
 *   finite normals, and the model-space bounds of runs of ChunkTriangles triangles, so that a
 *   stripe draws only the chunks that can reach its rows. Small surfaces (up to
 *   CpuCountMaxTriangles) keep host copies for pixel counting on the CPU. Rebuilt when the data,
 *   the mapper, the property, the lookup table or the vector array changes;
 * - the vector volumes (VectorVolume, or a rank's bricks) as 3D textures, uploaded when they
 *   change, with the bounds a brick owns.
 */
#ifndef vtkPSLSurfaceGeometry_h
#define vtkPSLSurfaceGeometry_h

#include "PSLRenderPassesModule.h" // for export macro
#include "vtkNew.h"                // for vtkNew
#include "vtkObject.h"
#include "vtkSmartPointer.h" // for vtkSmartPointer

#include <array>  // for std::array
#include <map>    // for std::map
#include <memory> // for std::unique_ptr
#include <string> // for std::string
#include <vector> // for std::vector

namespace psl {
struct BrickGrid;
struct Extent;
struct RowRange;
}
class vtkActor;
class vtkCommand;
class vtkImageData;
class vtkOpenGLBufferObject;
class vtkOpenGLRenderWindow;
class vtkPSLSurfaceInput;
class vtkPolyData;
class vtkProp;
class vtkTextureObject;
class vtkWindow;

class PSLRENDERPASSES_EXPORT vtkPSLSurfaceGeometry : public vtkObject
{
public:
  static vtkPSLSurfaceGeometry* New();
  vtkTypeMacro(vtkPSLSurfaceGeometry, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// Surfaces of up to this many triangles keep host copies (12 bytes a point and 12 a
  /// triangle) for pixel counting on the CPU, which beats llvmpipe's GL count at every size
  /// measured (docs/paraview-scaling.md); larger ones are counted with GL.
  static constexpr std::size_t CpuCountMaxTriangles = 4000000;

  /// The GPU surface of one LIC actor.
  struct Surface
  {
    vtkNew<vtkOpenGLBufferObject> Points, Normals, Vectors, Indices;
    int IndexCount = 0;
    vtkMTimeType BuildTime = 0;
    std::string ArrayKey; // which vectors were uploaded
    static constexpr int ChunkTriangles = 64;
    std::vector<float> HostPoints;           // kept up to CpuCountMaxTriangles triangles
    std::vector<unsigned int> HostTriangles; // (pixel counting on the CPU)
    std::vector<std::array<double, 6>> ChunkBounds;
    /// The same triangles, normals and vectors ("pslNormals", "pslVectors"; zero vectors when
    /// they come from a volume) as a polydata, which the projection stage draws with its own
    /// mapper (VectorActor's: created and configured by vtkPSLProjectionStage for the shader
    /// variant VectorVariant).
    vtkSmartPointer<vtkPolyData> VectorInput;
    vtkSmartPointer<vtkActor> VectorActor;
    vtkSmartPointer<vtkCommand> VectorUniforms; // sets the vector mapper's uniforms
    int VectorVariant = -1;                     // the replacements' variant (-1: none yet)
    /// The colours and the vectors in one draw (vtkPSLColorVectors.h): VectorInput with the LIC
    /// surface's point arrays (the colours' scalars, its normals), drawn by a second mapper
    /// (ColorVectorActor's) whose colouring mirrors the actor's and whose actor shares the
    /// actor's property.
    vtkSmartPointer<vtkPolyData> ColorVectorInput;
    vtkSmartPointer<vtkActor> ColorVectorActor;
    vtkMTimeType ColorVectorInputTime = 0; // the BuildTime ColorVectorInput was made for
    int ColorVectorVariant = -1;
    /// With a mask array (SetMaskArray()): empty when VectorInput holds it as "pslMask", else
    /// why not (missing, or not one component).
    std::string MaskProblem;
    /// Whether "pslNormals" are the surface's own point normals (all finite), the normals the
    /// actor's mapper reads too; otherwise they are computed from the triangles (and the
    /// projection takes each triangle's own normal instead, as VTK's mappers light it).
    bool NormalsFromInput = false;

    Surface();
    ~Surface();
    void ComputeChunks(const std::vector<float>& pts, const std::vector<unsigned int>& tris);
    /// The world box of chunk k (through the model-to-world matrix m) clipped to the world box b;
    /// false when they do not overlap.
    bool ChunkWorldBox(std::size_t k, const double m[16], const double b[6], double out[6]) const;
    /// Whether chunk k, through the model-to-world matrix m, overlaps the world box b.
    bool ChunkInBox(std::size_t k, const double m[16], const double b[6]) const;
    /// Whether chunk k, through the model-to-clip matrix m, can reach the viewport.
    bool ChunkVisible(std::size_t k, const double m[16]) const;
    void Release();
  };

  /// A vector volume uploaded as a 3D texture: VectorVolume, or one of a rank's bricks.
  struct Volume
  {
    vtkNew<vtkTextureObject> Tex; // RGB32F 3D
    vtkImageData* Uploaded = nullptr;
    vtkMTimeType UploadTime = 0;
    bool Valid = false;
    double Bytes = 0; // texture bytes when valid
    double Origin[3] = { 0, 0, 0 };
    double InvSpacing[3] = { 1, 1, 1 };
    double Dims[3] = { 1, 1, 1 };
    double Own[6] = { 0, 0, 0, 0, 0, 0 }; // bricked: the world bounds it owns
    bool Last[3] = { false, false, false };
    Volume();
    ~Volume();
  };

  /// The input classification (what is drawn with LIC, what the mapper draws).
  vtkPSLSurfaceInput* GetInput() { return this->Input; }

  /// Whether an actor is drawn with LIC this frame (see Classify()).
  enum class Verdict
  {
    Lic,        ///< drawn with LIC
    Empty,      ///< its surface is empty on this rank (a piece of distributed data)
    NoPolygons, ///< lines and vertices only: the mapper draws them
    Unusable    ///< no usable mapper, input or vectors: drawn without LIC, with a warning
  };

  /**
   * Whether `actor` can be drawn with LIC this frame, and why not in `why` (its mapper is
   * updated). `volumeMode`: the vectors come from a volume, not from the point array
   * `vectorArray` (the active point vectors when empty).
   */
  Verdict Classify(
    vtkActor* actor, bool volumeMode, const std::string& vectorArray, std::string& why);

  /**
   * The point array whose values mask (masking by array, vtkParallelSurfaceLICPass::Masking):
   * copied into each surface's VectorInput as "pslMask" when it has one component; empty (the
   * default): none.
   */
  void SetMaskArray(const std::string& name) { this->MaskArrayName = name; }

  /// The GPU surface of a LIC actor, built or rebuilt when its input changed.
  Surface& Build(vtkActor* actor, bool volumeMode, const std::string& vectorArray);

  /// The surface last built for `prop`, or null.
  Surface* Find(vtkProp* prop);

  /// Release and forget the surface of one prop, or of all.
  void Forget(vtkProp* prop);
  void ForgetAll();

  /// Volume i (created when missing), and the number held.
  Volume& GetVolume(std::size_t i);
  std::size_t GetNumberOfVolumes() const { return this->Volumes.size(); }

  /**
   * Upload the frame's vector volumes (when they changed) from their point array `arrayName` (the
   * active vectors when empty) and release the textures of the volumes no longer held. A volume
   * without a usable array is reported and left invalid (zero vectors there).
   */
  void UploadVolumes(const std::vector<vtkImageData*>& volumes, const std::string& arrayName,
    vtkOpenGLRenderWindow* context);

  /// The description of bricks for vtkPSLStripeCompositer::ShareBricks(): extent, origin and
  /// spacing, 12 values a brick.
  static std::vector<double> DescribeBricks(const std::vector<vtkImageData*>& bricks);

  /**
   * Validate every rank's bricks (`grids`, this rank's `mine` from index `firstMine`) and give
   * this rank's volumes the world bounds they own (half-open, closed on the whole extent's far
   * faces). False with `error` set when the bricks do not tile one extent (`whole`).
   */
  bool AssignBricks(const std::vector<vtkImageData*>& mine,
    const std::vector<psl::BrickGrid>& grids, std::size_t firstMine, psl::Extent& whole,
    std::string& error);

  /**
   * The rows of an H-row viewport (world-to-device matrix `wcdc`, row-major) that the actors'
   * chunks inside this rank's first `bricks` volumes can reach (each chunk's world box clipped to
   * the brick); `bricks` 0: every chunk (distributed surfaces). Empty when none. `columns`, if
   * given: the columns of a W-column viewport they can reach, likewise.
   */
  psl::RowRange RowsReached(const std::vector<vtkActor*>& actors, const double wcdc[16], int H,
    std::size_t bricks, bool volumeMode, const std::string& vectorArray, int W = 0,
    psl::RowRange* columns = nullptr);

  /// The texture bytes of the valid volumes.
  double GetVolumeTextureBytes() const;

  /**
   * Release the GPU resources. With `contextLost` (the window's display is gone) the handles
   * are dropped without GL calls.
   */
  void ReleaseGraphicsResources(vtkWindow* w, bool contextLost);

protected:
  vtkPSLSurfaceGeometry();
  ~vtkPSLSurfaceGeometry() override;

private:
  vtkPSLSurfaceGeometry(const vtkPSLSurfaceGeometry&) = delete;
  void operator=(const vtkPSLSurfaceGeometry&) = delete;

  vtkNew<vtkPSLSurfaceInput> Input;
  std::string MaskArrayName;
  std::map<vtkProp*, std::unique_ptr<Surface>> Surfaces;
  std::vector<std::unique_ptr<Volume>> Volumes; // [0]: VectorVolume, then extra bricks
};

#endif
