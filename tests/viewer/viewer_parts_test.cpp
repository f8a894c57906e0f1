// The viewer's window-free pieces: camera, font, colours and command line.
#include <catch2/catch.hpp>

#include <set>
#include <string>
#include <vector>

#include "bitmap_font.h"
#include "camera.h"
#include "particle_colors.h"
#include "viewer_options.h"
#include "viewer_palette.h"

namespace {

viewer::ViewerParseResult parse(std::vector<std::string> args) {
    args.insert(args.begin(), "fluid-viewer");
    std::vector<char*> argv;
    for (std::string& a : args) argv.push_back(a.data());
    return viewer::parseViewerCommandLine(static_cast<int>(argv.size()), argv.data());
}

}  // namespace

TEST_CASE("the camera fits the view into the viewport with square pixels, y up, and inverts exactly", "[viewer]") {
    viewer::Camera camera;
    const fluid::Aabb view{{-1.0f, 0.0f}, {3.0f, 1.0f}};  // 4 m x 1 m
    camera.fit(view, SDL_Rect{100, 0, 400, 300});
    CHECK(camera.scale() == 100.0f);                      // width-limited: 400 px / 4 m
    const SDL_FPoint lower = camera.toPixels(view.lower), upper = camera.toPixels(view.upper);
    CHECK(lower.x == 100.0f);
    CHECK(upper.x == 500.0f);
    CHECK(lower.y - upper.y == 100.0f);                   // y up: the upper corner is higher on screen
    CHECK(0.5f * (lower.y + upper.y) == 150.0f);          // centred vertically
    const fluid::Vec2 back = camera.toWorld(lower.x, lower.y);
    CHECK(back.x == Approx(view.lower.x).margin(1e-6));
    CHECK(back.y == Approx(view.lower.y).margin(1e-6));
}

TEST_CASE("the scene view holds the tank, the content and a margin", "[viewer]") {
    scenes::SceneBounds bounds;
    bounds.tank = {{0.0f, 0.0f}, {2.0f, 1.0f}};
    const fluid::Aabb view = viewer::sceneView(bounds, {{0.5f, 0.2f}, {1.0f, 1.5f}});  // content above the lid
    CHECK(view.lower.x < 0.0f);
    CHECK(view.lower.y < 0.0f);
    CHECK(view.upper.x > 2.0f);
    CHECK(view.upper.y > 1.5f);
    CHECK(view.upper.y - 1.5f == Approx(0.04f * 2.0f));
}

TEST_CASE("every glyph the panel needs exists and differs from every other", "[viewer]") {
    const std::string chars = "0123456789ABCDEFGHIJKLMNOPQRSTUVWXYZ.:-/%()=_+, ";
    const std::uint8_t* unknown = viewer::glyphRows('?');
    REQUIRE(unknown != nullptr);
    std::set<std::vector<std::uint8_t>> seen;
    for (char c : chars) {
        const std::uint8_t* rows = viewer::glyphRows(c);
        REQUIRE(rows != nullptr);
        CHECK(rows != unknown);
        const std::vector<std::uint8_t> glyph(rows, rows + viewer::kGlyphHeight);
        for (std::uint8_t row : glyph) CHECK(row < (1u << viewer::kGlyphWidth));
        CHECK(seen.insert(glyph).second);  // no two characters share a picture
    }
    CHECK(viewer::glyphRows('a') == viewer::glyphRows('A'));
    CHECK(viewer::glyphRows('#') == unknown);
    CHECK(viewer::textWidth("ab", 2) == 22);
}

TEST_CASE("slow water is water-coloured for the screenshot check, fast water, walls and background are not",
          "[viewer]") {
    const auto water = [](std::uint32_t argb) {
        return viewer::looksLikeWater(std::uint8_t(argb >> 16), std::uint8_t(argb >> 8), std::uint8_t(argb));
    };
    CHECK(water(viewer::speedColor(0.0f)));
    CHECK(water(viewer::speedColor(1.0f)));
    CHECK(water(0xff3080ffu));  // MaterialDef's default colour
    CHECK_FALSE(water(viewer::speedColor(viewer::kSpeedFullScale)));
    CHECK_FALSE(water(viewer::speedColor(0.5f * viewer::kSpeedFullScale)));  // white
    const viewer::Rgb8 wall = viewer::kTankWallColor, background = viewer::kBackgroundColor;
    CHECK_FALSE(viewer::looksLikeWater(wall.r, wall.g, wall.b));
    CHECK_FALSE(viewer::looksLikeWater(background.r, background.g, background.b));
    CHECK(viewer::nextColorMode(viewer::nextColorMode(viewer::nextColorMode(viewer::ColorMode::speed))) ==
          viewer::ColorMode::speed);
}

TEST_CASE("the command line takes fluid-demo's scene flags and rejects bad values naming the flag", "[viewer]") {
    const viewer::ViewerParseResult good = parse({"--scene", "jelly_drop", "--particles=3000", "--threads", "2",
                                                  "--substeps", "8", "--dt", "0.01", "--window", "1280x720",
                                                  "--frames", "5", "--screenshot", "a.png", "--color", "density",
                                                  "--press", "> t", "--preset", "fast", "--projection=on",
                                                  "--pressure", "positionBased", "--iterations", "3", "--cohesion", "0",
                                                  "--near-ratio", "0.05", "--crates", "4", "--no-springs"});
    REQUIRE(good.ok);
    CHECK(good.options.scene == "jelly_drop");
    CHECK(good.options.sceneOptions.particles == 3000);
    CHECK(good.options.sceneOptions.threads == 2);
    CHECK(good.options.sceneOptions.substeps == 8);
    CHECK(good.options.sceneOptions.dt == 0.01f);
    CHECK(good.options.windowWidth == 1280);
    CHECK(good.options.windowHeight == 720);
    CHECK(good.options.frames == 5);
    CHECK(good.options.screenshot == "a.png");
    CHECK(good.options.color == viewer::ColorMode::density);
    CHECK(good.options.press == "> t");
    // The scene flags fluid-demo takes (scenes/scene_flags.h), parsed by the same code.
    const scenes::SceneOptions& so = good.options.sceneOptions;
    CHECK(so.preset == "fast");
    CHECK(so.projection == 1);
    CHECK(so.pressureMethod == fluid::PressureMethod::positionBased);
    CHECK(so.iterations == 3);
    CHECK(so.waterCohesion == 0.0f);
    CHECK(so.waterNearRatio == 0.05f);
    CHECK(so.crates == 4);
    CHECK(so.noSprings);

    const std::vector<std::pair<std::vector<std::string>, std::string>> bad = {
        {{"--particles", "0"}, "--particles"}, {{"--threads", "300"}, "--threads"},
        {{"--dt", "nan"}, "--dt"},             {{"--dt", "-1"}, "--dt"},
        {{"--substeps", "x"}, "--substeps"},   {{"--window", "960"}, "--window"},
        {{"--window", "10x10"}, "--window"},   {{"--frames", "0"}, "--frames"},
        {{"--scene", "nope"}, "--scene"},      {{"--color", "red"}, "--color"},
        {{"--frames"}, "--frames"},            {{"--bogus"}, "--bogus"},
        {{"--software=1"}, "--software"},      {{"--press", "x"}, "--press"},
        {{"--preset", "quick"}, "--preset"},   {{"--projection", "yes"}, "--projection"},
        {{"--pressure", "sph"}, "--pressure"}, {{"--iterations", "0"}, "--iterations"},
        {{"--cohesion", "2"}, "--cohesion"},   {{"--near-ratio", "-1"}, "--near-ratio"},
        {{"--no-springs=1"}, "--no-springs"},  {{"--crates", "-2"}, "--crates"},
    };
    for (const auto& [args, flag] : bad) {
        const viewer::ViewerParseResult r = parse(args);
        CHECK_FALSE(r.ok);
        CHECK(r.error.find(flag) != std::string::npos);
    }
}
