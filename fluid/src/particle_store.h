// Particle columns (structure of arrays) and the stable-handle table. The one place that permutes or
// removes particles: every column moves together, so no pass ever re-sorts its own arrays.
#pragma once

#include <cstdint>
#include <vector>

#include "fluid/material_def.h"
#include "fluid/math.h"
#include "fluid/world.h"

namespace fluid {

class TaskSystem;

class ParticleStore {
public:
    int size() const { return static_cast<int>(position.size()); }

    /// Makes room for `extra` more particles in every column at once, so that a large fill takes
    /// exactly the memory it needs instead of the next power of two.
    void reserveMore(std::size_t extra);

    /// Appends one particle and returns its stable handle.
    ParticleId add(Vec2 pos, Vec2 vel, MaterialId mat, std::uint32_t col, std::uint64_t user,
                   std::int32_t objectId = -1);

    /// Reorders every column so that new index i holds old index order[i] (order is a permutation),
    /// in particle ranges on tasks.
    void permute(const std::vector<int>& order, TaskSystem& tasks);

    /// Removes every particle with remove[i] != 0, keeping the others in order.
    void removeMarked(const std::vector<std::uint8_t>& remove);

    /// Current index of a handle, -1 when destroyed.
    int indexOf(ParticleId id) const;
    /// Current index of the particle holding a handle slot, -1 when that slot is free.
    int indexOfSlot(std::uint32_t s) const { return slotIndex_[s]; }
    /// Number of handle slots (taken or free).
    std::size_t slotCount() const { return slotIndex_.size(); }
    ParticleId idAt(int index) const;

    /// Calls visit(name, array) on every column and then on the handle table (slot -> index,
    /// generation, free slots, in that order): all the store's state, for World snapshots.
    template <class Visitor>
    void forEachColumn(Visitor&& visit) { visitColumns(*this, visit); }
    template <class Visitor>
    void forEachColumn(Visitor&& visit) const { visitColumns(*this, visit); }
    /// Why the columns and the handle table could not have come from add/permute/removeMarked, or
    /// nullptr when they could: columns of one length, each particle's slot mapping back to it, every
    /// other slot free and listed once in the free list (snapshot validation).
    const char* inconsistency() const;

    // Columns, all size() long. Positions are local floats [m], velocities [m/s].
    // Every column must be listed in forEachColumn (snapshot), in visitColumns below.
    std::vector<Vec2> position;
    std::vector<Vec2> previous;  ///< position at the start of the substep (Clavet's xPrev)
    std::vector<Vec2> velocity;
    std::vector<MaterialId> material;
    std::vector<std::uint32_t> color;
    std::vector<std::uint64_t> userData;
    std::vector<std::uint32_t> slot;  ///< handle slot of each particle
    std::vector<std::int32_t> object; ///< object id of each particle, -1 = none

    // Optional columns: empty until a feature first needs them (enable*), then size() long and moved
    // with the others, so a scene that does not use the feature pays no memory for it.
    std::vector<double> deathTime;     ///< world time the particle expires [s]; +inf = never (lifetimes)
    std::vector<std::uint64_t> birth;  ///< creation sequence number (ParticleLimitPolicy::destroyOldest)
    std::vector<Vec2> stepStart;       ///< position at the start of the last step (render interpolation)

    /// Creates the deathTime column (every existing particle lives forever).
    void enableDeathTime();
    /// Creates the birth column; existing particles get sequence numbers in index order.
    void enableBirth();
    /// Creates the stepStart column from the current positions.
    void enableStepStart();
    /// Drops the stepStart column and its memory.
    void disableStepStart();
    bool hasDeathTime() const { return hasDeathTime_; }
    bool hasBirth() const { return hasBirth_; }
    bool hasStepStart() const { return hasStepStart_; }

private:
    bool hasDeathTime_ = false;
    bool hasBirth_ = false;
    bool hasStepStart_ = false;
    std::uint64_t nextBirth_ = 0;
    std::vector<double> scratchDouble_;

    template <class Self, class Visitor>
    static void visitColumns(Self& s, Visitor& visit) {
        visit("particle.position", s.position);
        visit("particle.previous", s.previous);
        visit("particle.velocity", s.velocity);
        visit("particle.material", s.material);
        visit("particle.color", s.color);
        visit("particle.userData", s.userData);
        visit("particle.slot", s.slot);
        visit("particle.object", s.object);
        visit("particle.slotIndex", s.slotIndex_);
        visit("particle.slotGeneration", s.slotGeneration_);
        visit("particle.freeSlots", s.freeSlots_);
        // The optional columns: each empty unless its flag is set.
        visit("particle.hasDeathTime", s.hasDeathTime_);
        visit("particle.hasBirth", s.hasBirth_);
        visit("particle.hasStepStart", s.hasStepStart_);
        visit("particle.nextBirth", s.nextBirth_);
        visit("particle.deathTime", s.deathTime);
        visit("particle.birth", s.birth);
        visit("particle.stepStart", s.stepStart);
    }
    template <class T>
    void permuteColumn(std::vector<T>& column, std::vector<T>& scratch, const std::vector<int>& order,
                       TaskSystem& tasks);

    // Handle table: slot -> current index (or -1) and generation; freed slots are reused (in
    // visitColumns too).
    std::vector<std::int32_t> slotIndex_;
    std::vector<std::uint32_t> slotGeneration_;
    std::vector<std::uint32_t> freeSlots_;
    // Scratch of permute(), one per element type, reused so that sorting allocates nothing.
    std::vector<Vec2> scratchVec2_;
    std::vector<MaterialId> scratchMaterial_;
    std::vector<std::uint32_t> scratchU32_;
    std::vector<std::uint64_t> scratchU64_;
    std::vector<std::int32_t> scratchI32_;
};

}  // namespace fluid
