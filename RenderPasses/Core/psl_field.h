// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file psl_field.h
 * @brief The projected field of a stripe (what the projection stage writes and the LIC reads),
 *        as host arrays, and the covered pixels of a LIC result.
 *
 * A sort-last exchange (bricked vector fields, distributed surfaces) moves projected fields
 * between ranks: each rank projects its part, the pieces travel, and the ranks depth-composite
 * the pieces of their stripe. The projection stage then takes the composited field instead of
 * projecting.
 */
#ifndef psl_field_h
#define psl_field_h

#include <cstddef>
#include <vector>

namespace psl {
/// How the projection stage gets its field.
enum class FieldMode
{
  Project,     ///< it projects the LIC surfaces (the default)
  ProjectOnly, ///< it projects this rank's part only and reads it back (before the exchange)
  FromField    ///< it takes a composited ProjectedField
};

/// A w x h projected field, row-major from its first row.
struct ProjectedField
{
  std::vector<float> Vectors;        ///< 2 per pixel: the screen-space vector
  std::vector<unsigned char> Colors; ///< 4 per pixel: RGBA8 surface colour
  std::vector<float> Depth;          ///< 1 per pixel: window depth, 1 where uncovered
  void Resize(std::size_t pixels);
};

/// The covered pixels of a LIC result (a value >= 0 is covered, -1 is background).
struct LICCoverage
{
  std::vector<int> RowCounts;  ///< covered pixels of each row
  int Box[4] = { 0, 0, 0, 0 }; ///< their bounding box: x0, y0, x1, y1 (exclusive); 0s if none
};

/**
 * The coverage of `rows` rows of `w` LIC values (row-major). The box's rows count from
 * `rowOffset` (the rows' position in the caller's frame).
 */
LICCoverage CoverageOfLIC(const float* lic, int w, int rows, int rowOffset);
}

#endif
