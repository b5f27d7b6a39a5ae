// SPDX-License-Identifier: BSD-3-Clause
#include "psl_noise.h"

namespace psl {
std::uint32_t HashPixel(std::int32_t x, std::int32_t y, std::uint32_t seed)
{
  std::uint32_t h = static_cast<std::uint32_t>(x) * 0x8da6b343u;
  h ^= static_cast<std::uint32_t>(y) * 0xd8163841u;
  h ^= seed * 0xcb1ab31fu;
  // avalanche
  h ^= h >> 16;
  h *= 0x7feb352du;
  h ^= h >> 15;
  h *= 0x846ca68bu;
  h ^= h >> 16;
  return h;
}

void FillNoise(std::vector<std::uint8_t>& out, int x0, int y0, int w, int h, std::uint32_t seed)
{
  out.resize(static_cast<std::size_t>(w > 0 ? w : 0) * static_cast<std::size_t>(h > 0 ? h : 0));
  std::size_t k = 0;
  for (int j = 0; j < h; ++j)
  {
    for (int i = 0; i < w; ++i)
    {
      out[k++] = NoiseByte(x0 + i, y0 + j, seed);
    }
  }
}
}
