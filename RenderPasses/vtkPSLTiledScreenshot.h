// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkPSLTiledScreenshot
 * @brief   A frame's place in a screenshot rendered in tiles, and the camera of the whole image
 *          (private to the module).
 *
 * A screenshot larger than the window is rendered tile by tile (the window's TileScale and
 * TileViewport; psl_tiles.h). For each tile the pass renders the LIC of the whole image with the
 * camera the tiler narrowed undone (its WindowCenter and view angle, or IceT's explicit
 * projection), shades the tile's part, and draws everything else with the tile's camera. On one
 * rank, the later tiles of one screenshot shade the LIC the first computed while its key (what
 * it depends on) is unchanged.
 */
#ifndef vtkPSLTiledScreenshot_h
#define vtkPSLTiledScreenshot_h

#include "vtkNew.h"
#include "vtkSmartPointer.h"

#include "psl_stage_plan.h"
#include "psl_tiles.h"

#include <string>
#include <vector>

class vtkMatrix4x4;
class vtkObject;
class vtkRenderer;

class vtkPSLTiledScreenshot
{
public:
  vtkPSLTiledScreenshot();
  ~vtkPSLTiledScreenshot();

  /**
   * Plan the frame from the renderer's window; for a tile, keep the tile's camera and give the
   * renderer the whole image's. A line of `plan` says which; the warning (empty when none) says
   * why the tiles are shaded on their own when they cannot be rendered as the whole image.
   */
  std::string Begin(vtkRenderer* ren, psl::StagePlan& plan);

  /// The camera of the tile (`tile`) or of the whole image; nothing when not tiled.
  void UseTileCamera(vtkRenderer* ren, bool tile);
  /// Whether the renderer has the whole image's camera now.
  bool WholeImageCamera() const { return this->Whole; }

  /// The tile's camera for the scope's life (the delegate, the fallback), then the one before.
  class TileCameraScope
  {
  public:
    TileCameraScope(vtkPSLTiledScreenshot& tiles, vtkRenderer* ren)
      : Tiles(tiles)
      , Renderer(ren)
      , Whole(tiles.WholeImageCamera())
    {
      this->Tiles.UseTileCamera(ren, true);
    }
    ~TileCameraScope()
    {
      if (this->Whole)
      {
        this->Tiles.UseTileCamera(this->Renderer, false);
      }
    }
    TileCameraScope(const TileCameraScope&) = delete;
    void operator=(const TileCameraScope&) = delete;

  private:
    vtkPSLTiledScreenshot& Tiles;
    vtkRenderer* Renderer;
    bool Whole;
  };

  /// The LIC's viewport: the renderer's, or the whole image's with the origin moved.
  void FrameViewport(vtkRenderer* ren, int& w, int& h, int& x0, int& y0) const;
  const psl::TileFrame& Frame() const { return this->Tile; }

  ///@{
  /**
   * The whole image's key for this frame (empty when not tiled): the image, the camera of the
   * whole image, `settings` and the modification times of `objects` (the pass, the LIC props,
   * their mappers, inputs, lookup tables, the vector volume) and of the renderer's lights.
   * CanReuse(): the last frame was another tile of the same image, computed without an error.
   */
  std::vector<double> Key(vtkRenderer* ren, const std::vector<double>& settings,
    const std::vector<vtkObject*>& objects) const;
  bool CanReuse(const std::vector<double>& key) const;
  void Remember(const std::vector<double>& key, bool computed);
  ///@}

private:
  vtkPSLTiledScreenshot(const vtkPSLTiledScreenshot&) = delete;
  void operator=(const vtkPSLTiledScreenshot&) = delete;

  psl::TileFrame Tile;
  double TileCamera[4] = { 0, 0, 30, 1 };       // the tile's WindowCenter, ViewAngle, ParallelScale
  bool Whole = false;                           // the renderer has the whole image's camera
  vtkSmartPointer<vtkMatrix4x4> TileProjection; // a camera's explicit projection (IceT's)
  vtkNew<vtkMatrix4x4> WholeProjection;         // ... and the whole image's
  std::vector<double> LastKey;                  // the last frame's key, and its tile
  int LastTile[2] = { -1, -1 };
};

#endif
