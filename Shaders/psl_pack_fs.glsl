//VTK::System::Dec
//VTK::Output::Dec
// LIC stage, before each convolution: the projected vectors and the noise packed into one RGBA32F
// texture of the field's size, texel for texel (rg: the vector, b: the noise texel at the field
// texel + noiseOffset). The LIC shader then reads the noise at a streamline's position with the
// vector it needs there for its next step: one bilinear fetch instead of two (Euler 1 fetch a
// step instead of 2, RK2 2 instead of 3, RK4 4 instead of 5), with the same bilinear weights.
uniform sampler2D vectorTex; // RG32F
uniform sampler2D noiseTex;  // R32F
uniform ivec2 noiseOffset;   // noise texel = field texel + noiseOffset

void main()
{
  ivec2 q = ivec2(gl_FragCoord.xy);
  vec2 v = texelFetch(vectorTex, q, 0).rg;
  float n = texelFetch(noiseTex, q + noiseOffset, 0).r;
  gl_FragData[0] = vec4(v, n, 0.0);
}
