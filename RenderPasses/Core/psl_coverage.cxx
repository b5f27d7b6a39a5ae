// SPDX-License-Identifier: BSD-3-Clause
#include "psl_coverage.h"

#include <algorithm>
#include <cmath>

namespace psl {
void RasteriseCoverage(const std::vector<float>& pts, const std::vector<unsigned int>& tris,
  const double m[16], int cw, int ch, std::vector<unsigned char>& cov)
{
  const std::size_t np = pts.size() / 3;
  std::vector<float> win(3 * np);
  std::vector<unsigned char> ok(np);
  for (std::size_t i = 0; i < np; ++i)
  {
    const double p[3] = { pts[3 * i], pts[3 * i + 1], pts[3 * i + 2] };
    double c[4];
    for (int r = 0; r < 4; ++r)
    {
      c[r] = m[4 * r] * p[0] + m[4 * r + 1] * p[1] + m[4 * r + 2] * p[2] + m[4 * r + 3];
    }
    ok[i] = c[3] > 1e-12 && std::abs(c[2]) <= c[3] ? 1 : 0;
    const double iw = c[3] > 1e-12 ? 1.0 / c[3] : 0.0;
    const double wx = (c[0] * iw + 1.0) * 0.5 * cw, wy = (c[1] * iw + 1.0) * 0.5 * ch;
    // beyond a million pixels the float edge functions lose their meaning: skip such triangles
    ok[i] = ok[i] && std::abs(wx) < 1e6 && std::abs(wy) < 1e6 ? 1 : 0;
    win[3 * i] = static_cast<float>(ok[i] ? wx : 0.0);
    win[3 * i + 1] = static_cast<float>(ok[i] ? wy : 0.0);
  }
  for (std::size_t t = 0; t + 2 < tris.size(); t += 3)
  {
    const unsigned int a = tris[t], b = tris[t + 1], c = tris[t + 2];
    if (a >= np || b >= np || c >= np || !(ok[a] && ok[b] && ok[c]))
    {
      continue;
    }
    const float ax = win[3 * a], ay = win[3 * a + 1], bx = win[3 * b], by = win[3 * b + 1];
    const float cx = win[3 * c], cy = win[3 * c + 1];
    const float area = (bx - ax) * (cy - ay) - (by - ay) * (cx - ax);
    if (!(std::abs(area) > 0))
    {
      continue;
    }
    const float sgn = area > 0 ? 1.0f : -1.0f;
    // the pixels whose centres (x + 0.5, y + 0.5) lie in the triangle's bounding box
    auto clampf = [](float v) { return std::min(std::max(v, -1e6f), 1e6f); };
    auto ceili = [](float v) {
      const int i = static_cast<int>(v);
      return i + (v > static_cast<float>(i) ? 1 : 0);
    };
    auto floori = [](float v) {
      const int i = static_cast<int>(v);
      return i - (v < static_cast<float>(i) ? 1 : 0);
    };
    const int x0 = std::max(0, ceili(clampf(std::min(ax, std::min(bx, cx)) - 0.5f)));
    const int x1 = std::min(cw - 1, floori(clampf(std::max(ax, std::max(bx, cx)) - 0.5f)));
    const int y0 = std::max(0, ceili(clampf(std::min(ay, std::min(by, cy)) - 0.5f)));
    const int y1 = std::min(ch - 1, floori(clampf(std::max(ay, std::max(by, cy)) - 0.5f)));
    for (int y = y0; y <= y1; ++y)
    {
      const float py = y + 0.5f;
      for (int x = x0; x <= x1; ++x)
      {
        const float px = x + 0.5f;
        const float e0 = sgn * ((bx - ax) * (py - ay) - (by - ay) * (px - ax));
        const float e1 = sgn * ((cx - bx) * (py - by) - (cy - by) * (px - bx));
        const float e2 = sgn * ((ax - cx) * (py - cy) - (ay - cy) * (px - cx));
        if (e0 >= 0 && e1 >= 0 && e2 >= 0)
        {
          cov[static_cast<std::size_t>(y) * cw + x] = 1;
        }
      }
    }
  }
}
}
