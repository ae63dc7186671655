// A person posed by a skeleton and the depth frame a camera would see of them, for
// the tests of the silhouette costs (lib/pose/silhouette.h) and of what is weighed by
// them. Header-only; no data files.
#pragma once

#include <cmath>
#include <cstdint>
#include <utility>
#include <vector>

#include "lib/core/depth_frame.h"
#include "lib/core/mask.h"
#include "lib/core/skeleton.h"
#include "lib/pose/silhouette.h"
#include "tests/support/limbs.h"

namespace depthcap::testing {

// The camera of the scenes: a Kinect v1 at 320x240.
inline const Intrinsics kPersonK = Intrinsics::KinectV1(320, 240);

// Joint j of s at (x, y, z) mm, confidence 1.
inline void SetJoint(Skeleton* s, Joint j, float x, float y, float z = 3000) {
  (*s)[j].position = {x, y, z}, (*s)[j].confidence = 1;
}

// A person standing 3 m away, facing the camera, arms hanging (mm; right is +X).
inline Skeleton Standing() {
  Skeleton s;
  SetJoint(&s, Joint::kHead, 0, 420), SetJoint(&s, Joint::kNeck, 0, 250), SetJoint(&s, Joint::kTorso, 0, 0);
  SetJoint(&s, Joint::kLeftShoulder, -170, 220), SetJoint(&s, Joint::kLeftElbow, -190, -20),
      SetJoint(&s, Joint::kLeftHand, -200, -250);
  SetJoint(&s, Joint::kRightShoulder, 170, 220), SetJoint(&s, Joint::kRightElbow, 190, -20),
      SetJoint(&s, Joint::kRightHand, 200, -250);
  SetJoint(&s, Joint::kLeftHip, -100, -200), SetJoint(&s, Joint::kLeftKnee, -110, -620),
      SetJoint(&s, Joint::kLeftFoot, -110, -1000);
  SetJoint(&s, Joint::kRightHip, 100, -200), SetJoint(&s, Joint::kRightKnee, 110, -620),
      SetJoint(&s, Joint::kRightFoot, 110, -1000);
  return s;
}

// The same person with the left arm raised above the head.
inline Skeleton LeftArmRaised() {
  Skeleton s = Standing();
  SetJoint(&s, Joint::kLeftElbow, -200, 480), SetJoint(&s, Joint::kLeftHand, -210, 740);
  return s;
}

// The distance from pixel (pu, pv) to the segment a-b, pixels.
inline float SegmentDistance(float pu, float pv, Point2 a, Point2 b) {
  const float bx = b.u - a.u, by = b.v - a.v;
  const float len2 = bx * bx + by * by;
  const float t = len2 > 0 ? std::fmax(0.0f, std::fmin(1.0f, ((pu - a.u) * bx + (pv - a.v) * by) / len2)) : 0.0f;
  return std::hypot(pu - a.u - t * bx, pv - a.v - t * by);
}

// The frame and mask a camera would see of `s`: every limb a tube 60 mm in radius
// whose near surface lies 50 mm in front of its joints, the trunk filled between the
// shoulders and hips.
struct Scene {
  DepthFrame frame{320, 240, kPersonK};
  Mask mask{320, 240};
};
inline Scene Render(const Skeleton& s) {
  Scene scene;
  std::vector<std::pair<Joint, Joint>> limbs = {{Joint::kHead, Joint::kNeck}, {Joint::kNeck, Joint::kTorso}};
  limbs.insert(limbs.end(), kLimbs.begin(), kLimbs.end());
  const float radius_px = 60.0f * static_cast<float>(kPersonK.fx) / 3000.0f;
  const Point2 ls = Project(kPersonK, s[Joint::kLeftShoulder].position),
               rh = Project(kPersonK, s[Joint::kRightHip].position);
  for (int v = 0; v < 240; ++v) {
    for (int u = 0; u < 320; ++u) {
      const float fu = static_cast<float>(u), fv = static_cast<float>(v);
      bool on = fu >= ls.u && fu <= rh.u && fv >= ls.v && fv <= rh.v;  // the trunk
      float z = 2950;
      for (const auto& [a, b] : limbs) {
        const Point3 &pa = s[a].position, &pb = s[b].position;
        if (SegmentDistance(fu, fv, Project(kPersonK, pa), Project(kPersonK, pb)) <= radius_px) {
          on = true, z = std::fmin(z, std::fmin(pa.z, pb.z) - 50.0f);
        }
      }
      if (!on) continue;
      scene.mask.at(u, v) = 1;
      scene.frame.at(u, v) = static_cast<uint16_t>(z);
    }
  }
  return scene;
}

// The view (step 2) of Render(s).
inline PersonView ViewOf(const Skeleton& s) {
  const Scene scene = Render(s);
  return ViewPerson(scene.frame, scene.mask, 2);
}

}  // namespace depthcap::testing
