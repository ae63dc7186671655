// The performer's body as solid primitives (capsules and ellipsoids) and ray casting
// against them, for the depth renderer.
// Thread-safety: pure functions.
#pragma once

#include <vector>

#include "lib/performer/body.h"
#include "lib/performer/vec3.h"

namespace depthcap {

// All points within `radius` of the segment a-b (mm).
struct Capsule {
  Vec3 a, b;
  double radius = 0;
};

// An ellipsoid with orthonormal axes and semi-axis lengths (mm).
struct Ellipsoid {
  Vec3 center;
  Vec3 axis[3];
  double semi[3] = {0, 0, 0};
};

struct BodySolids {
  std::vector<Capsule> capsules;
  std::vector<Ellipsoid> ellipsoids;
};

// The solids of a body of `shape` in `pose`, in whatever frame the pose's joints are
// given (body or camera frame; `up` is the body's up direction in that frame, used
// for feet and the head).
BodySolids SolidsOf(const BodyShape& shape, const Pose& pose, Vec3 up, Vec3 forward);

// Nearest t > 0 with origin + t * dir on the solid's surface; a negative value when
// the ray misses or meets it only behind the origin.
double RayHit(const Capsule& c, Vec3 origin, Vec3 dir);
double RayHit(const Ellipsoid& e, Vec3 origin, Vec3 dir);

// A sphere enclosing the solid.
void BoundingSphere(const Capsule& c, Vec3* center, double* radius);
void BoundingSphere(const Ellipsoid& e, Vec3* center, double* radius);

}  // namespace depthcap
