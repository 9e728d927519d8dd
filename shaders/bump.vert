#version 110
// Bump mapping, vertex stage: the texture coordinates, and the light vector in the primary
// colour, encoded (l + 1) / 2 as the DOT3 half of the demo receives it (demos/bump_mapping.c).
void main() {
    gl_TexCoord[0] = gl_MultiTexCoord0;
    gl_FrontColor = gl_Color;
    gl_Position = ftransform();
}
