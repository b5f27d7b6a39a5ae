// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file psl_coverage.h
 * @brief Coverage of a coarse pixel grid by triangles: the CPU rasteriser of pixel counting.
 *
 * Pixel-counting load balancing needs the covered pixels per row of a down-sampled render of the
 * LIC surfaces. For small surfaces rasterising on the CPU is cheaper than a GL draw with a
 * software rasteriser's per-triangle set-up (the teapot's 6,400 triangles: 0.5 ms against
 * 1.1 ms with llvmpipe); large surfaces are counted with GL.
 */
#ifndef psl_coverage_h
#define psl_coverage_h

#include <vector>

namespace psl {
/**
 * Mark the pixels of a cw x ch grid (row-major, row 0 at the bottom) whose centres lie inside a
 * triangle. `pts` holds x, y, z per point (model coordinates), `tris` three point indices per
 * triangle, `m` the model-to-clip matrix (row-major 4x4, OpenGL clip conventions: -w <= x, y, z
 * <= w). Triangles with a vertex behind the eye, outside the near/far range or more than a million
 * pixels off the grid are skipped (the count is an estimate for load balancing); out-of-range
 * indices are ignored. `cov` must hold
 * cw * ch bytes; covered pixels are set to 1, the others are left as they are.
 */
void RasteriseCoverage(const std::vector<float>& pts, const std::vector<unsigned int>& tris,
  const double m[16], int cw, int ch, std::vector<unsigned char>& cov);
}

#endif
