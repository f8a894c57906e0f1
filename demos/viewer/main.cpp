// fluid-viewer: opens a registered scene in an SDL2 window (see viewer_app.h and README.md, "Viewer").
#define SDL_MAIN_HANDLED
#include <cstdio>

#include "scenes/scene_registry.h"
#include "viewer_app.h"
#include "viewer_options.h"

int main(int argc, char** argv) {
    const viewer::ViewerParseResult parsed = viewer::parseViewerCommandLine(argc, argv);
    if (!parsed.ok) {
        std::fprintf(stderr, "fluid-viewer: %s\n", parsed.error.c_str());
        return 2;
    }
    if (parsed.options.help) {
        std::fputs(viewer::viewerHelpText().c_str(), stdout);
        return 0;
    }
    if (parsed.options.list) {
        for (const scenes::SceneInfo& info : scenes::sceneList()) std::printf("%s\n", info.name);
        return 0;
    }
    SDL_SetMainReady();
    viewer::ViewerApp app(parsed.options);
    return app.run();
}
