// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file psl_noise.h
 * @brief Deterministic, screen-anchored white noise for LIC.
 *
 * The noise value of a screen pixel depends only on its global pixel coordinates and a seed, so
 * every rank, stripe or tile that renders a pixel sees the same value for it. The same hash is used
 * to fill the GPU noise texture and by the CPU reference LIC.
 */
#ifndef psl_noise_h
#define psl_noise_h

#include <cstdint>
#include <vector>

namespace psl {
/// A 32-bit integer hash of a pixel (x, y) and a seed (a "lowbias32"-style avalanche mix).
std::uint32_t HashPixel(std::int32_t x, std::int32_t y, std::uint32_t seed);

/// The 8-bit noise value of global pixel (x, y): the top byte of HashPixel().
inline std::uint8_t NoiseByte(std::int32_t x, std::int32_t y, std::uint32_t seed)
{
  return static_cast<std::uint8_t>(HashPixel(x, y, seed) >> 24);
}

/**
 * Fill `out` (resized to w*h, row-major, row 0 at the bottom as in OpenGL) with the noise bytes of
 * the global pixel rectangle [x0, x0+w) x [y0, y0+h).
 */
void FillNoise(std::vector<std::uint8_t>& out, int x0, int y0, int w, int h, std::uint32_t seed);
}

#endif
