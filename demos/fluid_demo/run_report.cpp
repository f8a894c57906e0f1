// fluid-demo's report of a finished run (see run_report.h).
#include "run_report.h"

#include <cmath>
#include <cstdio>

#include "scenes/pressure_method_name.h"

namespace fluid_demo {

namespace {

double nsPerParticleSubstep(const scenes::Scene& scene, const StepStats& stats) {
    return stats.medianMilliseconds() * 1e6 / (double(scene.world().particleCount()) * stats.meanSubsteps());
}

}  // namespace

std::string jsonReport(const scenes::Scene& scene, const DemoOptions& options, const StepStats& stats,
                       const std::string& error) {
    const scenes::RunMeasures& m = scene.measures();
    scenes::JsonWriter json;
    json.beginObject();
    json.key("scene").string(scene.name());
    json.key("particles").integer(scene.world().particleCount());
    json.key("bodies").integer(scene.bodyCount());  // dynamic and kinematic Box2D bodies
    json.key("springs").integer(scene.world().springCount());
    json.key("steps").integer(stats.steps());
    json.key("dt").number(scene.options().dt);
    json.key("substeps").integer(stats.lastSubsteps());
    json.key("substeps_max").integer(stats.maxSubsteps());
    json.key("substeps_mean").number(stats.meanSubsteps());
    json.key("threads").integer(options.sceneOptions.threads);
    if (options.sceneOptions.preset.empty()) {
        json.key("preset").null();
    } else {
        json.key("preset").string(options.sceneOptions.preset);
    }
    const fluid::SolverDef& solver = scene.world().def().solver;
    json.key("pressure_method").string(scenes::pressureMethodName(solver.pressureMethod));
    json.key("iterations").integer(solver.pressureMethod == fluid::PressureMethod::positionBased
                                       ? solver.positionBased.iterations
                                       : solver.relaxationIterations);
    json.key("ms_per_step").number(stats.medianMilliseconds());
    json.key("ns_per_particle_substep").number(nsPerParticleSubstep(scene, stats));
    json.key("finite").boolean(m.finite());
    json.key("escaped").integer(m.maxEscaped());
    json.key("inside_bodies").integer(scene.maxInsideBodies());
    json.key("mean_density_error").number(m.densityError().mean);
    json.key("max_speed").number(m.maxSpeed());
    if (!error.empty()) json.key("error").string(error);
    json.key("metrics");
    scene.writeMetrics(json);
    json.endObject();
    return json.text();
}

std::string textReport(const scenes::Scene& scene, const DemoOptions& options, const StepStats& stats) {
    const scenes::RunMeasures& m = scene.measures();
    char buffer[768];
    std::snprintf(buffer, sizeof buffer,
                  "scene %s: %d particles, %d steps of %.6g s, threads %d\n"
                  "  %.3f ms/step (median after warm-up), substeps last %d / max %d / mean %.2f, %.1f ns per particle-substep\n"
                  "  finite %s, escaped %d (max over steps), max speed %.3f m/s, mean interior density error %.4f\n"
                  "  bodies %d, inside bodies %d (max over steps), springs %d\n",
                  scene.name(), scene.world().particleCount(), stats.steps(), double(scene.options().dt),
                  options.sceneOptions.threads, stats.medianMilliseconds(), stats.lastSubsteps(), stats.maxSubsteps(),
                  stats.meanSubsteps(), nsPerParticleSubstep(scene, stats), m.finite() ? "yes" : "NO",
                  m.maxEscaped(), m.maxSpeed(), m.densityError().mean, scene.bodyCount(), scene.maxInsideBodies(),
                  scene.world().springCount());
    std::string text = buffer;
    scenes::JsonWriter metrics;
    scene.writeMetrics(metrics);
    text += "  metrics " + metrics.text() + "\n";
    return text;
}

}  // namespace fluid_demo
