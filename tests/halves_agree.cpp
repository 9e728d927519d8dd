// The light map's two methods must agree: every render of the light_map demo shows the
// multipass result in its left half and the multitexture result in its right half, and the
// two may differ per channel by at most the sum of how far each may be from the exact
// brick * light / 255 (B L / 255, B the DECAL of the filtered brick, L the filtered light):
//   multitexture: the brick's LINEAR filter (0.5) and DECAL lerp (128/255) put B off by 1.002,
//     the light's filter L by 0.5; MODULATE's 8-bit product rounds (128/255), the framebuffer
//     once more (0.5): |err| <= 1.002 L/255 + 0.5 B/255 + 0.002 + 0.502 + 0.5 <= 2.506;
//   multipass: pass 1 stores B rounded to a byte (1.002 + 0.5 = 1.502); the light is filtered
//     (0.5) and may be rounded to 8 bits before blending (0.5); the blend's 8-bit product
//     rounds (128/255) and a float blend rounds to the framebuffer (0.5):
//     |err| <= 1.502 + 1.0 + 0.006 + 0.502 + 0.5 <= 3.51;
// so the halves differ by at most 6.02 there, and bytes by at most 6. (The float arithmetic of
// the texture environment and interpolation adds below 0.01.) The lamp and the clear colour
// are the same flat colour in both halves.
// usage: halves_agree MAX_DIFFERENCE IMAGE.png...
#include "image.hpp"

#include <cstdio>
#include <cstdlib>
#include <string>

int main(int argc, char **argv) {
    if (argc < 3) {
        std::fprintf(stderr, "usage: halves_agree MAX_DIFFERENCE IMAGE.png...\n");
        return 2;
    }
    const int allowed = std::atoi(argv[1]);
    int status = 0;
    for (int a = 2; a < argc; ++a) {
        const gt::Image image = gt::read_png(argv[a]);
        const int half = image.width / 2;
        int worst = 0, worst_x = 0, worst_y = 0;
        for (int y = 0; y < image.height; ++y)
            for (int x = 0; x < half; ++x)
                for (int c = 0; c < 3; ++c) {
                    const size_t left = (static_cast<size_t>(y) * image.width + x) * 4 + c;
                    const int d = std::abs(image.rgba[left] - image.rgba[left + 4 * half]);
                    if (d > worst) worst = d, worst_x = x, worst_y = y;
                }
        std::printf("%s: the halves differ by at most %d (at %d, %d), allowed %d\n", argv[a], worst,
                    worst_x, worst_y, allowed);
        if (worst > allowed) status = 1;
    }
    return status;
}
