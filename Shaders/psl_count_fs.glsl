//VTK::System::Dec
//VTK::Output::Dec
// Pixel counting: only the depth matters; the colour is a constant.
void main()
{
  gl_FragData[0] = vec4(1.0);
}
