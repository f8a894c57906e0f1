// Scene `pool_at_rest` (see pool_at_rest.h): closed tank, default material.
#include "scenes/pool_at_rest.h"

namespace scenes {

int PoolAtRest::defaultSteps() const { return framesFor(6.0, options().dt); }

fluid::Status PoolAtRest::build() {
    // The fluid has area kTankWidth * kDepth = 2 m^2: s = sqrt(2 / N), rounded so that a whole number of
    // spacings spans the depth (the lattice fills the box exactly).
    const float spacing = latticeSpacing(kTankWidth * kDepth, particleTarget(), kDepth);
    fluid::WorldDef def = worldDef(spacing);
    def.container.enabled = true;
    def.container.box = {{0.0f, 0.0f}, {kTankWidth, 2.0f * kDepth}};
    fluid::Status status = createWorld(def);
    if (!status) return status;

    fluid::Result<fluid::MaterialId> water = world().createMaterial(fluid::MaterialDef{});
    if (!water) return water.status;
    fluid::FillDef fill;
    fill.material = water.value;
    fluid::Result<int> filled = world().fillBox({{0.0f, 0.0f}, {kTankWidth, kDepth}}, fill);
    if (!filled) return filled.status;

    setBounds({def.container.box, false});
    return fluid::Status::ok();
}

HydrostaticFit PoolAtRest::hydrostaticFit() const {
    InteriorSet interior;
    classifyInterior(world(), bounds(), interior);
    return fitHydrostatic(world(), bounds(), interior);
}

void PoolAtRest::writeMetrics(JsonWriter& json) const {
    const DensityErrorSample density = measures().densityError();
    InteriorSet interior;
    classifyInterior(world(), bounds(), interior);
    const HydrostaticFit hydro = fitHydrostatic(world(), bounds(), interior);
    json.beginObject();
    json.key("spacing").number(world().spacing());
    json.key("mean_density_error").number(density.mean);
    json.key("max_density_error").number(density.max);
    json.key("density_frames").integer(measures().densityFrames());
    json.key("interior_particles").integer(density.interiorCount);
    json.key("surface_particles").integer(interior.surfaceCount);  // at the last frame: rho_i < 0.8 rho0
    json.key("hydrostatic_r2").number(hydro.fit.r2);
    json.key("pressure_slope").number(hydro.fit.slope);
    json.key("pressure_intercept").number(hydro.fit.intercept);
    json.key("surface_height").number(hydro.surfaceHeight);
    json.key("hydrostatic_particles").integer(hydro.particles);
    json.key("hydrostatic_bins").beginArray();
    for (const DepthBin& bin : hydro.bins) {
        json.beginObject();
        json.key("depth").number(bin.depth);
        json.key("pressure").number(bin.pressure);
        json.key("particles").integer(bin.particles);
        json.endObject();
    }
    json.endArray();
    json.endObject();
}

}  // namespace scenes
