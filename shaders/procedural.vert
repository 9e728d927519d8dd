#version 110
// Procedural textures, vertex stage: the quad's texture coordinates go to the fragment
// stage, where the pattern is computed (procedural.frag).
void main() {
    gl_TexCoord[0] = gl_MultiTexCoord0;
    gl_Position = ftransform();
}
