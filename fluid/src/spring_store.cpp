// Spring columns and the viscoelastic pair table; see spring_store.h.
#include "spring_store.h"

#include <algorithm>

#include "particle_store.h"

namespace fluid {
namespace {
std::size_t hashKey(std::uint64_t k, std::size_t mask) {
    k ^= k >> 33;
    k *= 0xff51afd7ed558ccdULL;
    k ^= k >> 33;
    return static_cast<std::size_t>(k) & mask;
}
}  // namespace

int SpringStore::add(std::uint32_t a, std::uint32_t b, float r, float k, SpringKind kd, const Plasticity& p,
                     float br, std::int32_t obj) {
    const int index = size();
    slotA.push_back(a);
    slotB.push_back(b);
    rest.push_back(r);
    stiffness.push_back(k);
    kind.push_back(kd);
    plasticity.push_back(p);
    breakRatio.push_back(br);
    object.push_back(obj);
    if (kd == SpringKind::viscoelastic) tableInsert(key(a, b), index);
    return index;
}

int SpringStore::findViscoelastic(std::uint32_t a, std::uint32_t b) const {
    if (values_.empty()) return -1;
    const std::uint64_t k = key(a, b);
    const std::size_t mask = keys_.size() - 1;
    for (std::size_t at = hashKey(k, mask);; at = (at + 1) & mask) {
        if (values_[at] < 0) return -1;
        if (keys_[at] == k) return values_[at];
    }
}

void SpringStore::remove(int k) {
    const int last = size() - 1;
    if (kind[static_cast<std::size_t>(k)] == SpringKind::viscoelastic) tableErase(key(slotA[k], slotB[k]));
    if (k != last) {
        slotA[k] = slotA[last];
        slotB[k] = slotB[last];
        rest[k] = rest[last];
        stiffness[k] = stiffness[last];
        kind[k] = kind[last];
        plasticity[k] = plasticity[last];
        breakRatio[k] = breakRatio[last];
        object[k] = object[last];
        if (kind[k] == SpringKind::viscoelastic) tableUpdate(key(slotA[k], slotB[k]), k);
    }
    slotA.pop_back();
    slotB.pop_back();
    rest.pop_back();
    stiffness.pop_back();
    kind.pop_back();
    plasticity.pop_back();
    breakRatio.pop_back();
    object.pop_back();
}

void SpringStore::removeDangling(const ParticleStore& particles) {
    for (int k = size() - 1; k >= 0; --k)
        if (particles.indexOfSlot(slotA[k]) < 0 || particles.indexOfSlot(slotB[k]) < 0) remove(k);
}

float SpringStore::maxStiffness() const {
    float m = 0.0f;
    for (float k : stiffness) m = std::max(m, k);
    return m;
}

namespace {
// Checks that every column (not the pair table, which forEachColumn visits too) has length n.
struct ColumnLengths {
    const void* table[2];
    std::size_t n;
    bool ok = true;
    template <class T>
    void operator()(const char*, const std::vector<T>& column) {
        if (&column != table[0] && &column != table[1]) ok = ok && column.size() == n;
    }
    template <class T>
    void operator()(const char*, const T&) {}
};
}  // namespace

const char* SpringStore::inconsistency() const {
    ColumnLengths lengths{{&keys_, &values_}, slotA.size()};
    forEachColumn(lengths);
    if (!lengths.ok) return "the spring columns differ in length";
    for (SpringKind k : kind)
        if (static_cast<std::uint8_t>(k) > static_cast<std::uint8_t>(SpringKind::plastic))
            return "a spring has an unknown kind";
    return tableConsistent() ? nullptr : "the viscoelastic spring table does not match the springs";
}

bool SpringStore::tableConsistent() const {
    const std::size_t size = keys_.size();
    if (values_.size() != size || 2 * tableCount_ > size) return false;
    if (size != 0 && (size & (size - 1)) != 0) return false;
    // Every entry names a viscoelastic spring of its own key, ...
    std::size_t occupied = 0;
    for (std::size_t at = 0; at < size; ++at) {
        const std::int32_t k = values_[at];
        if (k < -1 || k >= this->size()) return false;
        if (k < 0) continue;
        ++occupied;
        if (kind[k] != SpringKind::viscoelastic || key(slotA[k], slotB[k]) != keys_[at]) return false;
    }
    if (occupied != tableCount_) return false;
    // ... and a lookup finds every viscoelastic spring at its own index (so no key is there twice, and
    // none hides behind a hole in its probe cluster). Lookups end: the table is at most half full.
    std::size_t viscoelastic = 0;
    for (int k = 0; k < this->size(); ++k) {
        if (kind[k] != SpringKind::viscoelastic) continue;
        ++viscoelastic;
        if (findViscoelastic(slotA[k], slotB[k]) != k) return false;
    }
    return viscoelastic == tableCount_;
}

void SpringStore::tableGrow() {
    std::vector<std::uint64_t> oldKeys;
    std::vector<std::int32_t> oldValues;
    oldKeys.swap(keys_);
    oldValues.swap(values_);
    const std::size_t size = std::max<std::size_t>(64, oldKeys.size() * 2);
    keys_.assign(size, 0);
    values_.assign(size, -1);
    tableCount_ = 0;
    for (std::size_t i = 0; i < oldKeys.size(); ++i)
        if (oldValues[i] >= 0) tableInsert(oldKeys[i], oldValues[i]);
}

void SpringStore::tableInsert(std::uint64_t k, int index) {
    if (2 * (tableCount_ + 1) > keys_.size()) tableGrow();
    const std::size_t mask = keys_.size() - 1;
    std::size_t at = hashKey(k, mask);
    while (values_[at] >= 0) at = (at + 1) & mask;
    keys_[at] = k;
    values_[at] = index;
    ++tableCount_;
}

void SpringStore::tableUpdate(std::uint64_t k, int index) {
    const std::size_t mask = keys_.size() - 1;
    for (std::size_t at = hashKey(k, mask);; at = (at + 1) & mask) {
        if (keys_[at] == k && values_[at] >= 0) {
            values_[at] = index;
            return;
        }
    }
}

void SpringStore::tableErase(std::uint64_t k) {
    const std::size_t mask = keys_.size() - 1;
    std::size_t at = hashKey(k, mask);
    while (!(keys_[at] == k && values_[at] >= 0)) at = (at + 1) & mask;
    values_[at] = -1;
    --tableCount_;
    // Re-insert the rest of the probe cluster so lookups never stop at the hole.
    for (std::size_t next = (at + 1) & mask; values_[next] >= 0; next = (next + 1) & mask) {
        const std::uint64_t movedKey = keys_[next];
        const std::int32_t movedValue = values_[next];
        values_[next] = -1;
        --tableCount_;
        tableInsert(movedKey, movedValue);
    }
}

}  // namespace fluid
