// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file   psl_tiles.h
 * @brief  A frame rendered as one tile of a larger image, and the camera before it was tiled.
 *
 * A screenshot larger than the window (ParaView's SaveScreenshot with an ImageResolution beyond
 * the view, VTK's vtkWindowToImageFilter with a Scale) is rendered in tiles: the window's
 * TileScale is (s, s), its TileViewport the tile's part of the whole image, and the camera is
 * narrowed to the tile (WindowCenter moved by 2i + 1 - s, the view angle's tangent or the
 * parallel scale divided by s). The pass then renders the LIC of the whole image and shades the
 * tile's part of it: the noise is anchored to the whole image's pixels and the streaks run on
 * across the tile borders, so the tiled image equals a render of a view of the whole size.
 */
#ifndef psl_tiles_h
#define psl_tiles_h

#include <string>

namespace psl {

/// Where a frame's viewport lies in the whole image.
struct TileFrame
{
  bool Tiled = false;         ///< a tile of a larger image, rendered as the whole image's part
  int Scale[2] = { 1, 1 };    ///< the window's TileScale
  int Index[2] = { 0, 0 };    ///< the tile's column and row
  int FullSize[2] = { 0, 0 }; ///< the whole image in pixels (the tile's size when not tiled)
  int Offset[2] = { 0, 0 };   ///< the tile's lower-left pixel in the whole image
};

/// The largest whole image (width or height, pixels) rendered as one; larger ones fall back.
constexpr int MaxTiledImageSize = 16384;

/**
 * The frame of a w x h renderer whose window has TileScale `scale` and TileViewport `tile`
 * (x0, y0, x1, y1 in [0, 1]) and whose own viewport is `viewport`. Not tiled when the scale is
 * (1, 1). When the tiles cannot be rendered as the whole image, returns an untiled frame and
 * says why in `why` (the pass then shades each tile on its own): a renderer viewport other than
 * the whole window, a scale that differs in x and y (the whole image's aspect is not the tile's),
 * a tile viewport off the scale's grid, a whole image beyond MaxTiledImageSize.
 */
TileFrame PlanTileFrame(const int scale[2], const double tile[4], const double viewport[4], int w,
  int h, std::string& why);

///@{
/**
 * The camera before it was narrowed to tile `t`: its WindowCenter, its view angle (degrees) and
 * its parallel scale, from the tile's. The inverse of the tiler's (vtkWindowToImageFilter):
 * WindowCenter_tile = s WindowCenter + 2i + 1 - s, tan(angle_tile / 2) = tan(angle / 2) / s,
 * ParallelScale_tile = ParallelScale / s.
 */
void UntiledWindowCenter(const TileFrame& t, const double tileCenter[2], double center[2]);
double UntiledViewAngle(const TileFrame& t, double tileAngle);
double UntiledParallelScale(const TileFrame& t, double tileScale);
///@}

/**
 * The projection of the whole image from the tile's (4x4, row-major, clip = P eye), for a camera
 * given an explicit projection (IceT's compositing pass sets one): the tile's x and y in clip
 * space are the whole image's scaled by s and moved by -(2i + 1 - s) w, so
 * row_x = (row_x' + (2i + 1 - s) row_w') / s, the same for y; z and w unchanged.
 */
void UntiledProjection(const TileFrame& t, const double tile[16], double whole[16]);

}

#endif
