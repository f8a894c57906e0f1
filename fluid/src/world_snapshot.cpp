// World snapshots: save the whole state into a Snapshot's byte buffer and restore it atomically.
//
// Layout after the 32-byte header: the configuration restore compares (spacing, radius, solver,
// container flags, materials), then the state (transferState below), then an end mark. One function
// lists each part and serves writing, reading and checking, so the three cannot disagree; the stores
// list their own columns (ParticleStore/SpringStore::forEachColumn, NeighborGrid::forEachState).
//
// Restore is two-phase: the state is read into staging stores and validated whole; only then is it
// read a second time straight into the world (reusing the world's buffers).
#include <cmath>
#include <cstring>
#include <sstream>
#include <string>
#include <type_traits>

#include "fluid/snapshot.h"
#include "fluid/world.h"
#include "world_impl.h"
#include "world_validation.h"

namespace fluid {

// Tripwires: a new field or member must be added to the lists below (or, if it is scratch or
// configuration that needs no saving, only the size updated here). Sizes of the 64-bit builds.
#if UINTPTR_MAX == 0xffffffffffffffffu
static_assert(sizeof(MaterialDef) == 88, "MaterialDef changed: list the new field in materialFields "
                                         "(world_snapshot.cpp), then update this size");
static_assert(sizeof(SolverDef) == 60, "SolverDef changed: list the new field in configFields "
                                       "(world_snapshot.cpp), then update this size");
static_assert(sizeof(NozzleDef) == 40 && sizeof(Nozzle) == 80,
              "NozzleDef or Nozzle changed: list the new field in nozzleFields (world_snapshot.cpp), then "
              "update this size");
static_assert(sizeof(World::Impl) == 4304,
              "World::Impl changed: if the new member influences later steps, add it to transferState and "
              "SnapshotStaging (world_snapshot.cpp); then update this size");
static_assert(sizeof(World::Impl::ObjectRecord) == 56,
              "ObjectRecord changed: list the new field in transferState (world_snapshot.cpp), then update "
              "this size");
#endif

struct SnapshotStaging {
    double time = 0.0;
    WorldDef def;  // only gravity, origin and container.box are read into it
    struct {
        std::vector<float> stiffness, nearStiffness;
    } materials;
    ParticleStore particles;
    SpringStore springs;
    std::vector<World::Impl::ObjectRecord> objects;
    std::vector<Nozzle> nozzles;
    std::vector<Emitter> emitters;
    std::vector<World::Impl::Sink> sinks;
    std::vector<World::Impl::PendingForce> pendingForces;
    NeighborGrid grid;
    CoarseProjection coarseProjection;
};

void SnapshotStagingDeleter::operator()(SnapshotStaging* staging) const { delete staging; }

namespace {

constexpr char kMagic[8] = {'F', 'L', 'U', 'I', 'D', 'S', 'N', 'P'};
constexpr std::uint32_t kByteOrderMark = 0x01020304u;
constexpr std::uint32_t kEndMark = 0x21444e45u;  // "END!"

template <class T>
std::string describe(const T& value) {
    std::ostringstream s;
    s.precision(9);
    if (std::is_same<T, bool>::value) s << (value ? "true" : "false");
    else s << +value;
    return s.str();
}

// Writes the visited values at out (or only counts their bytes when out is null).
class Writer {
public:
    explicit Writer(std::uint8_t* out) : out_(out) {}
    std::size_t size() const { return at_; }
    void raw(const void* p, std::size_t n) {
        if (out_ && n > 0) std::memcpy(out_ + at_, p, n);
        at_ += n;
    }
    template <class T>
    void operator()(const char*, const std::vector<T>& v) {
        static_assert(std::is_trivially_copyable<T>::value, "columns are copied as bytes");
        const std::uint64_t count = v.size();
        const std::uint32_t elementSize = sizeof(T);
        raw(&count, sizeof count);
        raw(&elementSize, sizeof elementSize);
        raw(v.data(), v.size() * sizeof(T));
    }
    template <class T>
    void operator()(const char*, const T& value) {
        static_assert(std::is_trivially_copyable<T>::value, "values are copied as bytes");
        raw(&value, sizeof(T));
    }
    void operator()(const char*, bool value) {
        const std::uint8_t b = value ? 1 : 0;
        raw(&b, 1);
    }
    template <class V>
    void count(const char*, const V& list) {
        const std::uint64_t n = list.size();
        raw(&n, sizeof n);
    }
    void beginMaterial(int) {}

private:
    std::uint8_t* out_;
    std::size_t at_ = 0;
};

// Reads the visited values from a buffer; the first failure (short buffer, foreign element size)
// stops it, and every later call does nothing.
class Reader {
public:
    Reader(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}
    bool ok() const { return error_.empty(); }
    const std::string& error() const { return error_; }
    std::size_t offset() const { return at_; }
    std::size_t left() const { return size_ - at_; }
    void fail(const std::string& message) {
        if (ok()) error_ = message.empty() ? "invalid snapshot" : message;
    }
    bool raw(void* p, std::size_t n, const char* name) {
        if (!ok()) return false;
        if (n > left()) {
            fail(std::string(name) + ": the buffer ends early (truncated?)");
            return false;
        }
        if (n > 0) std::memcpy(p, data_ + at_, n);
        at_ += n;
        return true;
    }
    template <class T>
    void operator()(const char* name, std::vector<T>& v) {
        std::uint64_t count = 0;
        std::uint32_t elementSize = 0;
        if (!raw(&count, sizeof count, name) || !raw(&elementSize, sizeof elementSize, name)) return;
        if (elementSize != sizeof(T))
            return fail(std::string(name) + ": element size " + std::to_string(elementSize) +
                        ", this build's is " + std::to_string(sizeof(T)) + " (snapshot from another build?)");
        if (count > left() / sizeof(T))
            return fail(std::string(name) + ": " + std::to_string(count) + " elements do not fit in the " +
                        std::to_string(left()) + " bytes left");
        v.resize(static_cast<std::size_t>(count));
        raw(v.data(), v.size() * sizeof(T), name);
    }
    template <class T>
    void operator()(const char* name, T& value) {
        raw(&value, sizeof(T), name);
    }
    void operator()(const char* name, bool& value) {
        std::uint8_t b = 0;
        if (!raw(&b, 1, name)) return;
        if (b > 1) return fail(std::string(name) + ": not a boolean (" + std::to_string(b) + ")");
        value = b != 0;
    }
    template <class V>
    void count(const char* name, V& list) {
        std::uint64_t n = 0;
        if (!raw(&n, sizeof n, name)) return;
        if (n > left())
            return fail(std::string(name) + ": count " + std::to_string(n) + " exceeds the buffer");
        list.resize(static_cast<std::size_t>(n));
    }
    void beginMaterial(int) {}

private:
    const std::uint8_t* data_;
    std::size_t size_;
    std::size_t at_ = 0;
    std::string error_;
};

// Reads the snapshot's configuration and compares it, bit for bit, with this world's (visited).
class ConfigChecker {
public:
    explicit ConfigChecker(Reader& reader) : reader_(reader) {}
    template <class T>
    void operator()(const char* name, const T& ours) {
        T saved{};
        if (!reader_.raw(&saved, sizeof(T), name)) return;
        if (std::memcmp(&saved, &ours, sizeof(T)) != 0) mismatch(name, describe(saved), describe(ours));
    }
    void operator()(const char* name, bool ours) {
        std::uint8_t saved = 0;
        if (!reader_.raw(&saved, 1, name)) return;
        if (saved != (ours ? 1 : 0)) mismatch(name, describe(saved != 0), describe(ours));
    }
    void beginMaterial(int m) { material_ = m; }

private:
    void mismatch(const char* name, const std::string& saved, const std::string& ours) {
        std::string field = name;
        if (material_ >= 0) field += " of material " + std::to_string(material_);
        reader_.fail("the snapshot's " + field + " is " + saved + " but this world's is " + ours +
                     " (restore into a world created with the same def and materials)");
    }
    Reader& reader_;
    int material_ = -1;
};

template <class Io>
void materialFields(Io& io, const MaterialDef& d) {
    io("MaterialDef.density", d.density);
    io("MaterialDef.stiffness", d.stiffness);
    io("MaterialDef.nearStiffnessRatio", d.nearStiffnessRatio);
    io("MaterialDef.restDensity", d.restDensity);
    io("MaterialDef.cohesion", d.cohesion);
    io("MaterialDef.viscositySigma", d.viscositySigma);
    io("MaterialDef.viscosityBeta", d.viscosityBeta);
    io("MaterialDef.springStiffness", d.springStiffness);
    io("MaterialDef.yieldRatio", d.yieldRatio);
    io("MaterialDef.plasticity", d.plasticity);
    io("MaterialDef.springsAcrossObjects", d.springsAcrossObjects);
    io("MaterialDef.yieldRatioCompression", d.yieldRatioCompression);
    io("MaterialDef.plasticityCompression", d.plasticityCompression);
    io("MaterialDef.friction", d.friction);
    io("MaterialDef.restitution", d.restitution);
    io("MaterialDef.stickiness", d.stickiness);
    io("MaterialDef.stickDistance", d.stickDistance);
    io("MaterialDef.categoryBits", d.categoryBits);
    io("MaterialDef.maskBits", d.maskBits);
    io("MaterialDef.groupIndex", d.groupIndex);
    io("MaterialDef.color", d.color);
    io("MaterialDef.gravityScale", d.gravityScale);
    io("MaterialDef.colorMixing", d.colorMixing);
    io("MaterialDef.reportContacts", d.reportContacts);
}

// Configuration: what the world was created with and restore requires to be the same.
template <class Io>
void configFields(Io& io, const World::Impl& w) {
    io("WorldDef.particleSpacing", w.spacing);
    io("interaction radius", w.radius);
    const SolverDef& s = w.def.solver;
    const int method = static_cast<int>(s.pressureMethod);
    io("WorldDef.solver.pressureMethod", method);
    io("WorldDef.solver.coarseProjection", s.coarseProjection);
    io("WorldDef.solver.substeps", s.substeps);
    io("WorldDef.solver.maxSubsteps", s.maxSubsteps);
    io("WorldDef.solver.relaxationIterations", s.relaxationIterations);
    io("WorldDef.solver.targetDensityError", s.targetDensityError);
    io("WorldDef.solver.stiffnessScale", s.stiffnessScale);
    io("WorldDef.solver.stabilityLimit", s.stabilityLimit);
    io("WorldDef.solver.maxMoveFraction", s.maxMoveFraction);
    const PositionBasedDef& pb = s.positionBased;
    io("WorldDef.solver.positionBased.iterations", pb.iterations);
    io("WorldDef.solver.positionBased.relaxation", pb.relaxation);
    io("WorldDef.solver.positionBased.artificialPressure", pb.artificialPressure);
    io("WorldDef.solver.positionBased.artificialPressureExponent", pb.artificialPressureExponent);
    io("WorldDef.solver.positionBased.artificialPressureDistance", pb.artificialPressureDistance);
    io("WorldDef.solver.positionBased.xsphViscosity", pb.xsphViscosity);
    io("WorldDef.container.enabled", w.def.container.enabled);
    io("WorldDef.container.friction", w.def.container.friction);
    io("WorldDef.maxParticles", w.def.maxParticles);
    const int policy = static_cast<int>(w.def.limitPolicy);
    io("WorldDef.limitPolicy", policy);
    const std::uint32_t materials = static_cast<std::uint32_t>(w.materials.size());
    io("material count", materials);
    for (int m = 0; m < w.materials.size(); ++m) {
        io.beginMaterial(m);
        materialFields(io, w.materials.def(m));
    }
    io.beginMaterial(-1);
}

template <class Io, class N>
void nozzleFields(Io& io, N& n) {
    io("nozzle.position", n.def.position);
    io("nozzle.velocity", n.def.velocity);
    io("nozzle.width", n.def.width);
    io("nozzle.material", n.def.material);
    io("nozzle.maxParticles", n.def.maxParticles);
    io("nozzle.startTime", n.def.startTime);
    io("nozzle.stopTime", n.def.stopTime);
    io("nozzle.lifetime", n.def.lifetime);
    io("nozzle.advanced", n.advanced);
    io("nozzle.emitted", n.emitted);
    io("nozzle.alive", n.alive);
}

// The state: everything a later step reads. State is the World::Impl (save, commit) or the staging.
// Not listed, because each step rebuilds it before reading it: boundary samples (cleared every
// substep), the passes' scratch (gathered per cell), the planner's bins, buried/nonFinite marks (empty
// between steps), the row pipeline's progress; nor the profile.
template <class Io, class State>
void transferState(Io& io, State& s) {
    io("time", s.time);
    io("gravity", s.def.gravity);
    io("origin", s.def.origin);
    io("container.box", s.def.container.box);
    io("material.stiffness", s.materials.stiffness);
    io("material.nearStiffness", s.materials.nearStiffness);
    s.particles.forEachColumn(io);
    s.springs.forEachColumn(io);
    io.count("objects", s.objects);
    for (auto& o : s.objects) {
        io("object.alive", o.alive);
        io("object.kind", o.kind);
        io("object.ids", o.ids);
        io("object.rest", o.rest);
    }
    io.count("nozzles", s.nozzles);
    for (auto& n : s.nozzles) nozzleFields(io, n);
    io.count("emitters", s.emitters);
    for (auto& e : s.emitters) {
        io("emitter.def", e.def);
        io("emitter.owed", e.owed);
        io("emitter.sequence", e.sequence);
        io("emitter.emitted", e.emitted);
        io("emitter.alive", e.alive);
    }
    io.count("sinks", s.sinks);
    for (auto& k : s.sinks) {
        io("sink.def", k.def);
        io("sink.alive", k.alive);
    }
    io("pendingForces", s.pendingForces);
    s.grid.forEachState(io);
    s.coarseProjection.forEachState(io);
}

template <class Io>
void writeHeader(Io& io, std::uint64_t totalSize) {
    io.raw(kMagic, sizeof kMagic);
    const std::uint32_t version = Snapshot::kFormatVersion;
    io.raw(&version, sizeof version);
    io.raw(&kByteOrderMark, sizeof kByteOrderMark);
    io.raw(&totalSize, sizeof totalSize);
    const std::uint64_t reserved = 0;
    io.raw(&reserved, sizeof reserved);
}

void writeAll(Writer& io, const World::Impl& w, std::uint64_t totalSize) {
    writeHeader(io, totalSize);
    configFields(io, w);
    transferState(io, w);
    io.raw(&kEndMark, sizeof kEndMark);
}

Status checkHeader(const std::uint8_t* bytes, std::size_t size, const char* call) {
    const std::string c = call;
    if (size == 0) return Status::error(c + ": the snapshot is empty");
    if (!bytes) return Status::error(c + ": bytes is null with size " + std::to_string(size));
    if (size < Snapshot::kHeaderSize)
        return Status::error(c + ": " + std::to_string(size) + " bytes are shorter than the snapshot header");
    if (std::memcmp(bytes, kMagic, sizeof kMagic) != 0)
        return Status::error(c + ": not a fluid snapshot (bad magic)");
    std::uint32_t version = 0, mark = 0;
    std::uint64_t total = 0;
    std::memcpy(&version, bytes + 8, 4);
    std::memcpy(&mark, bytes + 12, 4);
    std::memcpy(&total, bytes + 16, 8);
    if (mark != kByteOrderMark)
        return Status::error(c + ": the snapshot was written with another byte order");
    if (version != Snapshot::kFormatVersion)
        return Status::error(c + ": snapshot format version " + std::to_string(version) +
                             ", this library reads " + std::to_string(Snapshot::kFormatVersion));
    if (total != size)
        return Status::error(c + ": the header says " + std::to_string(total) + " bytes but there are " +
                             std::to_string(size) + " (truncated?)");
    return Status::ok();
}

bool finite(float v) { return std::isfinite(v); }

// Everything a step relies on, checked on the staged state against the world it goes into.
Status validateState(const SnapshotStaging& s, const World::Impl& w) {
    auto error = [](const std::string& m) { return Status::error("restoreSnapshot: " + m); };
    if (!std::isfinite(s.time)) return error("time is not finite");
    WorldDef def = w.def;
    def.gravity = s.def.gravity;
    def.origin = s.def.origin;
    def.container.box = s.def.container.box;
    Status ok = validateWorldDef(def);
    if (!ok) return error(ok.message());
    const std::size_t materials = static_cast<std::size_t>(w.materials.size());
    if (s.materials.stiffness.size() != materials || s.materials.nearStiffness.size() != materials)
        return error("the step stiffness columns do not have one entry per material");
    for (std::size_t m = 0; m < materials; ++m)
        if (!finite(s.materials.stiffness[m]) || !finite(s.materials.nearStiffness[m]))
            return error("material " + std::to_string(m) + "'s step stiffness is not finite");

    const ParticleStore& p = s.particles;
    if (const char* why = p.inconsistency()) return error(why);
    const std::size_t objects = s.objects.size();
    for (std::size_t i = 0; i < p.position.size(); ++i) {
        if (!isFinite(p.position[i]) || !isFinite(p.previous[i]) || !isFinite(p.velocity[i]))
            return error("particle " + std::to_string(i) + "'s position or velocity is not finite");
        if (p.material[i] >= materials)
            return error("particle " + std::to_string(i) + " has material " + std::to_string(p.material[i]) +
                         ", this world has " + std::to_string(materials));
        const std::int32_t o = p.object[i];
        if (o < -1 || (o >= 0 && (static_cast<std::size_t>(o) >= objects || !s.objects[o].alive)))
            return error("particle " + std::to_string(i) + " belongs to object " + std::to_string(o) +
                         ", which does not exist");
    }

    const SpringStore& sp = s.springs;
    if (const char* why = sp.inconsistency()) return error(why);
    for (std::size_t k = 0; k < sp.slotA.size(); ++k) {
        const std::string which = "spring " + std::to_string(k);
        const std::size_t slots = p.slotCount();
        if (sp.slotA[k] >= slots || sp.slotB[k] >= slots || p.indexOfSlot(sp.slotA[k]) < 0 ||
            p.indexOfSlot(sp.slotB[k]) < 0)
            return error(which + " joins a particle that does not exist");
        const Plasticity& pl = sp.plasticity[k];
        if (!finite(sp.rest[k]) || !finite(sp.stiffness[k]) || !finite(sp.breakRatio[k]) ||
            !finite(pl.yieldStretch) || !finite(pl.rateStretch) || !finite(pl.yieldCompression) ||
            !finite(pl.rateCompression))
            return error(which + " has a non-finite parameter");
        if (sp.object[k] < -1 || sp.object[k] >= static_cast<std::int64_t>(objects))
            return error(which + " belongs to object " + std::to_string(sp.object[k]) +
                         ", which does not exist");
    }

    for (std::size_t o = 0; o < objects; ++o) {
        const World::Impl::ObjectRecord& r = s.objects[o];
        if (static_cast<std::uint8_t>(r.kind) > static_cast<std::uint8_t>(ObjectKind::plastic))
            return error("object " + std::to_string(o) + " has an unknown kind");
        if (r.ids.size() != r.rest.size())
            return error("object " + std::to_string(o) + " has " + std::to_string(r.ids.size()) +
                         " ids but " + std::to_string(r.rest.size()) + " rest positions");
        for (const Vec2& x : r.rest)
            if (!isFinite(x)) return error("object " + std::to_string(o) + " has a non-finite rest position");
    }

    for (std::size_t k = 0; k < s.nozzles.size(); ++k) {
        const Nozzle& n = s.nozzles[k];
        const std::string which = "nozzle " + std::to_string(k);
        ok = validateNozzleDef(n.def, static_cast<int>(materials), w.spacing);
        if (!ok) return error(which + ": " + ok.message());
        // After an emit the stream has advanced less than a spacing, unless the nozzle is spent (a
        // larger value would spin emit's row loop).
        const bool spent = n.def.maxParticles > 0 && n.emitted >= n.def.maxParticles;
        if (!finite(n.advanced) || n.advanced < 0.0f || (!(n.advanced < w.spacing) && !spent))
            return error(which + ": advanced " + describe(n.advanced) + " is not in [0, spacing)");
        // (A wider mouth than 2^24 spacings would overflow emit's particles-per-row count.)
        if (!(n.def.width <= 16777216.0f * w.spacing))
            return error(which + ": width " + describe(n.def.width) + " is over 2^24 spacings");
        if (n.emitted < 0) return error(which + ": emitted " + std::to_string(n.emitted) + " is negative");
    }

    for (std::size_t k = 0; k < s.emitters.size(); ++k) {
        const Emitter& e = s.emitters[k];
        const std::string which = "emitter " + std::to_string(k);
        ok = validateEmitterDef(e.def, static_cast<int>(materials));
        if (!ok) return error(which + ": " + ok.message());
        if (!(e.owed >= 0.0 && e.owed <= 1.0)) return error(which + ": owed " + describe(e.owed) + " is not in [0, 1]");
        if (e.emitted < 0) return error(which + ": emitted " + std::to_string(e.emitted) + " is negative");
    }
    for (std::size_t k = 0; k < s.sinks.size(); ++k) {
        ok = validateRegionDef(s.sinks[k].def.region, "SinkDef.region");
        if (!ok) return error("sink " + std::to_string(k) + ": " + ok.message());
    }
    for (const World::Impl::PendingForce& f : s.pendingForces)
        if (!isFinite(f.acceleration)) return error("a pending force is not finite");

    if (!s.grid.consistent()) return error("the neighbour grid is inconsistent");
    if (!s.coarseProjection.consistent()) return error("the coarse projection's grid is inconsistent");
    return Status::ok();
}

}  // namespace

Result<Snapshot> Snapshot::fromBytes(const std::uint8_t* bytes, std::size_t size) {
    Result<Snapshot> r;
    r.status = checkHeader(bytes, size, "Snapshot::fromBytes");
    if (r.status) r.value.bytes_.assign(bytes, bytes + size);
    return r;
}

void World::saveSnapshot(Snapshot& out) const {
    Writer counter(nullptr);
    writeAll(counter, *impl_, 0);
    out.bytes_.resize(counter.size());  // no allocation when the buffer held this much before
    Writer writer(out.bytes_.data());
    writeAll(writer, *impl_, counter.size());
}

Status World::restoreSnapshot(const Snapshot& in) {
    Status s = checkHeader(in.data(), in.size(), "restoreSnapshot");
    if (!s) return s;
    Impl& w = *impl_;
    const std::uint8_t* body = in.data() + Snapshot::kHeaderSize;
    const std::size_t bodySize = in.size() - Snapshot::kHeaderSize;
    Reader reader(body, bodySize);
    ConfigChecker checker(reader);
    configFields(checker, w);
    const std::size_t stateOffset = reader.offset();
    if (!w.snapshotStaging) w.snapshotStaging.reset(new SnapshotStaging);
    SnapshotStaging& staged = *w.snapshotStaging;
    transferState(reader, staged);
    std::uint32_t end = 0;
    reader.raw(&end, sizeof end, "end mark");
    if (reader.ok() && (end != kEndMark || reader.left() != 0))
        reader.fail("the state does not end where the header says (corrupt lengths?)");
    if (!reader.ok()) return Status::error("restoreSnapshot: " + reader.error());
    s = validateState(staged, w);
    if (!s) return s;
    // Valid: read it again, into the world.
    Reader commit(body + stateOffset, bodySize - stateOffset);
    transferState(commit, w);
    return Status::ok();
}

}  // namespace fluid
