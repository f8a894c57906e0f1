// Contact records sorted by (world, particle, fixture address) and merged with the previous step's;
// see contact_log.h.
#include "contact_log.h"

#include <algorithm>
#include <cstdint>
#include <tuple>

namespace coupling {
namespace {

using Record = ContactLog::Record;

std::tuple<int, std::uint32_t, std::uint32_t, std::uintptr_t> key(const Record& r) {
    return std::make_tuple(r.world, r.slot, r.generation, reinterpret_cast<std::uintptr_t>(r.fixture));
}

ContactEvent event(const Record& r) {
    ContactEvent e;
    e.particle = fluid::ParticleId{r.slot, r.generation};
    e.fixture = r.gone ? nullptr : r.fixture;
    e.body = r.body;
    e.point = r.point;
    e.normal = r.normal;
    e.fluidWorld = r.world;
    return e;
}

// Next reported record at or after i.
std::size_t nextReported(const std::vector<Record>& v, std::size_t i) {
    while (i < v.size() && !v[i].reported) ++i;
    return i;
}

}  // namespace

void ContactLog::beginStep() {
    current_.clear();
    begins_.clear();
    ends_.clear();
    sequence_ = 0;
}

void ContactLog::record(fluid::ParticleId id, int world, b2Fixture* fixture, b2Body* body, const b2Vec2& point,
                        const b2Vec2& normal, bool reported, bool touched) {
    current_.push_back(Record{id.slot, id.generation, world, fixture, body, point, normal, sequence_++, reported,
                              touched, false, !touched});
}

void ContactLog::finishStep() {
    // std::sort works in place (no allocation, unlike stable_sort); the sequence breaks ties.
    std::sort(current_.begin(), current_.end(), [](const Record& a, const Record& b) {
        const auto ka = key(a), kb = key(b);
        return ka < kb || (ka == kb && a.sequence < b.sequence);
    });
    std::size_t out = 0;
    for (std::size_t i = 0; i < current_.size(); ++i) {
        if (out > 0 && key(current_[out - 1]) == key(current_[i])) {
            const bool touched = current_[out - 1].touched || current_[i].touched;
            current_[out - 1] = current_[i];  // the pair's last point
            current_[out - 1].touched = touched;
            current_[out - 1].drop = !touched;
        } else {
            current_[out++] = current_[i];
        }
    }
    current_.resize(out);

    // Merge the two sorted lists; only pairs whose material reports take part. A pair only near the
    // surface (not touched) continues a contact of the previous step, or is dropped.
    std::size_t i = nextReported(previous_, 0), j = nextReported(current_, 0);
    while (i < previous_.size() || j < current_.size()) {
        if (j == current_.size() || (i < previous_.size() && key(previous_[i]) < key(current_[j]))) {
            ends_.push_back(event(previous_[i]));
            i = nextReported(previous_, i + 1);
        } else if (i == previous_.size() || key(current_[j]) < key(previous_[i])) {
            if (current_[j].touched) begins_.push_back(event(current_[j]));
            j = nextReported(current_, j + 1);
        } else {
            // Same particle, same address: the same fixture unless the game said it was destroyed
            // (then the address was reused by a new one).
            if (previous_[i].gone) {
                ends_.push_back(event(previous_[i]));
                if (current_[j].touched) begins_.push_back(event(current_[j]));
            } else {
                current_[j].drop = false;  // kept alive
            }
            i = nextReported(previous_, i + 1);
            j = nextReported(current_, j + 1);
        }
    }
    current_.erase(std::remove_if(current_.begin(), current_.end(), [](const Record& r) { return r.drop; }),
                   current_.end());
    previous_.swap(current_);
    current_.clear();
}

void ContactLog::fixtureDestroyed(const b2Fixture* fixture) {
    if (fixture == nullptr) return;
    for (Record& r : previous_) {
        if (r.gone || r.fixture != fixture) continue;
        // The key keeps the address (the list stays sorted); the event shows nullptr.
        r.gone = true;
    }
}

void ContactLog::bodyDestroyed(const b2Body* body) {
    if (body == nullptr) return;
    for (Record& r : previous_) {
        if (r.body != body) continue;
        r.gone = true;
        r.body = nullptr;
    }
}

}  // namespace coupling
