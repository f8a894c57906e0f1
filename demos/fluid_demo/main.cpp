// fluid-demo: runs a registered scene headless (DESIGN.md, "Contract of the executables"): progress on
// stderr, optional PNG frames, and with --json one summary object as the last line on stdout.
#include <cstdio>
#include <memory>
#include <string>

#include "command_line.h"
#include "frame_writer.h"
#include "run_report.h"
#include "scenes/scene_registry.h"
#include "step_stats.h"

namespace {

constexpr int kExitRuntimeError = 1;
constexpr int kExitUsage = 2;
constexpr int kProgressEvery = 10;

}  // namespace

int main(int argc, char** argv) {
    const fluid_demo::ParseResult parsed = fluid_demo::parseCommandLine(argc, argv);
    if (!parsed.ok) {
        std::fprintf(stderr, "fluid-demo: %s\n", parsed.error.c_str());
        return kExitUsage;
    }
    const fluid_demo::DemoOptions& options = parsed.options;
    if (options.help) {
        std::fputs(fluid_demo::helpText().c_str(), stdout);
        return 0;
    }
    if (options.list) {
        for (const scenes::SceneInfo& info : scenes::sceneList()) std::printf("%s\n", info.name);
        return 0;
    }

    fluid::Result<std::unique_ptr<scenes::Scene>> created = scenes::createScene(options.scene, options.sceneOptions);
    if (!created) {
        std::fprintf(stderr, "fluid-demo: cannot create scene %s: %s\n", options.scene.c_str(),
                     created.status.message().c_str());
        return kExitRuntimeError;
    }
    scenes::Scene& scene = *created.value;
    const int steps = options.steps >= 0 ? options.steps : scene.defaultSteps();
    scene.planSteps(steps);

    std::unique_ptr<fluid_demo::FrameWriter> frames;
    std::string error;
    int imageIndex = 0;
    if (!options.framesDir.empty()) {
        frames = std::make_unique<fluid_demo::FrameWriter>(options.framesDir, scene.name());
        if (!frames->prepare(error) || !frames->write(scene, imageIndex++, error)) {
            std::fprintf(stderr, "fluid-demo: %s\n", error.c_str());
            return kExitRuntimeError;
        }
        std::fprintf(stderr, "fluid-demo: writing frames to %s (every %d steps)\n", frames->folder().c_str(),
                     options.every);
    }

    std::fprintf(stderr, "fluid-demo: scene %s, %d particles, %d steps of %.6g s\n", scene.name(),
                 scene.world().particleCount(), steps, double(options.sceneOptions.dt));
    fluid_demo::StepStats stats;
    for (int i = 1; i <= steps && error.empty(); ++i) {
        const fluid::Status status = scene.step();
        if (!status) {
            error = "step " + std::to_string(i) + ": " + status.message();
            break;
        }
        stats.add(scene.lastStepMilliseconds(), scene.world().profile().substeps);
        if (!scene.measures().finite()) {
            error = "step " + std::to_string(i) + ": the state became non-finite (the library did not report it)";
            break;
        }
        if (i % kProgressEvery == 0 || i == steps) {
            std::fprintf(stderr, "  step %d/%d  particles %d  substeps %d  %.2f ms/step\n", i, steps,
                         scene.world().particleCount(), stats.lastSubsteps(),
                         stats.recentMeanMilliseconds(kProgressEvery));
        }
        if (frames && i % options.every == 0 && !frames->write(scene, imageIndex++, error)) break;
    }
    if (!error.empty()) std::fprintf(stderr, "fluid-demo: %s\n", error.c_str());
    if (frames) std::fprintf(stderr, "fluid-demo: %d frames in %s\n", imageIndex, frames->folder().c_str());

    if (options.json) {
        std::printf("%s\n", fluid_demo::jsonReport(scene, options, stats, error).c_str());
    } else {
        std::fputs(fluid_demo::textReport(scene, options, stats).c_str(), stdout);
    }
    std::fflush(stdout);
    return error.empty() ? 0 : kExitRuntimeError;
}
