//VTK::System::Dec
//VTK::Output::Dec
// Shading stage: blends the LIC intensity with the lit surface colour (psl::ShadeColor) and writes
// the projection depth, so the LIC surface composites with the other geometry through the depth
// test.
//PSL::Defines
// PSL_COLOR_MODE: 0 blend, 1 multiply, 2 lightness (CIELAB). PSL_COLOR_CONTRAST: 1 stretches the HSL lightness of the
// result (EnhanceContrast Color Only / LIC and Color). PSL_WRITE_DEPTH: 1 writes the projection depth (into the
// renderer's framebuffer); 0 into a target that already shares the projection depth (keeps the
// early depth test, so uncovered pixels cost nothing).
uniform sampler2D licTex;     // R32F
uniform sampler2D colorTex;   // RGBA8 lit surface colour
uniform sampler2D depthTex;   // projection depth
uniform vec2 fragOffset;      // texel = gl_FragCoord.xy + fragOffset
uniform vec2 stretch;         // (lo, 1 / (hi - lo)) or (0, 1)
uniform float licIntensity;   // blend: 0 plain surface, 1 LIC only
uniform float mapModeBias;    // multiply: the colour times clamp(LIC + bias, 0, 1)
#if PSL_COLOR_MODE == 2
uniform float licCenter;      // lightness: the stretched LIC's mean, the lightness kept there
#endif
uniform vec3 maskColor;       // masked pixels (colour alpha 0, written by the projection): ...
uniform float maskIntensity;  // ... the lit colour blended with maskColor by maskIntensity
#if PSL_COLOR_CONTRAST
uniform vec2 lightStretch;    // HSL lightness (lo, 1 / (hi - lo)): psl::StretchLightness

vec3 rgb2hsl(vec3 c)
{
  float mx = max(c.r, max(c.g, c.b));
  float mn = min(c.r, min(c.g, c.b));
  float l = 0.5 * (mx + mn);
  float d = mx - mn;
  if (d <= 0.0)
  {
    return vec3(0.0, 0.0, l);
  }
  float s = l > 0.5 ? d / (2.0 - mx - mn) : d / (mx + mn);
  float h = mx == c.r ? (c.g - c.b) / d + (c.g < c.b ? 6.0 : 0.0)
          : mx == c.g ? (c.b - c.r) / d + 2.0
                      : (c.r - c.g) / d + 4.0;
  return vec3(h / 6.0, s, l);
}

float hue2rgb(float p, float q, float t)
{
  t = fract(t);
  if (t < 1.0 / 6.0) return p + (q - p) * 6.0 * t;
  if (t < 0.5) return q;
  if (t < 2.0 / 3.0) return p + (q - p) * (2.0 / 3.0 - t) * 6.0;
  return p;
}

vec3 hsl2rgb(vec3 hsl)
{
  if (hsl.y <= 0.0)
  {
    return vec3(hsl.z);
  }
  float q = hsl.z < 0.5 ? hsl.z * (1.0 + hsl.y) : hsl.z + hsl.y - hsl.z * hsl.y;
  float p = 2.0 * hsl.z - q;
  return vec3(hue2rgb(p, q, hsl.x + 1.0 / 3.0), hue2rgb(p, q, hsl.x), hue2rgb(p, q, hsl.x - 1.0 / 3.0));
}
#endif

#if PSL_COLOR_MODE == 2
// psl::LICOntoCIELightness: the LIC moves the CIELAB lightness, hue and chroma are kept (the
// chroma reduced to the sRGB gamut's edge where needed)
float toLinear(float c)
{
  c = clamp(c, 0.0, 1.0);
  return c <= 0.04045 ? c / 12.92 : pow((c + 0.055) / 1.055, 2.4);
}
float toSRGB(float c)
{
  return c <= 0.0031308 ? 12.92 * c : 1.055 * pow(c, 1.0 / 2.4) - 0.055;
}
float labF(float t)
{
  return t > 0.008856452 ? pow(t, 1.0 / 3.0) : t / 0.12841855 + 0.13793103;
}
float labFInverse(float t)
{
  return t > 0.20689655 ? t * t * t : 0.12841855 * (t - 0.13793103);
}
vec3 rgb2lab(vec3 c)
{
  vec3 l = vec3(toLinear(c.r), toLinear(c.g), toLinear(c.b));
  float x = (0.4124564 * l.r + 0.3575761 * l.g + 0.1804375 * l.b) / 0.95047;
  float y = 0.2126729 * l.r + 0.7151522 * l.g + 0.0721750 * l.b;
  float z = (0.0193339 * l.r + 0.1191920 * l.g + 0.9503041 * l.b) / 1.08883;
  float fx = labF(x), fy = labF(y), fz = labF(z);
  return vec3(116.0 * fy - 16.0, 500.0 * (fx - fy), 200.0 * (fy - fz));
}
vec3 lab2linear(vec3 lab)
{
  float fy = (lab.x + 16.0) / 116.0;
  float x = 0.95047 * labFInverse(fy + lab.y / 500.0);
  float y = labFInverse(fy);
  float z = 1.08883 * labFInverse(fy - lab.z / 200.0);
  return vec3(3.2404542 * x - 1.5371385 * y - 0.4985314 * z,
    -0.9692660 * x + 1.8760108 * y + 0.0415560 * z,
    0.0556434 * x - 0.2040259 * y + 1.0572252 * z);
}
bool inGamut(vec3 l)
{
  return all(greaterThanEqual(l, vec3(-1e-4))) && all(lessThanEqual(l, vec3(1.0 + 1e-4)));
}
vec3 licOntoLightness(vec3 c, float lic, float intensity)
{
  vec3 lab = rgb2lab(c);
  lab.x = clamp(lab.x + 100.0 * intensity * (lic - licCenter), 0.0, 100.0);
  vec3 l = lab2linear(lab);
  if (!inGamut(l))
  {
    float lo = 0.0, hi = 1.0;
    for (int k = 0; k < 12; ++k)
    {
      float mid = 0.5 * (lo + hi);
      if (inGamut(lab2linear(vec3(lab.x, lab.yz * mid))))
      {
        lo = mid;
      }
      else
      {
        hi = mid;
      }
    }
    l = lab2linear(vec3(lab.x, lab.yz * lo));
  }
  l = clamp(l, 0.0, 1.0);
  return clamp(vec3(toSRGB(l.r), toSRGB(l.g), toSRGB(l.b)), 0.0, 1.0);
}
#endif

void main()
{
  ivec2 q = ivec2(floor(gl_FragCoord.xy + fragOffset));
  float d = texelFetch(depthTex, q, 0).r;
  if (d >= 1.0)
  {
    discard;
  }
  float L = clamp((texelFetch(licTex, q, 0).r - stretch.x) * stretch.y, 0.0, 1.0);
  vec4 ca = texelFetch(colorTex, q, 0);
  vec3 c = ca.rgb;
  if (ca.a < 0.5)
  {
    // masked (psl::MaskedColor): no LIC, no colour stretch (as the built-in)
    gl_FragData[0] = vec4(clamp(mix(c, maskColor, maskIntensity), 0.0, 1.0), 1.0);
#if PSL_WRITE_DEPTH
    gl_FragDepth = d;
#endif
    return;
  }
  // psl::ShadeColor
#if PSL_COLOR_MODE == 1
  vec3 o = c * clamp(L + mapModeBias, 0.0, 1.0);
#elif PSL_COLOR_MODE == 2
  vec3 o = licOntoLightness(c, L, licIntensity);
#else
  vec3 o = mix(c, vec3(L), licIntensity);
#endif
  o = clamp(o, 0.0, 1.0);
#if PSL_COLOR_CONTRAST
  vec3 hsl = rgb2hsl(o);
  hsl.z = clamp((hsl.z - lightStretch.x) * lightStretch.y, 0.0, 1.0);
  o = clamp(hsl2rgb(hsl), 0.0, 1.0);
#endif
  gl_FragData[0] = vec4(o, 1.0);
#if PSL_WRITE_DEPTH
  gl_FragDepth = d;
#endif
}
