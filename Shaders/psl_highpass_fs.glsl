//VTK::System::Dec
//VTK::Output::Dec
// Enhanced LIC: high-pass (sharpening) filter of the contrast-stretched first LIC pass, the input
// "noise" of the second pass. Matches psl::HighPass, the built-in's 3x3 kernel
// [-1 -1 -1; -1 9 -1; -1 -1 -1]: hp = clamp(9 v - the 8 neighbours, 0, 1); a pixel with a neighbour
// that is uncovered (< 0: also where the first pass was not computed) or outside the field keeps
// its value. Runs on covered pixels only; the target is cleared to 0, which is how the reference
// reads uncovered (-1) texels.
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
  float neighbours = 0.0;
  bool complete = true;
  for (int dj = -1; dj <= 1; ++dj)
  {
    for (int di = -1; di <= 1; ++di)
    {
      ivec2 r = q + ivec2(di, dj);
      float u = -1.0;
      if (all(greaterThanEqual(r, ivec2(0))) && all(lessThan(r, size)))
      {
        u = texelFetch(licTex, r, 0).r;
      }
      complete = complete && u >= 0.0;
      if (di != 0 || dj != 0)
      {
        neighbours += S(u);
      }
    }
  }
  float hp = complete ? clamp(9.0 * v - neighbours, 0.0, 1.0) : v;
  gl_FragData[0] = vec4(hp, 0.0, 0.0, 1.0);
}
