// Internal state of a World: its def, materials, particle columns, grid, nozzles, each pass's
// scratch, and the profile. Shared by the world's source files and, later, the coupling library.
#pragma once

#include <cstdint>
#include <string>
#include <memory>
#include <vector>

#include "fluid/task_system.h"
#include "fluid/thread_pool.h"
#include "fluid/world.h"
#include "boundary_kernel.h"
#include "boundary_samples.h"
#include "emitter.h"
#include "material_table.h"
#include "neighbor_grid.h"
#include "nozzle.h"
#include "particle_store.h"
#include "passes/apply_springs.h"
#include "passes/apply_viscosity.h"
#include "passes/coarse_projection.h"
#include "spring_store.h"
#include "passes/relax_double_density.h"
#include "passes/relax_position_based.h"
#include "passes/row_pipeline.h"
#include "substep_planner.h"

namespace fluid {

// Snapshot: restoreSnapshot's staging buffers (world_snapshot.cpp), kept for the next restore so that
// rollback does not reallocate a whole state every time.
struct SnapshotStaging;
struct SnapshotStagingDeleter {
    void operator()(SnapshotStaging* staging) const;
};

struct World::Impl {
    WorldDef def;
    float spacing = 0.0f;
    float radius = 0.0f;
    LatticeSums lattice;
    float compressionC = 0.0f;
    float springScale = 0.0f;  ///< k_spring [1/s^2] per unit of modulus over density [m^2/s^2]
    MaterialTable materials;
    ParticleStore particles;
    NeighborGrid grid;
    std::vector<Nozzle> nozzles;
    std::vector<Emitter> emitters;
    struct Sink {
        SinkDef def;
        bool alive = true;
    };
    std::vector<Sink> sinks;
    /// A force applied by the game, waiting for the next step: the particle (by handle) and force/mass.
    struct PendingForce {
        ParticleId id;
        Vec2 acceleration;
    };
    std::vector<PendingForce> pendingForces;
    std::vector<DestructionEvent> destructionEvents;  // since the last step started
    bool paused = false;
    CoarseProjection coarseProjection;
    SubstepPlanner planner;
    StepProfile profile;
    double time = 0.0;
    SpringStore springs;
    /// An object's record: alive until destroyObject, and its particles' rest shape (by handle).
    struct ObjectRecord {
        bool alive = true;
        ObjectKind kind = ObjectKind::elastic;
        std::vector<ParticleId> ids;
        std::vector<Vec2> rest;
    };
    std::vector<ObjectRecord> objects;
    BoundaryKernel boundaryKernel;
    BoundarySamples boundaries;
    ProjectionSolids solids;  // this substep's solid pieces for the coarse projection
    SolidHooks* hooks = nullptr;  // set for the duration of a step(dt, hooks) call
    World* self = nullptr;        // the World this is the state of

    // Where the passes' parallel loops run: the game's TaskSystem, the world's own pool, or serial.
    SerialTaskSystem serialTasks;
    std::unique_ptr<ThreadPool> ownPool;
    TaskSystem* tasks = &serialTasks;
    RowPipeline rowPipeline;

    // Scratch, one per pass that needs it (one per worker for the passes that run in parallel).
    std::vector<ViscosityScratch> viscosityScratch;
    SpringScratch springScratch;
    std::vector<RelaxationScratch> relaxationScratch;
    PositionBasedScratch positionBasedScratch;  // relaxation (PressureMethod::positionBased) and XSPH
    std::vector<std::uint8_t> nonFinite;  // velocity pass: particles to drop
    std::vector<std::uint8_t> buried;     // solids pass: particles a collider asked to destroy
    int buriedCount = 0;
    std::vector<Vec2> fillSites;          // creation calls: lattice sites
    std::vector<std::uint8_t> sourceRemoval;  // lifetimes, sinks, the particle limit: particles to drop
    std::vector<std::uint64_t> birthScratch;  // the particle limit: oldest births
    std::vector<int> colorCandidates;         // colour mixing: a cell's neighbour candidates
    std::unique_ptr<SnapshotStaging, SnapshotStagingDeleter> snapshotStaging;  // restoreSnapshot's

    /// Removes the marked particles and every spring that loses an end (all removals go here, so no
    /// spring can point at a recycled handle slot, and every removal is reported as an event).
    void removeMarked(const std::vector<std::uint8_t>& remove, DestructionReason reason = DestructionReason::user);

    /// Ok when object id exists (created and not destroyed), else an error naming it.
    Status checkObject(ObjectId id) const {
        if (id < 0 || id >= static_cast<ObjectId>(objects.size()) || !objects[static_cast<std::size_t>(id)].alive)
            return Status::error("object " + std::to_string(id) + " does not exist (destroyed already?)");
        return Status::ok();
    }
};

}  // namespace fluid
