// Umbrella header for penalty contact (namespace chitin::contact).
//
// Per contact sphere and step:
//   SurfaceHit hit = querySurface(terrain, centre, radius);          // geometry
//   const Material& m = terrain.materials[hit.material];             // if hit.touching
//   ContactResult r = contactForce(m, hit, point_velocity, anchor);  // pure
//   apply r.force at hit.point (world) through the point Jacobian;
//   when the step is accepted: anchor = r.anchor (recomputed at the
//   accepted state; see docs/contact.md, "Anchors and integrators").
// When the sphere is not touching, still call contactForce (or reset the
// anchor) so that lift-off deactivates the anchor.
//
// material.h       MaterialTpl, NormalModel, namedMaterials(), findMaterial()
// terrain.h        PlaneTpl, BoxTpl, HeightfieldTpl, TerrainTpl, SurfaceHitTpl, queries
// contact_force.h  AnchorTpl, ContactResultTpl, normalForce(), contactForce()
#pragma once

#include "chitin/contact/contact_force.h"
#include "chitin/contact/material.h"
#include "chitin/contact/terrain.h"
