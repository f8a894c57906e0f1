// PNG frames of a scene for fluid-demo --frames: the tank, its walls, particles coloured by speed, and
// the outlines of every fixture of the scene's b2World (when it has one).
#pragma once

#include <string>
#include <utility>

#include "scenes/scene.h"

namespace fluid_demo {

class FrameWriter {
public:
    /// Particles at this speed and above are drawn red [m/s].
    static constexpr float kSpeedScale = 5.0f;
    /// Width of an image [px].
    static constexpr int kWidthPixels = 800;

    FrameWriter(std::string folder, std::string sceneName) : folder_(std::move(folder)), scene_(std::move(sceneName)) {}

    /// Creates the folder if missing; false with a message on failure.
    bool prepare(std::string& error) const;
    /// Writes <folder>/<scene>_<index, 5 digits>.png of the scene's current state.
    bool write(const scenes::Scene& scene, int index, std::string& error) const;

    const std::string& folder() const { return folder_; }

private:
    std::string folder_;
    std::string scene_;
};

}  // namespace fluid_demo
