//VTK::System::Dec
//VTK::Output::Dec
// Enhanced LIC: high-pass (sharpening) filter of the contrast-stretched first LIC pass, the input
// "noise" of the second pass. Matches psl::HighPass: hp = clamp(v + 2 (v - m), 0, 1) with m the mean
// of the covered (>= 0) pixels of the 3x3 neighbourhood. Runs on covered pixels only; the target is
// cleared to 0, which is how the reference reads uncovered (-1) texels.
uniform sampler2D licTex;   // R32F, -1 on uncovered pixels
uniform vec2 fieldSize;
uniform vec2 fragOffset;
uniform vec2 stretch;       // (lo, 1 / (hi - lo)) or (0, 1) for none

float S(float v)
{
  return clamp((v - stretch.x) * stretch.y, 0.0, 1.0);
}

void main()
{
  ivec2 q = ivec2(floor(gl_FragCoord.xy + fragOffset));
  ivec2 size = ivec2(fieldSize);
  float v = S(texelFetch(licTex, q, 0).r);
  float sum = 0.0;
  float n = 0.0;
  for (int dj = -1; dj <= 1; ++dj)
  {
    for (int di = -1; di <= 1; ++di)
    {
      ivec2 r = q + ivec2(di, dj);
      if (any(lessThan(r, ivec2(0))) || any(greaterThanEqual(r, size)))
      {
        continue;
      }
      float u = texelFetch(licTex, r, 0).r;
      if (u >= 0.0)
      {
        sum += S(u);
        n += 1.0;
      }
    }
  }
  float m = sum / max(n, 1.0);
  gl_FragData[0] = vec4(clamp(v + 2.0 * (v - m), 0.0, 1.0), 0.0, 0.0, 1.0);
}
