// SPDX-License-Identifier: BSD-3-Clause
#include "psl_field.h"

#include <algorithm>

namespace psl {
void ProjectedField::Resize(std::size_t pixels)
{
  this->Vectors.resize(2 * pixels);
  this->Colors.resize(4 * pixels);
  this->Depth.resize(pixels);
}

LICCoverage CoverageOfLIC(const float* lic, int w, int rows, int rowOffset)
{
  LICCoverage c;
  c.RowCounts.assign(std::max(rows, 0), 0);
  int bx0 = w, by0 = 0, bx1 = 0, by1 = 0;
  bool any = false;
  for (int y = 0; y < rows; ++y)
  {
    const float* row = lic + static_cast<std::size_t>(y) * w;
    int first = -1, last = -1, count = 0;
    for (int x = 0; x < w; ++x)
    {
      if (row[x] >= 0)
      {
        first = first < 0 ? x : first;
        last = x;
        ++count;
      }
    }
    c.RowCounts[y] = count;
    if (first >= 0)
    {
      by0 = any ? by0 : y + rowOffset;
      any = true;
      bx0 = std::min(bx0, first);
      bx1 = std::max(bx1, last + 1);
      by1 = y + rowOffset + 1;
    }
  }
  if (any)
  {
    c.Box[0] = bx0;
    c.Box[1] = by0;
    c.Box[2] = bx1;
    c.Box[3] = by1;
  }
  return c;
}
}
