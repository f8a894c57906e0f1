// viewer-screenshot-check: checks that a fluid-viewer screenshot of dam_break shows the scene, and
// writes the synthetic images that prove the check can fail.
//
//   viewer-screenshot-check IMAGE                  exit 0 when IMAGE passes, 1 when it fails
//   viewer-screenshot-check --write-blank OUT W H  an all-black W x H PNG
//   viewer-screenshot-check --write-mirrored IN OUT  IN flipped left to right (the water then on the right)
//
// The checks: more than 2 distinct colours; water-coloured pixels (viewer::looksLikeWater) cover 2-40%
// of the picture; the tank (found by its exact wall colour) is at least 64 pixels wide; and inside the
// tank's x range the left half holds more than twice the water pixels of the right half plus 100 (the
// dam_break column starts against the left wall and has barely moved after a few frames).
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <set>
#include <string>
#include <vector>

#include <stb_image.h>
#include <stb_image_write.h>

#include "viewer_palette.h"

namespace {

struct Image {
    int width = 0;
    int height = 0;
    std::vector<unsigned char> rgb;  // rows of width * 3 bytes, top row first

    const unsigned char* at(int x, int y) const { return &rgb[(std::size_t(y) * width + x) * 3]; }
};

bool load(const char* path, Image& image) {
    int channels = 0;
    unsigned char* data = stbi_load(path, &image.width, &image.height, &channels, 3);
    if (!data) {
        std::fprintf(stderr, "viewer-screenshot-check: cannot read %s: %s\n", path, stbi_failure_reason());
        return false;
    }
    image.rgb.assign(data, data + std::size_t(image.width) * image.height * 3);
    stbi_image_free(data);
    return true;
}

bool savePng(const char* path, const Image& image) {
    if (stbi_write_png(path, image.width, image.height, 3, image.rgb.data(), image.width * 3)) return true;
    std::fprintf(stderr, "viewer-screenshot-check: cannot write %s\n", path);
    return false;
}

int check(const Image& image) {
    const viewer::Rgb8 wall = viewer::kTankWallColor;
    std::set<unsigned> colors;
    long long water = 0;
    int tankLeft = image.width, tankRight = -1;
    for (int y = 0; y < image.height; ++y) {
        for (int x = 0; x < image.width; ++x) {
            const unsigned char* p = image.at(x, y);
            if (colors.size() < 64) colors.insert(unsigned(p[0]) << 16 | unsigned(p[1]) << 8 | p[2]);
            if (viewer::looksLikeWater(p[0], p[1], p[2])) ++water;
            if (p[0] == wall.r && p[1] == wall.g && p[2] == wall.b) {
                tankLeft = std::min(tankLeft, x);
                tankRight = std::max(tankRight, x);
            }
        }
    }
    long long left = 0, right = 0;
    const int middle = (tankLeft + tankRight) / 2;
    for (int y = 0; y < image.height; ++y) {
        for (int x = tankLeft; x <= tankRight; ++x) {
            const unsigned char* p = image.at(x, y);
            if (!viewer::looksLikeWater(p[0], p[1], p[2])) continue;
            if (x < middle) ++left;
            if (x > middle) ++right;
        }
    }
    const double fraction = double(water) / (double(image.width) * image.height);
    std::printf("image %dx%d: %zu%s distinct colours, water %.2f%% of the image, tank x %d..%d, "
                "water left/right of the tank's middle %lld/%lld\n",
                image.width, image.height, colors.size(), colors.size() >= 64 ? "+" : "", 100.0 * fraction,
                tankLeft, tankRight, left, right);

    int failures = 0;
    const auto expect = [&failures](bool ok, const char* what) {
        if (!ok) {
            std::printf("FAIL: %s\n", what);
            ++failures;
        }
    };
    expect(colors.size() > 2, "more than 2 distinct colours (the picture is blank)");
    expect(fraction >= 0.02 && fraction <= 0.40, "water covers 2-40% of the picture");
    expect(tankRight - tankLeft >= 64, "the tank's walls are visible and at least 64 pixels apart");
    expect(left > 2 * right + 100, "clearly more water in the left half of the tank than in the right");
    if (failures == 0) std::printf("PASS\n");
    return failures == 0 ? 0 : 1;
}

int usage() {
    std::fprintf(stderr, "usage: viewer-screenshot-check IMAGE | --write-blank OUT W H | --write-mirrored IN OUT\n");
    return 2;
}

}  // namespace

int main(int argc, char** argv) {
    if (argc == 2) {
        Image image;
        return load(argv[1], image) ? check(image) : 1;
    }
    if (argc == 5 && std::string(argv[1]) == "--write-blank") {
        Image image;
        image.width = std::atoi(argv[3]);
        image.height = std::atoi(argv[4]);
        if (image.width <= 0 || image.height <= 0 || image.width > 8192 || image.height > 8192) return usage();
        image.rgb.assign(std::size_t(image.width) * image.height * 3, 0);
        return savePng(argv[2], image) ? 0 : 1;
    }
    if (argc == 4 && std::string(argv[1]) == "--write-mirrored") {
        Image in;
        if (!load(argv[2], in)) return 1;
        Image out = in;
        for (int y = 0; y < in.height; ++y) {
            for (int x = 0; x < in.width; ++x) {
                const unsigned char* p = in.at(in.width - 1 - x, y);
                unsigned char* q = &out.rgb[(std::size_t(y) * in.width + x) * 3];
                q[0] = p[0];
                q[1] = p[1];
                q[2] = p[2];
            }
        }
        return savePng(argv[3], out) ? 0 : 1;
    }
    return usage();
}
