// Particle columns and stable handles: append, permute all columns together, compact on removal.
#include "particle_store.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "passes/parallel_loops.h"

namespace fluid {

ParticleId ParticleStore::add(Vec2 pos, Vec2 vel, MaterialId mat, std::uint32_t col, std::uint64_t user,
                              std::int32_t objectId) {
    std::uint32_t s;
    if (!freeSlots_.empty()) {
        s = freeSlots_.back();
        freeSlots_.pop_back();
    } else {
        s = static_cast<std::uint32_t>(slotIndex_.size());
        slotIndex_.push_back(-1);
        slotGeneration_.push_back(0);
    }
    slotIndex_[s] = size();
    position.push_back(pos);
    previous.push_back(pos);
    velocity.push_back(vel);
    material.push_back(mat);
    color.push_back(col);
    userData.push_back(user);
    slot.push_back(s);
    object.push_back(objectId);
    if (hasDeathTime_) deathTime.push_back(std::numeric_limits<double>::infinity());
    if (hasBirth_) birth.push_back(nextBirth_++);
    if (hasStepStart_) stepStart.push_back(pos);
    return ParticleId{s, slotGeneration_[s]};
}

void ParticleStore::reserveMore(std::size_t extra) {
    const std::size_t needed = position.size() + extra;
    if (needed <= position.capacity()) return;
    // Exact for one big fill; geometric for many small ones (no quadratic copying).
    const std::size_t n = std::max(needed, position.capacity() + position.capacity() / 2);
    position.reserve(n);
    previous.reserve(n);
    velocity.reserve(n);
    material.reserve(n);
    color.reserve(n);
    userData.reserve(n);
    slot.reserve(n);
    object.reserve(n);
    if (hasDeathTime_) deathTime.reserve(n);
    if (hasBirth_) birth.reserve(n);
    if (hasStepStart_) stepStart.reserve(n);
}

void ParticleStore::enableDeathTime() {
    if (hasDeathTime_) return;
    hasDeathTime_ = true;
    deathTime.reserve(position.capacity());
    deathTime.assign(position.size(), std::numeric_limits<double>::infinity());
}

void ParticleStore::enableBirth() {
    if (hasBirth_) return;
    hasBirth_ = true;
    birth.reserve(position.capacity());
    birth.resize(position.size());
    for (std::uint64_t& b : birth) b = nextBirth_++;
}

void ParticleStore::enableStepStart() {
    if (hasStepStart_) return;
    hasStepStart_ = true;
    stepStart.reserve(position.capacity());
    stepStart = position;
}

void ParticleStore::disableStepStart() {
    hasStepStart_ = false;
    std::vector<Vec2>().swap(stepStart);
}

template <class T>
void ParticleStore::permuteColumn(std::vector<T>& column, std::vector<T>& scratch, const std::vector<int>& order,
                                  TaskSystem& tasks) {
    scratch.resize(column.size());
    const T* in = column.data();
    T* out = scratch.data();
    const int* o = order.data();
    forEachParticleRange(tasks, static_cast<int>(column.size()), [&](int begin, int end) {
        for (int i = begin; i < end; ++i) out[i] = in[o[i]];
    });
    column.swap(scratch);
}

void ParticleStore::permute(const std::vector<int>& order, TaskSystem& tasks) {
    permuteColumn(position, scratchVec2_, order, tasks);
    permuteColumn(previous, scratchVec2_, order, tasks);
    permuteColumn(velocity, scratchVec2_, order, tasks);
    permuteColumn(material, scratchMaterial_, order, tasks);
    permuteColumn(color, scratchU32_, order, tasks);
    permuteColumn(userData, scratchU64_, order, tasks);
    permuteColumn(slot, scratchU32_, order, tasks);
    permuteColumn(object, scratchI32_, order, tasks);
    if (hasDeathTime_) permuteColumn(deathTime, scratchDouble_, order, tasks);
    if (hasBirth_) permuteColumn(birth, scratchU64_, order, tasks);
    if (hasStepStart_) permuteColumn(stepStart, scratchVec2_, order, tasks);
    // slot is a permutation of live slots, so the writes are disjoint.
    forEachParticleRange(tasks, size(), [&](int begin, int end) {
        for (int i = begin; i < end; ++i) slotIndex_[slot[static_cast<std::size_t>(i)]] = i;
    });
}

void ParticleStore::removeMarked(const std::vector<std::uint8_t>& remove) {
    std::size_t out = 0;
    for (std::size_t i = 0; i < position.size(); ++i) {
        if (remove[i]) {
            const std::uint32_t s = slot[i];
            slotIndex_[s] = -1;
            ++slotGeneration_[s];
            freeSlots_.push_back(s);
            continue;
        }
        position[out] = position[i];
        previous[out] = previous[i];
        velocity[out] = velocity[i];
        material[out] = material[i];
        color[out] = color[i];
        userData[out] = userData[i];
        slot[out] = slot[i];
        object[out] = object[i];
        if (hasDeathTime_) deathTime[out] = deathTime[i];
        if (hasBirth_) birth[out] = birth[i];
        if (hasStepStart_) stepStart[out] = stepStart[i];
        slotIndex_[slot[i]] = static_cast<std::int32_t>(out);
        ++out;
    }
    position.resize(out);
    previous.resize(out);
    velocity.resize(out);
    material.resize(out);
    color.resize(out);
    userData.resize(out);
    slot.resize(out);
    object.resize(out);
    if (hasDeathTime_) deathTime.resize(out);
    if (hasBirth_) birth.resize(out);
    if (hasStepStart_) stepStart.resize(out);
}

int ParticleStore::indexOf(ParticleId id) const {
    if (id.slot >= slotIndex_.size() || slotGeneration_[id.slot] != id.generation) return -1;
    return slotIndex_[id.slot];
}

ParticleId ParticleStore::idAt(int index) const {
    const std::uint32_t s = slot[static_cast<std::size_t>(index)];
    return ParticleId{s, slotGeneration_[s]};
}

namespace {
// Checks that every column but the handle table (visited by forEachColumn too) has length n.
// Every column but the handle table and the optional ones is n long.
struct ColumnLengths {
    const void* exempt[6];
    std::size_t n;
    bool ok = true;
    template <class T>
    void operator()(const char*, const std::vector<T>& column) {
        const void* c = &column;
        for (const void* e : exempt)
            if (c == e) return;
        ok = ok && column.size() == n;
    }
    template <class T>
    void operator()(const char*, const T&) {}  // flags and counters
};
}  // namespace

const char* ParticleStore::inconsistency() const {
    const std::size_t n = position.size();
    ColumnLengths lengths{{&slotIndex_, &slotGeneration_, &freeSlots_, &deathTime, &birth, &stepStart}, n};
    forEachColumn(lengths);
    if (!lengths.ok) return "the particle columns differ in length";
    if (deathTime.size() != (hasDeathTime_ ? n : 0) || birth.size() != (hasBirth_ ? n : 0) ||
        stepStart.size() != (hasStepStart_ ? n : 0))
        return "an optional particle column does not match its flag";
    for (double t : deathTime)
        if (std::isnan(t)) return "a particle's death time is not a number";
    for (std::uint64_t b : birth)
        if (b >= nextBirth_) return "a particle's birth number is not below the next one";
    for (const Vec2& x : stepStart)
        if (!isFinite(x)) return "a particle's step-start position is not finite";
    const std::size_t slots = slotIndex_.size();
    if (slotGeneration_.size() != slots)
        return "the handle table's index and generation columns differ in length";
    if (n > slots) return "there are more particles than handle slots";
    for (std::size_t i = 0; i < n; ++i)
        if (slot[i] >= slots || slotIndex_[slot[i]] != static_cast<std::int32_t>(i))
            return "a particle's handle slot does not map back to it";
    // Each particle's slot maps to it, so n slots are taken; all the others must be free, once each.
    std::size_t taken = 0;
    for (std::int32_t index : slotIndex_) {
        if (index < -1 || index >= static_cast<std::int32_t>(n))
            return "the handle table holds an index out of range";
        taken += index >= 0;
    }
    if (taken != n || freeSlots_.size() != slots - n)
        return "the free-slot list does not match the handle table";
    std::vector<std::uint8_t> listed(slots, 0);
    for (std::uint32_t s : freeSlots_) {
        if (s >= slots || slotIndex_[s] != -1 || listed[s])
            return "the free-slot list names a taken or repeated slot";
        listed[s] = 1;
    }
    return nullptr;
}

}  // namespace fluid
