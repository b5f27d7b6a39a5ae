// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file PSLTestScenes.h
 * @brief Scenes shared by the tests, the benchmark and the demo.
 *
 * - "teapot": the Utah teapot inside Crawfis' tornado, a vtkImageData vector volume sampled per
 *   fragment (the hybrid physical/device space method).
 * - "teapot-points": the same teapot with the tornado resampled to point vectors (vtkProbeFilter),
 *   the form ParaView's built-in Surface LIC needs.
 * - "slice": an oblique plane through the tornado volume with probed point vectors, coloured by
 *   the vector magnitude through a lookup table.
 */
#ifndef PSLTestScenes_h
#define PSLTestScenes_h

#include "psl_bricks.h"
#include "psl_lic_reference.h"

#include "vtkActor.h"
#include "vtkImageData.h"
#include "vtkPSLFrameReport.h"
#include "vtkParallelSurfaceLICPass.h"
#include "vtkPolyData.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"

#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <vector>

namespace psltest {
struct Scene
{
  vtkSmartPointer<vtkRenderWindow> Window;
  vtkSmartPointer<vtkRenderer> Renderer;
  vtkSmartPointer<vtkParallelSurfaceLICPass> Pass;
  vtkSmartPointer<vtkActor> Actor;      ///< the LIC surface
  vtkSmartPointer<vtkPolyData> Surface; ///< its polydata (world coordinates)
  vtkSmartPointer<vtkImageData> Volume; ///< the vector volume
};

/// Options of MakeScene.
struct SceneOptions
{
  int Width = 400;
  int Height = 400;
  int VolumeResolution = 64; ///< vector volume is N^3
  int TeapotResolution = 10;
  bool Offscreen = true;
};

/// Teapot (world coordinates, fits in [-0.9, 0.9]^3, +Z up) and the tornado volume on [-1,1]^3
/// (with `extent`: only that sub-extent of the n^3 samples is computed).
vtkSmartPointer<vtkPolyData> MakeTeapot(int resolution);
vtkSmartPointer<vtkImageData> MakeTornado(int n, int* extent = nullptr);
/// The extent of an image as a psl::Extent, and the samples of extent `e` as a brick of its own.
psl::Extent ImageExtent(vtkImageData* image);
vtkSmartPointer<vtkImageData> ExtractBrick(vtkImageData* image, const psl::Extent& e);
/// Resample the volume onto the surface's points (point vectors "Velocity").
vtkSmartPointer<vtkPolyData> Probe(vtkPolyData* surface, vtkImageData* volume);

/// Build a scene by name ("teapot", "teapot-points", "slice"); returns false for unknown names.
bool MakeScene(const std::string& name, const SceneOptions& opt, Scene& scene);

/// The scene named by the `--scene` argument (default teapot) with the default options, its name
/// in `name`; false, with a message, for an unknown name.
bool MakeSceneFromArgs(int argc, char* argv[], Scene& scene, std::string& name);

/// Print a check's line ending in PASS or FAIL; 1 if it failed, else 0.
int ReportCheck(const std::string& what, bool ok);

/// A field on the plane: world position p (z = 0) to a 3D vector v.
using PlaneField = std::function<void(const double p[3], double v[3])>;

/**
 * The analytic-field scene of the accuracy report and the stability tests: the square [-1,1]^2
 * (z = 0, `resolution` x `resolution` quads, normals +z) with point vectors "V" = field(p), seen
 * by a parallel camera along -z that maps it exactly onto a square viewport (Width == Height):
 * pixel (i, j) has its centre at world x = -1 + (i + 0.5) 2 / W, y = -1 + (j + 0.5) 2 / H, so a
 * linear field v = A (p - c) in world units is v = A (q - c_px) in pixels (q in pixels), with the
 * same A. Vectors are not normalised and not clamped (MaxVectorMagnitude 1e6 px per unit time),
 * contrast enhancement off, so the LIC stage integrates exactly the field. No other props.
 */
void MakePlaneScene(
  const PlaneField& field, const SceneOptions& opt, Scene& scene, int resolution = 64);

/**
 * The exact flow map on the plane scene: the end point in pixels, after time t (may be negative),
 * of the streamline from pixel position p0 of a w x h viewport, for the analytic field `field`
 * (a psl::FlowField with a closed-form flow map; natural coordinates = world coordinates) times
 * `rate`. Returns false if the exact streamline comes within 3 px of the image edge on the way
 * (checked at 16 points), or if the field has no closed form.
 */
bool ExactPlaneEnd(
  int field, double rate, const double p0[2], double t, int w, int h, double end[2]);

/// The default camera of the scenes (teapot seen from the front-left, slightly above).
void SetDefaultCamera(vtkRenderer* ren);

/// The image-space vector field and coverage the last frame's projection stage produced
/// (vtkPSLPassTesting::SetCaptureIntermediates() before the frame).
psl::VectorImage CapturedField(Scene& scene);

/// The pass's screen-anchored noise for a w x h viewport, as floats in [0, 1].
std::vector<float> ScreenNoise(Scene& scene, int w, int h);

/// Read back the window's RGB image (row 0 at the bottom) as floats in [0,1], 3 per pixel.
std::vector<float> ReadRGB(vtkRenderWindow* win, int& w, int& h);

/// Save the window's image to a PNG file.
bool SavePNG(vtkRenderWindow* win, const std::string& path);

/// Compare the window's image with a PNG baseline through vtkImageDifference; prints the error.
/// Returns the thresholded error (VTK's measure; < 0 if the baseline could not be read).
double CompareWithBaseline(vtkRenderWindow* win, const std::string& baseline);

/// Simple argument lookup: value after `--name`, or `def`.
std::string Arg(int argc, char* argv[], const std::string& name, const std::string& def = "");
bool HasFlag(int argc, char* argv[], const std::string& name);
/// Rank r's statistics of the pass's last frame (zeros when it had fewer ranks).
const vtkPSLRankStatistics& RankOf(vtkParallelSurfaceLICPass* pass, int r);
/// A stage's seconds in one of the statistics' maps (0 when the stage did not run).
double StageOf(const std::map<std::string, double>& seconds, const std::string& stage);
}

#endif
