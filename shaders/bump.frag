#version 110
// Bump mapping per pixel (slide "Bump mapping lighting"): the normal map stores
// n = (nx, ny, nz) in [-1, 1] as (n + 1) / 2; decode it, normalize the interpolated light
// vector (DOT3 cannot: it uses the interpolated one as is), and light the base colour:
//   c = max(n . l / |l|, 0) * base
// common/ref/scene.hpp (Shading::bump_diffuse) evaluates the same formula.
uniform sampler2D normal_map;
uniform sampler2D base;

void main() {
    vec3 n = texture2D(normal_map, gl_TexCoord[0].st).rgb * 2.0 - 1.0;
    vec3 l = normalize(gl_Color.rgb * 2.0 - 1.0);
    vec4 c = texture2D(base, gl_TexCoord[0].st);
    gl_FragColor = vec4(max(dot(n, l), 0.0) * c.rgb, c.a);
}
