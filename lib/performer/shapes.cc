#include "lib/performer/shapes.h"

#include <algorithm>
#include <cmath>

namespace depthcap {
namespace {

Vec3 At(const Pose& p, Joint j) { return ToVec3(p[j]); }

// The component of v perpendicular to the unit vector n, normalised; `fallback` when
// v is (nearly) parallel to n.
Vec3 PerpendicularPart(Vec3 v, Vec3 n, Vec3 fallback) {
  const Vec3 w = v - n * Dot(v, n);
  return Length(w) > 1e-6 ? Normalized(w) : fallback;
}

Ellipsoid Oriented(Vec3 center, Vec3 along_y, Vec3 toward_z, double sx, double sy, double sz) {
  Ellipsoid e;
  e.center = center;
  e.axis[1] = Normalized(along_y);
  e.axis[2] = PerpendicularPart(toward_z, e.axis[1], Vec3{0, 0, 1});
  e.axis[0] = Cross(e.axis[1], e.axis[2]);
  e.semi[0] = sx, e.semi[1] = sy, e.semi[2] = sz;
  return e;
}

void AddLimbs(const BodyDimensions& d, const Pose& p, std::vector<Capsule>& out) {
  auto add = [&](Joint a, Joint b, double r) { out.push_back({At(p, a), At(p, b), r}); };
  add(Joint::kLeftShoulder, Joint::kLeftElbow, d.upper_arm_radius);
  add(Joint::kRightShoulder, Joint::kRightElbow, d.upper_arm_radius);
  add(Joint::kLeftElbow, Joint::kLeftHand, d.forearm_radius);
  add(Joint::kRightElbow, Joint::kRightHand, d.forearm_radius);
  add(Joint::kLeftHand, Joint::kLeftHand, d.hand_radius);
  add(Joint::kRightHand, Joint::kRightHand, d.hand_radius);
  add(Joint::kLeftHip, Joint::kLeftKnee, d.thigh_radius);
  add(Joint::kRightHip, Joint::kRightKnee, d.thigh_radius);
  add(Joint::kLeftKnee, Joint::kLeftFoot, d.shin_radius);
  add(Joint::kRightKnee, Joint::kRightFoot, d.shin_radius);
  add(Joint::kNeck, Joint::kHead, d.neck_radius);
  add(Joint::kLeftShoulder, Joint::kRightShoulder, d.upper_arm_radius * 1.6);
  add(Joint::kLeftHip, Joint::kRightHip, d.thigh_radius * 1.3);
}

void AddFeet(const BodyDimensions& d, const Pose& p, Vec3 up, Vec3 forward, std::vector<Capsule>& out) {
  const Vec3 drop = up * -(d.ankle_height - d.foot_radius);
  for (Joint foot : {Joint::kLeftFoot, Joint::kRightFoot}) {
    const Vec3 ankle = At(p, foot);
    out.push_back({ankle + drop * 0.5, ankle + drop + forward * d.foot_length, d.foot_radius});
  }
}

}  // namespace

BodySolids SolidsOf(const BodyShape& shape, const Pose& p, Vec3 up, Vec3 forward) {
  const BodyDimensions d = DimensionsOf(shape);
  BodySolids s;
  AddLimbs(d, p, s.capsules);
  AddFeet(d, p, up, forward, s.capsules);
  const Vec3 head = At(p, Joint::kHead), neck = At(p, Joint::kNeck);
  s.ellipsoids.push_back(Oriented(head, head - neck, forward, d.head_radius_x, d.head_radius_y, d.head_radius_z));
  const Vec3 pelvis = (At(p, Joint::kLeftHip) + At(p, Joint::kRightHip)) * 0.5;
  const Vec3 spine = neck - pelvis;
  const Vec3 across = At(p, Joint::kRightShoulder) - At(p, Joint::kLeftShoulder);
  const Vec3 spine_dir = Normalized(spine);
  const Vec3 front = Cross(PerpendicularPart(across, spine_dir, Vec3{1, 0, 0}), spine_dir);
  // front points the way the chest faces only if the frame is right-handed; the
  // trunk is symmetric front to back, so its sign does not matter.
  s.ellipsoids.push_back(Oriented(pelvis + spine * 0.5, spine, front, d.trunk_radius_x,
                                  Length(spine) * 0.5 + d.neck_radius, d.trunk_radius_z));
  return s;
}

double RayHit(const Capsule& c, Vec3 o, Vec3 dir) {
  const Vec3 ba = c.b - c.a, oa = o - c.a;
  const double baba = Dot(ba, ba), bard = Dot(ba, dir), baoa = Dot(ba, oa);
  const double rdoa = Dot(dir, oa), oaoa = Dot(oa, oa), rdrd = Dot(dir, dir), rr = c.radius * c.radius;
  const double qa = baba * rdrd - bard * bard;
  if (baba > 0 && qa > 1e-9 * baba * rdrd) {
    const double qb = baba * rdoa - baoa * bard, qc = baba * oaoa - baoa * baoa - rr * baba;
    const double h = qb * qb - qa * qc;
    if (h < 0) return -1;  // the end spheres lie inside the infinite cylinder
    const double t = (-qb - std::sqrt(h)) / qa;
    const double y = baoa + t * bard;
    if (y > 0 && y < baba) return t;
    const Vec3 oc = y <= 0 ? oa : o - c.b;
    const double b = Dot(dir, oc), cc = Dot(oc, oc) - rr, hs = b * b - rdrd * cc;
    return hs > 0 ? (-b - std::sqrt(hs)) / rdrd : -1;
  }
  // A point, or a ray along the axis: the nearer end sphere.
  double best = -1;
  for (const Vec3& end : {c.a, c.b}) {
    const Vec3 oc = o - end;
    const double b = Dot(dir, oc), cc = Dot(oc, oc) - rr, hs = b * b - rdrd * cc;
    if (hs <= 0) continue;
    const double t = (-b - std::sqrt(hs)) / rdrd;
    if (t > 0 && (best < 0 || t < best)) best = t;
  }
  return best;
}

double RayHit(const Ellipsoid& e, Vec3 o, Vec3 dir) {
  const Vec3 rel = o - e.center;
  Vec3 lo, ld;
  double* po[3] = {&lo.x, &lo.y, &lo.z};
  double* pd[3] = {&ld.x, &ld.y, &ld.z};
  for (int i = 0; i < 3; ++i) {
    *po[i] = Dot(rel, e.axis[i]) / e.semi[i];
    *pd[i] = Dot(dir, e.axis[i]) / e.semi[i];
  }
  const double a = Dot(ld, ld), b = Dot(ld, lo), c = Dot(lo, lo) - 1;
  const double h = b * b - a * c;
  if (h <= 0 || a <= 0) return -1;
  return (-b - std::sqrt(h)) / a;
}

void BoundingSphere(const Capsule& c, Vec3* center, double* radius) {
  *center = (c.a + c.b) * 0.5;
  *radius = Length(c.b - c.a) * 0.5 + c.radius;
}

void BoundingSphere(const Ellipsoid& e, Vec3* center, double* radius) {
  *center = e.center;
  *radius = std::max({e.semi[0], e.semi[1], e.semi[2]});
}

}  // namespace depthcap
