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
#include <string>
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

///@{
/**
 * The white noise's values (GenerateNoiseTexture off): noise byte b is
 * WhiteNoiseOffset + WhiteNoiseScale b / 255, uniform over [0.09, 0.57], mean 0.33: the
 * built-in Surface LIC's default noise has that mean, and its LIC (40 steps) the spread of this
 * noise's LIC (its own per-pixel spread, 0.12, is smaller: its grains are correlated), so that
 * the LIC has the built-in's brightness and contrast at the built-in's settings
 * (docs/drop-in.md). A LIC stretch maps any affine change of the noise to the same image.
 */
constexpr float WhiteNoiseScale = 0.475f;
constexpr float WhiteNoiseOffset = 0.0915f;
inline float WhiteNoiseValue(std::uint8_t b)
{
  return WhiteNoiseOffset + WhiteNoiseScale * (static_cast<float>(b) / 255.0f);
}
///@}

/**
 * The generated noise (GenerateNoiseTexture, the built-in's noise controls), evaluated per global
 * pixel, so that it stays screen-anchored and the same on every rank:
 * - the pattern repeats every TextureSize pixels in x and y (the built-in tiles its texture);
 * - a grain is a block of GrainSize x GrainSize pixels with one value;
 * - Type 0 uniform, 1 Gaussian (the mean of 4 uniforms, rescaled to [0, 1]): a grain takes a
 *   value with probability ImpulseProbability, else ImpulseBackground; the value is quantised to
 *   Levels levels (level l of n: l / (n - 1); n = 1: the maximum) spread over [Min, Max];
 * - Type 2 Perlin (the built-in's sum of octaves): log2(GrainSize) octaves (at least one) of
 *   Gaussian grains of 2^k pixels, octave k weighted 0.1 + 0.9 / 2^(octaves - 1 - k), normalised
 *   to [0, 1] (Min, Max, Levels and the impulse controls are not used, as in the built-in).
 */
struct NoiseParams
{
  int Type = 1;                  ///< 0 uniform, 1 Gaussian, 2 Perlin
  int TextureSize = 128;         ///< period in pixels, [2, 4096]
  int GrainSize = 2;             ///< pixels, [1, TextureSize]
  double Min = 0.0, Max = 0.8;   ///< value range, in [0, 1]
  int Levels = 1024;             ///< quantisation, [1, 4096]
  double ImpulseProbability = 1; ///< [0, 1]
  double ImpulseBackground = 0;  ///< [0, 1]
  std::uint32_t Seed = 1;

  bool operator==(const NoiseParams& o) const;
  bool operator!=(const NoiseParams& o) const { return !(*this == o); }
};

/**
 * `p` with every value in its range, for a w x h viewport: non-finite values take the defaults,
 * others are clamped (TextureSize to [2, 4096], GrainSize to [1, min(TextureSize, max(w, h))],
 * Levels to [1, 4096], Min and Max to [0, 1] and swapped when Min > Max). `warnings` gets a line
 * for each value changed.
 */
NoiseParams SanitizeNoise(NoiseParams p, int w, int h, std::string& warnings);

/**
 * The oriented LIC's noise when GenerateNoiseTexture is off: sparse droplets, grains of 2 x 2
 * pixels of value 1 with probability 0.08 on a background of 0 (uniform, one level, repeating
 * every 4096 pixels), so that the streaks of neighbouring droplets along a streamline of the
 * default 10 px rarely overlap.
 */
NoiseParams DropletNoise(std::uint32_t seed);

/// The generated noise value in [0, 1] of global pixel (x, y); `p` sanitised.
float NoiseValue(std::int32_t x, std::int32_t y, const NoiseParams& p);

/// Fill `out` (w*h, row 0 at the bottom) with NoiseValue() of [x0, x0+w) x [y0, y0+h).
void FillGeneratedNoise(
  std::vector<float>& out, int x0, int y0, int w, int h, const NoiseParams& p);
}

#endif
