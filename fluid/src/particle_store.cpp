// Particle columns and stable handles: append, permute all columns together, compact on removal.
#include "particle_store.h"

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
    return ParticleId{s, slotGeneration_[s]};
}

template <class T>
void ParticleStore::permuteColumn(std::vector<T>& column, std::vector<T>& scratch, const std::vector<int>& order) {
    const std::size_t n = column.size();
    scratch.resize(n);
    for (std::size_t i = 0; i < n; ++i) scratch[i] = column[static_cast<std::size_t>(order[i])];
    column.swap(scratch);
}

void ParticleStore::permute(const std::vector<int>& order) {
    permuteColumn(position, scratchVec2_, order);
    permuteColumn(previous, scratchVec2_, order);
    permuteColumn(velocity, scratchVec2_, order);
    permuteColumn(material, scratchMaterial_, order);
    permuteColumn(color, scratchU32_, order);
    permuteColumn(userData, scratchU64_, order);
    permuteColumn(slot, scratchU32_, order);
    permuteColumn(object, scratchI32_, order);
    for (int i = 0; i < size(); ++i) slotIndex_[slot[static_cast<std::size_t>(i)]] = i;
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
}

int ParticleStore::indexOf(ParticleId id) const {
    if (id.slot >= slotIndex_.size() || slotGeneration_[id.slot] != id.generation) return -1;
    return slotIndex_[id.slot];
}

ParticleId ParticleStore::idAt(int index) const {
    const std::uint32_t s = slot[static_cast<std::size_t>(index)];
    return ParticleId{s, slotGeneration_[s]};
}

}  // namespace fluid
