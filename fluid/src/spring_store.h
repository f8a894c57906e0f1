// Springs between particles (Clavet et al. 2005 §5) in their own store: columns of endpoints (stable
// handle slots, so reordering particles needs no update), rest length, stiffness and kind, plus a
// pair-key table that finds the viscoelastic spring of a pair in constant time.
#pragma once

#include <cstdint>
#include <vector>

#include "spring_plasticity.h"

namespace fluid {

class ParticleStore;

/// What a spring does.
enum class SpringKind : std::uint8_t {
    viscoelastic,  ///< Algorithms 3 and 4: forms and breaks with the material, factor (1 - L/h)
    elastic,       ///< object spring with a fixed rest length
    plastic,       ///< object spring whose rest length yields (Algorithm 4)
};

class SpringStore {
public:
    int size() const { return static_cast<int>(slotA.size()); }
    bool empty() const { return slotA.empty(); }

    /// Adds a spring between two handle slots.
    int add(std::uint32_t a, std::uint32_t b, float rest, float stiffness, SpringKind kind, const Plasticity& p,
            float breakRatio, std::int32_t object);
    /// The viscoelastic spring between two slots, or -1.
    int findViscoelastic(std::uint32_t a, std::uint32_t b) const;
    /// Removes spring k (the last spring moves into its place).
    void remove(int k);
    /// Removes the springs with an endpoint whose particle no longer exists. Call right after particles
    /// are removed, before any new particle can reuse a freed slot.
    void removeDangling(const ParticleStore& particles);
    /// Largest stiffness of any spring, for the substep planner [1/s^2].
    float maxStiffness() const;

    /// Calls visit(name, value) on every column and on the pair table: all the store's state, for
    /// World snapshots (a copy keeps the table's probe layout, so the restored store is identical).
    template <class Visitor>
    void forEachColumn(Visitor&& visit) { visitColumns(*this, visit); }
    template <class Visitor>
    void forEachColumn(Visitor&& visit) const { visitColumns(*this, visit); }
    /// Why the store could not have come from add/remove, or nullptr when it could: columns of one
    /// length, known kinds, and a pair table of power-of-two size at most half full whose entries name
    /// viscoelastic springs of their own key, with every viscoelastic spring found at its index
    /// (snapshot validation; endpoints are checked against the particles by the caller).
    const char* inconsistency() const;

    // Columns. Every column must be listed in forEachColumn (snapshot), in visitColumns below.
    std::vector<std::uint32_t> slotA, slotB;
    std::vector<float> rest;        ///< rest length L [m]
    std::vector<float> stiffness;   ///< k_spring [1/s^2]
    std::vector<SpringKind> kind;
    std::vector<Plasticity> plasticity;
    std::vector<float> breakRatio;  ///< 0 = never breaks
    std::vector<std::int32_t> object;

private:
    template <class Self, class Visitor>
    static void visitColumns(Self& s, Visitor& visit) {
        visit("spring.slotA", s.slotA);
        visit("spring.slotB", s.slotB);
        visit("spring.rest", s.rest);
        visit("spring.stiffness", s.stiffness);
        visit("spring.kind", s.kind);
        visit("spring.plasticity", s.plasticity);
        visit("spring.breakRatio", s.breakRatio);
        visit("spring.object", s.object);
        visit("spring.tableKeys", s.keys_);
        visit("spring.tableValues", s.values_);
        visit("spring.tableCount", s.tableCount_);
    }
    static std::uint64_t key(std::uint32_t a, std::uint32_t b) {
        return a < b ? (std::uint64_t(a) << 32 | b) : (std::uint64_t(b) << 32 | a);
    }
    // Open-addressing table key -> spring index of the viscoelastic springs (linear probing, power of
    // two size kept at most half full; deletions re-insert the rest of the cluster).
    void tableInsert(std::uint64_t k, int index);
    void tableErase(std::uint64_t k);
    void tableUpdate(std::uint64_t k, int index);
    void tableGrow();
    bool tableConsistent() const;
    std::vector<std::uint64_t> keys_;
    std::vector<std::int32_t> values_;  // -1 = empty
    std::size_t tableCount_ = 0;
};

}  // namespace fluid
