//VTK::System::Dec
//VTK::Output::Dec
// Sort-first assembly on the root: the other ranks' shaded stripes (RGBA8 + depth, depth 1 where
// uncovered) are drawn into the framebuffer with their depth, so they composite with the root's
// other props through the ordinary depth test.
uniform sampler2D colorTex; // RGBA8
uniform sampler2D depthTex; // R32F
uniform vec2 fragOffset;    // texel = gl_FragCoord.xy + fragOffset
void main()
{
  ivec2 q = ivec2(floor(gl_FragCoord.xy + fragOffset));
  float d = texelFetch(depthTex, q, 0).r;
  if (d >= 1.0)
  {
    discard;
  }
  gl_FragData[0] = texelFetch(colorTex, q, 0);
  gl_FragDepth = d;
}
