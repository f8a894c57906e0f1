// PNG frames of a scene (see frame_writer.h), written with stb_image_write from Debian's libstb.
#include "frame_writer.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <system_error>

#include <stb_image_write.h>

#include "canvas.h"

namespace fluid_demo {

bool FrameWriter::prepare(std::string& error) const {
    std::error_code code;
    std::filesystem::create_directories(folder_, code);
    if (code) {
        error = "cannot create folder " + folder_ + ": " + code.message();
        return false;
    }
    return true;
}

bool FrameWriter::write(const scenes::Scene& scene, int index, std::string& error) const {
    const scenes::SceneBounds& bounds = scene.bounds();
    const fluid::World& world = scene.world();

    // The tank with a margin of 2% of its larger side, so the walls show.
    const float margin = 0.02f * std::max(bounds.width(), bounds.height());
    fluid::Aabb view = bounds.tank;
    view.lower = view.lower - fluid::Vec2{margin, margin};
    view.upper = view.upper + fluid::Vec2{margin, margin};
    Canvas canvas(view, kWidthPixels, Rgb{16, 18, 26});

    const Rgb wall{190, 190, 200};
    const fluid::Aabb& t = bounds.tank;
    const int thickness = 3;
    canvas.drawLine(t.lower, {t.lower.x, t.upper.y}, thickness, wall);
    canvas.drawLine({t.upper.x, t.lower.y}, t.upper, thickness, wall);
    canvas.drawLine(t.lower, {t.upper.x, t.lower.y}, thickness, wall);
    if (!bounds.openTop) canvas.drawLine({t.lower.x, t.upper.y}, t.upper, thickness, wall);

    // Slightly more than half a spacing, so a rest lattice reads as a solid body of water.
    const float radius = std::max(0.75f, 0.55f * world.spacing() * canvas.scale());
    const fluid::Vec2* x = world.positions();
    const fluid::Vec2* v = world.velocities();
    for (int i = 0; i < world.particleCount(); ++i) {
        canvas.fillDisc(x[i], radius, speedColor(fluid::length(v[i]), kSpeedScale));
    }

    char name[64];
    std::snprintf(name, sizeof name, "_%05d.png", index);
    const std::string path = (std::filesystem::path(folder_) / (scene_ + name)).string();
    if (!stbi_write_png(path.c_str(), canvas.width(), canvas.height(), 3, canvas.data(), canvas.width() * 3)) {
        error = "cannot write " + path;
        return false;
    }
    return true;
}

}  // namespace fluid_demo
