// SPDX-License-Identifier: BSD-3-Clause
#include "psl_tiles.h"

#include <cmath>

namespace psl {

TileFrame PlanTileFrame(const int scale[2], const double tile[4], const double viewport[4], int w,
  int h, std::string& why)
{
  TileFrame t;
  t.FullSize[0] = w;
  t.FullSize[1] = h;
  why.clear();
  if (scale[0] <= 1 && scale[1] <= 1)
  {
    return t;
  }
  const double eps = 1e-6;
  if (scale[0] != scale[1])
  {
    why = "tile scale " + std::to_string(scale[0]) + "x" + std::to_string(scale[1]) +
          " (the whole image's aspect is not the tile's)";
    return t;
  }
  if (std::fabs(viewport[0]) > eps || std::fabs(viewport[1]) > eps ||
      std::fabs(viewport[2] - 1) > eps || std::fabs(viewport[3] - 1) > eps)
  {
    why = "a renderer viewport other than the whole window";
    return t;
  }
  const int s = scale[0];
  int index[2];
  for (int k = 0; k < 2; ++k)
  {
    const double i = tile[k] * s;
    index[k] = static_cast<int>(std::lround(i));
    if (std::fabs(i - index[k]) > 1e-4 || std::fabs((tile[k + 2] - tile[k]) * s - 1) > 1e-4 ||
        index[k] < 0 || index[k] >= s)
    {
      why = "a tile viewport off the tile scale's grid";
      return t;
    }
  }
  if (static_cast<long long>(w) * s > MaxTiledImageSize ||
      static_cast<long long>(h) * s > MaxTiledImageSize)
  {
    why = "the whole image (" + std::to_string(w * s) + "x" + std::to_string(h * s) +
          ") is larger than " + std::to_string(MaxTiledImageSize) + " pixels";
    return t;
  }
  t.Tiled = true;
  for (int k = 0; k < 2; ++k)
  {
    t.Scale[k] = s;
    t.Index[k] = index[k];
  }
  t.FullSize[0] = w * s;
  t.FullSize[1] = h * s;
  t.Offset[0] = index[0] * w;
  t.Offset[1] = index[1] * h;
  return t;
}

void UntiledWindowCenter(const TileFrame& t, const double tileCenter[2], double center[2])
{
  for (int k = 0; k < 2; ++k)
  {
    const int s = t.Tiled ? t.Scale[k] : 1;
    center[k] = t.Tiled ? (tileCenter[k] - (2 * t.Index[k] + 1 - s)) / s : tileCenter[k];
  }
}

double UntiledViewAngle(const TileFrame& t, double tileAngle)
{
  if (!t.Tiled)
  {
    return tileAngle;
  }
  const double half = tileAngle * M_PI / 360.0;
  return std::atan(std::tan(half) * t.Scale[1]) * 360.0 / M_PI;
}

void UntiledProjection(const TileFrame& t, const double tile[16], double whole[16])
{
  for (int k = 0; k < 16; ++k)
  {
    whole[k] = tile[k];
  }
  if (!t.Tiled)
  {
    return;
  }
  for (int r = 0; r < 2; ++r)
  {
    const int s = t.Scale[r];
    const double shift = 2 * t.Index[r] + 1 - s;
    for (int c = 0; c < 4; ++c)
    {
      whole[4 * r + c] = (tile[4 * r + c] + shift * tile[12 + c]) / s;
    }
  }
}

double UntiledParallelScale(const TileFrame& t, double tileScale)
{
  return t.Tiled ? tileScale * t.Scale[1] : tileScale;
}

}
