//VTK::System::Dec
//VTK::Output::Dec
// Shading stage: blends the LIC intensity with the lit surface colour and writes the projection
// depth, so the LIC surface composites with the other geometry through the depth test.
//PSL::Defines
// PSL_COLOR_MODE: 0 blend, 1 multiply. PSL_WRITE_DEPTH: 1 writes the projection depth (into the
// renderer's framebuffer); 0 into a target that already shares the projection depth (keeps the
// early depth test, so uncovered pixels cost nothing).
uniform sampler2D licTex;     // R32F
uniform sampler2D colorTex;   // RGBA8 lit surface colour
uniform sampler2D depthTex;   // projection depth
uniform vec2 fragOffset;      // texel = gl_FragCoord.xy + fragOffset
uniform vec2 stretch;         // (lo, 1 / (hi - lo)) or (0, 1)
uniform float licIntensity;   // 0: plain surface, 1: LIC only

void main()
{
  ivec2 q = ivec2(floor(gl_FragCoord.xy + fragOffset));
  float d = texelFetch(depthTex, q, 0).r;
  if (d >= 1.0)
  {
    discard;
  }
  float L = clamp((texelFetch(licTex, q, 0).r - stretch.x) * stretch.y, 0.0, 1.0);
  vec3 c = texelFetch(colorTex, q, 0).rgb;
#if PSL_COLOR_MODE == 1
  vec3 o = c * mix(1.0, 2.0 * L, licIntensity);
#else
  vec3 o = mix(c, vec3(L), licIntensity);
#endif
  gl_FragData[0] = vec4(clamp(o, 0.0, 1.0), 1.0);
#if PSL_WRITE_DEPTH
  gl_FragDepth = d;
#endif
}
