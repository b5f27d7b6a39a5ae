//VTK::System::Dec
//VTK::Output::Dec
// Anti-aliasing of the LIC (AntiAlias, the built-in's): one direction of its separable 3-tap
// filter, weights (0.141421356, 0.707106781, 0.141421356). Matches psl::AntiAlias: a pixel whose
// taps include an uncovered pixel (< 0: also where the LIC was not computed) or leave the field
// keeps its value. Runs on covered pixels only.
uniform sampler2D licTex; // R32F, -1 on uncovered pixels
uniform vec2 fieldSize;
uniform vec2 fragOffset;
uniform ivec2 direction; // (1, 0) horizontal, (0, 1) vertical

void main()
{
  ivec2 q = ivec2(floor(gl_FragCoord.xy + fragOffset));
  ivec2 size = ivec2(fieldSize);
  float v = texelFetch(licTex, q, 0).r;
  ivec2 lo = q - direction, hi = q + direction;
  float o = v;
  if (all(greaterThanEqual(lo, ivec2(0))) && all(lessThan(hi, size)))
  {
    float a = texelFetch(licTex, lo, 0).r;
    float b = texelFetch(licTex, hi, 0).r;
    if (a >= 0.0 && b >= 0.0)
    {
      o = 0.141421356 * a + 0.707106781 * v + 0.141421356 * b;
    }
  }
  gl_FragData[0] = vec4(o, 0.0, 0.0, 1.0);
}
