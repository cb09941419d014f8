//VTK::System::Dec
// Full-viewport quad of the distance-field ray caster: passes the normalised device
// coordinates of each corner on to the fragment shader, which casts one ray per pixel.
in vec4 ndCoordIn;
in vec2 texCoordIn;
out vec2 ndcXY;
void main()
{
  gl_Position = vec4(ndCoordIn.xy, 0.0, 1.0);
  ndcXY = 2.0 * texCoordIn - 1.0; // texCoordIn spans 0..1 where ndCoordIn spans -1..1
}
