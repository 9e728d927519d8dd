#version 120
// Displacement mapping happens per vertex (displacement.vert): each fragment takes the lit
// colour interpolated across its triangle, as the fixed function's smooth shading does.
void main() {
    gl_FragColor = gl_Color;
}
