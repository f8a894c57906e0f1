// Validation of every def the API accepts: a failed check names the field and the value it got.
#pragma once

#include "fluid/material_def.h"
#include "fluid/object_def.h"
#include "fluid/status.h"
#include "fluid/world.h"
#include "fluid/world_def.h"

namespace fluid {

Status validateWorldDef(const WorldDef& def);
Status validateMaterialDef(const MaterialDef& def);
/// materialCount: materials that exist; spacing: the world's particle spacing [m].
Status validateParticleDef(const ParticleDef& def, int materialCount);
Status validateFillDef(const FillDef& def, int materialCount);
Status validateNozzleDef(const NozzleDef& def, int materialCount, float spacing);
Status validateFrameDt(float dt);
/// An emitter's or sink's region; `field` names it in the message.
Status validateRegionDef(const RegionDef& region, const char* field);
Status validateEmitterDef(const EmitterDef& def, int materialCount);
Status validateObjectDef(const ObjectDef& def, int materialCount);
/// Shapes of fills and objects; `call` names the API call in the message.
Status validateBoxShape(const Aabb& box, const char* call);
Status validateCircleShape(Vec2 center, float radius, const char* call);
/// At least 3 finite vertices forming a convex polygon of nonzero area (either winding).
Status validatePolygonShape(const Vec2* vertices, int vertexCount, const char* call);

}  // namespace fluid
