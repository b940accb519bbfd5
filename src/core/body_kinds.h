// Body kinds as data. A kind is one row of bodyKinds() (body_kinds.cpp): its name, its
// motion model, its sphere set, its mass, its mesh and its look. Every front end (water-sim,
// the JavaScript API, the panel, the renderers) lists and builds bodies from this one table;
// where code still has to tell motion models apart it switches on Motion, which -Wswitch
// checks. Adding a kind: one entry in the table (plus its mesh function if it has a new shape).
#pragma once

#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "core/fish_mesh.h"

namespace sumyeon {

// How a body moves (bodies.cpp integrates each).
enum class Motion {
  Ballistic,  // a cannon shell: gravity, then full-sphere buoyancy and drag once under water
  Leap,       // the fish: gravity only, pitched along its velocity, gone when back at depth
  Drop,       // a dropped sphere: as Ballistic, from rest
  Float,      // a rigid body of several spheres: buoyancy from each sphere's submerged
              // volume under the local water, pressure-gradient push, drag, free rotation
};

// The kinds. Sphere is the dropped sphere; Mesh is "your own object", whose sphere set and
// mesh come from an imported file (Scene::setCustomMesh).
enum class BodyKind { Shell, Fish, Sphere, Buoy, Boat, Duck, Mesh };

// How the renderers shade a part (mapped to a shader pattern by each renderer).
enum class Surface { Plain, Scales };

// One coloured piece of a kind's drawn shape, in the body frame at scale 1.
struct MeshPart {
  Mesh mesh;
  glm::vec3 color;
  Surface surface;
  float shine;
};

struct BoundingSphere {
  glm::vec3 offset;  // centre in the body frame (+x forward, +y up; origin = centre of mass)
  float radius;      // metres
};

struct BodyKindDef {
  BodyKind kind;
  const char* name;   // the key every front end uses: "buoy" (CLI --float, p.add({kind}))
  const char* label;  // English label for menus
  const char* labelKo;
  Motion motion;
  // Bounding spheres at scale 1 (shells and drops scale a unit sphere by their radius).
  std::vector<BoundingSphere> spheres;
  float mass;         // kg at scale 1 (0: from a density, as shells and drops are)
  // The drawn shape (nullptr: imported, Scene::customMesh()).
  std::vector<MeshPart> (*parts)();
  bool placeable;     // p.add() / --float / the panel's kind menu may create it
  const char* help;
};

const char* motionName(Motion motion);

// The volume of a sphere of radius r below a plane d above its lowest point (d clamped to
// [0, 2r]): the spherical cap pi d^2 (3r - d) / 3. The floaters' buoyancy (bodies.cpp) and
// the kinds' masses (body_kinds.cpp) both take it from here.
float sphereCapVolume(float r, float d);  // "ballistic" | "leap" | "drop" | "float"

const std::vector<BodyKindDef>& bodyKinds();
const BodyKindDef& kindDef(BodyKind kind);
// nullptr for an unknown name.
const BodyKindDef* kindByName(const std::string& name);
// "buoy|boat|duck|mesh": the names p.add() / --float accept, for messages.
std::string placeableKindNames();

}  // namespace sumyeon
