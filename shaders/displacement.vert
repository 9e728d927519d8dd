#version 120
// Displacement mapping per vertex (slide "Displacement Mapping": "offsetting per vertex is easy
// in a vertex shader"). The vertex reads the height map itself (vertex texture fetch, at level
// 0: a vertex has no derivatives, so the LOD is given) and moves along the grid's normal, z:
//   p' = p + depth * h(s, t) * (0, 0, 1)
// gl_Normal is the displaced surface's normal, so a flat grid drawn with depth 0 is lit exactly
// like the displaced one (bump mapping per vertex) and differs only in its outline.
// Lighting is GL 2.1 section 2.14.1 for one directional light, as the fixed function computes
// it (common/ref/lighting.hpp models its float error): c = e + a_cm a_cs + a_cm a_cl
// + max(n . l, 0) d_cm d_cl, n and l normalized; alpha the material's diffuse alpha.
uniform sampler2D height_map;
uniform float depth;

void main() {
    float h = texture2DLod(height_map, gl_MultiTexCoord0.st, 0.0).r;
    vec4 p = vec4(gl_Vertex.xy, gl_Vertex.z + depth * h, 1.0);
    vec3 n = normalize(gl_NormalMatrix * gl_Normal);
    vec3 l = normalize(gl_LightSource[0].position.xyz);
    vec4 c = gl_FrontLightModelProduct.sceneColor + gl_FrontLightProduct[0].ambient +
             max(dot(n, l), 0.0) * gl_FrontLightProduct[0].diffuse;
    gl_FrontColor = vec4(clamp(c.rgb, 0.0, 1.0), gl_FrontMaterial.diffuse.a);
    gl_Position = gl_ModelViewProjectionMatrix * p;
}
