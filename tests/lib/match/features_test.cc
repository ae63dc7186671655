#include <catch2/catch.hpp>

#include <vector>

#include "lib/match/features.h"

using namespace depthcap;

namespace {

StoredPersonStats Box(int min_u, int min_v, int max_u, int max_v, float centroid_v) {
  StoredPersonStats s;
  s.min_u = min_u, s.min_v = min_v, s.max_u = max_u, s.max_v = max_v;
  s.centroid_px = {static_cast<float>(min_u + max_u) / 2, centroid_v};
  s.median_depth_mm = 2850;
  return s;
}

// A database of descriptors of 2 coefficients (M 128, both signs), no motion yet.
MotionDatabase DatabaseOf2Descriptors() {
  MotionDatabase db;
  db.params = {128, 2, true};
  return db;
}

// A database frame: descriptor {1, 2}, a person box 40 x 200 px.
MotionFrame BoxFrame() {
  MotionFrame f;
  f.descriptor.values = {1, 2};
  f.stats = Box(100, 20, 139, 219, 120.0f);
  return f;
}

}  // namespace

TEST_CASE("feature vectors grow by set and start with the descriptor", "[match][features]") {
  const std::vector<uint16_t> fd(16, 1000);
  const FrameObservation obs{&fd, Box(100, 20, 139, 219, 120), nullptr};
  for (int s = 0; s < kFeatureSetCount; ++s) {
    const FeatureSpec spec{static_cast<FeatureSet>(s), 1.0, 285.0};
    const std::vector<uint16_t> v = FrameFeatures(obs, spec);
    REQUIRE(v.size() == FeatureDim(spec.set, fd.size()));
    REQUIRE(std::vector<uint16_t>(v.begin(), v.begin() + 16) == fd);
  }
  CHECK(FeatureDim(FeatureSet::kShape, 16) == 18);
  CHECK(FeatureDim(FeatureSet::kSkeleton, 16) == 30);
  CHECK(FeatureDim(FeatureSet::kBody, 16) == 45);
}

TEST_CASE("shape terms follow the box; skeleton terms follow the live joints", "[match][features]") {
  const std::vector<uint16_t> fd(4, 0);
  const FeatureSpec spec{FeatureSet::kSkeleton, 1.0, 285.0};
  // 40 x 200 px box: aspect 0.2 -> 32768 + (0.2 - 0.5) * 16384; centroid 100 px below the top of 200 -> 32768.
  const StoredPersonStats box = Box(100, 20, 139, 219, 120.0f);
  std::vector<uint16_t> v = FrameFeatures({&fd, box, nullptr}, spec);
  CHECK(v[4] == 32768 - 4915);
  CHECK(v[5] == 32768);
  for (size_t i = 6; i < v.size(); ++i) CHECK(v[i] == 32768);  // no live skeleton: neutral
  // Height 200 px at 2850 mm through fy 285 = 2000 mm; the left hand 500 mm right of the torso.
  Skeleton live;
  for (JointState& j : live.joints) j.confidence = 1;
  live[Joint::kTorso].position = {0, 0, 2850};
  live[Joint::kLeftHand].position = {500, 0, 2850};
  v = FrameFeatures({&fd, box, &live}, spec);
  CHECK(v[6] == 32768 + 8192);  // 2 * 500 / 2000 * 16384
  CHECK(v[7] == 32768);
  // Twice the weight doubles the offset from the centre.
  v = FrameFeatures({&fd, box, &live}, {FeatureSet::kSkeleton, 2.0, 285.0});
  CHECK(v[6] == 32768 + 16384);
}

TEST_CASE("a database's features are its frames' features, motion by motion", "[match][features]") {
  MotionDatabase db;
  db.params = {128, 4, true};
  for (int m = 0; m < 3; ++m) {
    Motion motion;
    for (int i = 0; i < 5 + m; ++i) {
      MotionFrame f;
      f.descriptor.values = {static_cast<uint16_t>(m), static_cast<uint16_t>(i), 7, 9};
      f.stats = Box(10 * i, 5, 10 * i + 30 + m, 100, 50.0f + static_cast<float>(i));
      motion.frames.push_back(f);
    }
    db.motions.push_back(motion);
  }
  const FeatureSpec spec{FeatureSet::kShape, 1.5, 285.0};
  const FeatureDatabase features = FeaturesOf(db, spec);
  REQUIRE(features.dim == 6);
  REQUIRE(features.motions.size() == 3);
  REQUIRE(features.frame_count() == 5 + 6 + 7);
  for (size_t m = 0; m < 3; ++m) {
    for (size_t i = 0; i < db.motions[m].frames.size(); ++i) {
      const MotionFrame& f = db.motions[m].frames[i];
      const std::vector<uint16_t> want = FrameFeatures({&f.descriptor.values, f.stats, nullptr}, spec);
      const uint16_t* got = features.frame(features.motions[m].first + i);
      CHECK(std::vector<uint16_t>(got, got + features.dim) == want);
      CHECK(features.motion_of[features.motions[m].first + i] == m);
    }
  }
}

TEST_CASE("body terms follow knees, feet and head at their own weight", "[match][features]") {
  const std::vector<uint16_t> fd(2, 0);
  const StoredPersonStats box = Box(100, 20, 139, 219, 120.0f);  // 2000 mm tall
  Skeleton live;
  for (JointState& j : live.joints) j.confidence = 1, j.position = {0, 0, 2850};
  live[Joint::kHead].position = {0, 700, 2850};
  live[Joint::kLeftKnee].confidence = 0;  // not found: neutral
  live[Joint::kLeftKnee].position = {400, 0, 2850};
  FeatureSpec spec{FeatureSet::kBody, 1.0, 285.0};
  spec.body_weight = 0.5;
  const std::vector<uint16_t> v = FrameFeatures({&fd, box, &live}, spec);
  REQUIRE(v.size() == FeatureDim(FeatureSet::kBody, 2));
  const size_t body = 2 + 2 + 12;           // descriptor, shape, hands/elbows
  CHECK(v[body] == 32768);                  // left knee x
  CHECK(v[body + 12 + 1] == 32768 + 5734);  // head y: 2 * 700 / 2000 * 16384 * 0.5
}

TEST_CASE("database skeleton terms come from the stored live skeleton, else the stored one", "[match][features]") {
  MotionDatabase db = DatabaseOf2Descriptors();
  Motion m;
  MotionFrame f = BoxFrame();
  for (JointState& j : f.skeleton.joints) j.confidence = 1, j.position = {0, 0, 2850};
  f.skeleton[Joint::kLeftHand].position = {500, 0, 2850};  // the output skeleton
  f.live = f.skeleton;
  f.live[Joint::kLeftHand].position = {-500, 0, 2850};  // what the camera saw
  m.frames = {f, f};
  m.frames[1].has_live = true;
  db.motions.push_back(m);
  const FeatureSpec spec{FeatureSet::kSkeleton, 1.0, 285.0};
  const FeatureDatabase out = FeaturesOf(db, spec);
  const size_t hand_x = 2 + 2;
  CHECK(out.frame(0)[hand_x] == 32768 + 8192);  // no live skeleton: the stored one
  CHECK(out.frame(1)[hand_x] == 32768 - 8192);  // the live one
  FeatureSpec neutral = spec;
  neutral.use_stored_skeleton = false;
  CHECK(FeaturesOf(db, neutral).frame(0)[hand_x] == 32768);
}

TEST_CASE("projection terms follow the feature set, scaled, and are zeros when missing", "[match][features]") {
  const std::vector<uint16_t> fd(2, 0);
  std::vector<uint16_t> proj(kProjectionValues);
  for (size_t i = 0; i < proj.size(); ++i) proj[i] = static_cast<uint16_t>(1000 * (i + 1));
  FeatureSpec spec{FeatureSet::kShape, 1.0, 285.0};
  CHECK(FeatureDim(spec, 2) == 4);  // weight 0: no projection terms
  spec.projection_weight = 2.5;
  REQUIRE(FeatureDim(spec, 2) == 4 + kProjectionValues);
  const StoredPersonStats box = Box(100, 20, 139, 219, 120.0f);
  const std::vector<uint16_t> v = FrameFeatures({&fd, box, nullptr, &proj}, spec);
  REQUIRE(v.size() == FeatureDim(spec, 2));
  CHECK(v[4] == 2500);        // 1000 x 2.5
  CHECK(v[4 + 15] == 40000);  // 16000 x 2.5
  proj[3] = 60000;            // x 2.5 saturates
  CHECK(FrameFeatures({&fd, box, nullptr, &proj}, spec)[4 + 3] == 65535);
  const std::vector<uint16_t> none = FrameFeatures({&fd, box, nullptr, nullptr}, spec);
  REQUIRE(none.size() == v.size());
  for (size_t i = 4; i < none.size(); ++i) CHECK(none[i] == 0);
  const std::vector<uint16_t> wrong_size(3, 7);
  CHECK(FrameFeatures({&fd, box, nullptr, &wrong_size}, spec)[4] == 0);
}

TEST_CASE("database projection terms come from the stored projection, zeros without one", "[match][features]") {
  MotionDatabase db = DatabaseOf2Descriptors();
  Motion m;
  const MotionFrame f = BoxFrame();
  m.frames = {f, f};
  m.frames[1].projection.resize(kProjectionValues);
  for (size_t i = 0; i < kProjectionValues; ++i) m.frames[1].projection[i] = static_cast<uint16_t>(100 * (i + 1));
  db.motions.push_back(m);
  FeatureSpec spec{FeatureSet::kShape, 1.0, 285.0};
  spec.projection_weight = 2.0;
  const FeatureDatabase out = FeaturesOf(db, spec);
  REQUIRE(out.dim == 4 + kProjectionValues);
  const std::vector<uint16_t> without(out.frame(0), out.frame(0) + out.dim);
  const std::vector<uint16_t> with(out.frame(1), out.frame(1) + out.dim);
  CHECK(without != with);
  CHECK(with == FrameFeatures({&f.descriptor.values, f.stats, nullptr, &m.frames[1].projection}, spec));
  CHECK(with[4] == 200);        // 100 x 2
  CHECK(with[4 + 15] == 3200);  // 1600 x 2
  for (size_t i = 4; i < without.size(); ++i) CHECK(without[i] == 0);
  for (size_t i = 0; i < 4; ++i) CHECK(without[i] == with[i]);
  // Weight 0: no projection terms, and the two frames are alike.
  spec.projection_weight = 0;
  const FeatureDatabase plain = FeaturesOf(db, spec);
  REQUIRE(plain.dim == 4);
  CHECK(std::vector<uint16_t>(plain.frame(0), plain.frame(0) + 4) ==
        std::vector<uint16_t>(plain.frame(1), plain.frame(1) + 4));
}

TEST_CASE("the matching features carry the projection terms at kMatchingProjectionWeight", "[match][features]") {
  CHECK(MatchingFeatureSpec().projection_weight == kMatchingProjectionWeight);
  CHECK(kMatchingProjectionWeight > 0);
  CHECK(FeatureDim(MatchingFeatureSpec(), 16) == FeatureDim(FeatureSet::kBody, 16) + kProjectionValues);
  CHECK(FeatureSpec{}.projection_weight == 0);
}
