// Scene `dam_break` (see dam_break.h): closed tank, default material, front sampled every frame.
#include "scenes/dam_break.h"

#include <cmath>

namespace scenes {

int DamBreak::defaultSteps() const { return framesFor(1.0, options().dt); }

fluid::Status DamBreak::build() {
    const float L = kColumnWidth;
    // The column has area 2 L^2: s = sqrt(2 L^2 / N), rounded so that a whole number of spacings spans L
    // (the lattice then fills the column exactly, and the front starts at Z = 1).
    const float spacing = latticeSpacing(2.0f * L * L, particleTarget(), L);
    fluid::WorldDef def = worldDef(spacing);
    def.container.enabled = true;
    def.container.box = {{0.0f, 0.0f}, {4.0f * L, 4.0f * L}};
    fluid::Status status = createWorld(def);
    if (!status) return status;

    fluid::Result<fluid::MaterialId> water = world().createMaterial(fluid::MaterialDef{});
    if (!water) return water.status;
    fluid::FillDef fill;
    fill.material = water.value;
    fluid::Result<int> filled = world().fillBox({{0.0f, 0.0f}, {L, 2.0f * L}}, fill);
    if (!filled) return filled.status;

    setBounds({def.container.box, false});
    timeScale_ = std::sqrt(2.0 * double(fluid::length(def.gravity)) / double(L));
    sampleFront();  // t = 0: the column's own face, Z = 1
    return fluid::Status::ok();
}

void DamBreak::sampleFront() {
    const fluid::Aabb& tank = bounds().tank;
    frontT_.push_back(world().time() * timeScale_);
    frontZ_.push_back(measureFrontPosition(world(), tank.lower.x, tank.lower.y) / kColumnWidth);
}

void DamBreak::afterStep() { sampleFront(); }

FrontComparison DamBreak::comparison() const {
    return compareFront(frontT_, frontZ_, kKoshizukaOka1996Front, kKoshizukaOka1996FrontCount, kCompareUpToT);
}

void DamBreak::writeMetrics(JsonWriter& json) const {
    const FrontComparison c = comparison();
    json.beginObject();
    json.key("column_width").number(kColumnWidth);
    json.key("spacing").number(world().spacing());
    json.key("front_max_rel_dev").number(c.maxRelativeDeviation);
    json.key("front_rms_rel_dev").number(c.rmsRelativeDeviation);
    json.key("front_points_compared").integer(c.pointsReached);
    json.key("front_dev").beginArray();
    for (const FrontDeviation& p : c.points) {
        json.beginObject();
        json.key("T").number(p.T);
        json.key("Z_exp").number(p.zExperiment);
        json.key("Z_sim").number(p.zSimulated);
        json.endObject();
    }
    json.endArray();
    json.key("front_T").numbers(frontT_);
    json.key("front_Z").numbers(frontZ_);
    json.endObject();
}

}  // namespace scenes
