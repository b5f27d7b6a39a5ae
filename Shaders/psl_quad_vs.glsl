//VTK::System::Dec
// Full-screen quad at a chosen depth. With the projection depth buffer attached and
// glDepthFunc(GL_GREATER), a quad at depth 1 only shades covered pixels (background pixels are
// rejected by the early depth test and cost almost nothing).
// Attribute names are those of vtkOpenGLQuadHelper's vertex buffer.
in vec4 ndCoordIn;
in vec2 texCoordIn;
uniform float quadDepth; // normalised device z of the quad
out vec2 texCoord;
void main()
{
  texCoord = texCoordIn;
  // both attributes describe the same full-screen quad; using both keeps either from being
  // optimised away (vtkOpenGLQuadHelper binds both)
  gl_Position = vec4(0.5 * (ndCoordIn.xy + (2.0 * texCoordIn - 1.0)), quadDepth, 1.0);
}
