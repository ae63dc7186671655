// Enrollment from the synthetic performer: a real render -> segment -> descriptor ->
// skeleton pass into Motion records, checked against the renderer's exact truth.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

#include "lib/descriptor/projection.h"
#include "lib/enroll/enroll.h"
#include "lib/enroll/msr_source.h"
#include "lib/enroll/performer_source.h"
#include "lib/forest/estimate.h"
#include "lib/performer/render.h"
#include "lib/segment/segment.h"
#include "lib/skeleton/morphological_skeleton.h"
#include "lib/synth/room.h"
#include "tests/support/joint_model.h"
#include "tests/support/shared_data.h"

using namespace depthcap;

namespace {

SyntheticRecording Punch(size_t frames) {
  SyntheticRecording r;
  r.motion = "punch";
  r.frames = frames;
  r.placement.z_mm = 3000;
  return r;
}

// The truth of every frame, by reading a second, identical source.
std::vector<Skeleton> Truths(const SyntheticRecording& r) {
  std::vector<Skeleton> out;
  auto source = OpenSyntheticSource(r);
  REQUIRE(source.ok());
  DepthFrame frame;
  std::optional<Skeleton> truth;
  for (size_t guard = 0; guard < 1000 && *(*source)->Next(&frame, &truth); ++guard) out.push_back(*truth);
  return out;
}

// The depth frames of a recording, by reading a second, identical source.
std::vector<DepthFrame> Frames(const SyntheticRecording& r) {
  auto source = OpenSyntheticSource(r);
  REQUIRE(source.ok());
  std::vector<DepthFrame> out;
  DepthFrame frame;
  std::optional<Skeleton> truth;
  for (size_t guard = 0; guard < 1000 && *(*source)->Next(&frame, &truth); ++guard) out.push_back(frame);
  return out;
}

// Two skeletons with the same joint positions, to the last bit.
bool SamePositions(const Skeleton& a, const Skeleton& b) {
  for (size_t j = 0; j < kJointCount; ++j) {
    const Point3 p = a.joints[j].position, q = b.joints[j].position;
    if (!(p.x == q.x && p.y == q.y && p.z == q.z)) return false;
  }
  return true;
}

// A source whose ground truth is lost (every joint at 0, confidence 0, as MSR
// Action3D's files record a tracker that lost the person) on the frames in `lost`.
class LosingTracker : public EnrollmentSource {
 public:
  LosingTracker(std::unique_ptr<EnrollmentSource> inner, std::vector<uint64_t> lost)
      : inner_(std::move(inner)), lost_(std::move(lost)) {}
  double fps() const override { return inner_->fps(); }
  size_t frame_count() const override { return inner_->frame_count(); }
  Result<bool> Next(DepthFrame* frame, std::optional<Skeleton>* truth) override {
    Result<bool> more = inner_->Next(frame, truth);
    if (more.ok() && *more && std::count(lost_.begin(), lost_.end(), frame->frame_number) > 0) *truth = Skeleton{};
    return more;
  }

 private:
  std::unique_ptr<EnrollmentSource> inner_;
  std::vector<uint64_t> lost_;
};

// `r`'s motion enrolled from `source` with the morphological skeleton, the first
// `room_frames` frames learned as the room.
Result<Motion> EnrollMorph(EnrollmentSource& source, const SyntheticRecording& r, EnrollStats* stats = nullptr,
                           int room_frames = 0) {
  EnrollOptions options;
  options.skeleton = SkeletonSource::kMorphological;
  options.room_frames = room_frames;
  return EnrollMotion(source, SyntheticLabel(r), options, stats);
}

float Distance(const Point3& a, const Point3& b) {
  return std::sqrt((a.x - b.x) * (a.x - b.x) + (a.y - b.y) * (a.y - b.y) + (a.z - b.z) * (a.z - b.z));
}

}  // namespace

TEST_CASE("Synthetic sources refuse bad recordings", "[enroll]") {
  SyntheticRecording r = Punch(3);
  r.motion = "moonwalk";
  CHECK(OpenSyntheticSource(r).status().code() == StatusCode::kNotFound);
  r = Punch(3);
  r.fps = 0;
  CHECK(OpenSyntheticSource(r).status().code() == StatusCode::kInvalidArgument);
  r = Punch(3);
  r.body.height_mm = 300;
  CHECK(OpenSyntheticSource(r).status().code() == StatusCode::kInvalidArgument);
  CHECK(SyntheticLabel(Punch(3)).name == "punch-h1750-s1");
}

TEST_CASE("Enrolling a synthetic motion with its ground truth", "[enroll]") {
  const SyntheticRecording r = Punch(12);
  auto source = OpenSyntheticSource(r);
  REQUIRE(source.ok());
  CHECK((*source)->frame_count() == 12);
  EnrollStats stats;
  Result<Motion> m = EnrollMotion(**source, SyntheticLabel(r), EnrollOptions{}, &stats);
  REQUIRE(m.ok());
  CHECK(stats.frames_read == 12);
  CHECK(m->frames.size() + stats.no_person + stats.no_outline + stats.no_truth == 12);
  CHECK(stats.no_truth == 0);
  REQUIRE(m->frames.size() >= 8);
  const std::vector<Skeleton> truths = Truths(r);
  for (const MotionFrame& f : m->frames) {
    CHECK(f.descriptor.values.size() == 16);
    REQUIRE(f.frame_index < truths.size());
    const Skeleton& t = truths[f.frame_index];
    for (size_t j = 0; j < kJointCount; ++j) CHECK(f.skeleton.joints[j].position.x == t.joints[j].position.x);
    CHECK(f.stats.pixel_count > 1000);
    CHECK(std::abs(f.stats.median_depth_mm - 3000.0) < 400.0);
  }
  // The same recording enrolls to the same content, bit for bit.
  auto again = OpenSyntheticSource(r);
  Result<Motion> m2 = EnrollMotion(**again, SyntheticLabel(r), EnrollOptions{});
  REQUIRE(m2.ok());
  CHECK(m2->content_hash == m->content_hash);
}

TEST_CASE("Enrolling with the morphological skeleton", "[enroll]") {
  const SyntheticRecording r = Punch(8);
  auto source = OpenSyntheticSource(r);
  REQUIRE(source.ok());
  Result<Motion> m = EnrollMorph(**source, r);
  REQUIRE(m.ok());
  REQUIRE_FALSE(m->frames.empty());
  const std::vector<Skeleton> truths = Truths(r);
  std::vector<float> head_errors;
  bool differs = false;
  for (const MotionFrame& f : m->frames) {
    const Skeleton& t = truths[f.frame_index];
    head_errors.push_back(Distance(f.skeleton[Joint::kHead].position, t[Joint::kHead].position));
    differs = differs || f.skeleton[Joint::kRightHand].position.x != t[Joint::kRightHand].position.x;
  }
  std::sort(head_errors.begin(), head_errors.end());
  const float median = head_errors[head_errors.size() / 2];
  INFO("median head error " << median << " mm, worst " << head_errors.back() << " mm");
  CHECK(differs);          // it is measured, not copied from the truth
  CHECK(median < 150.0f);  // and on the typical frame it found the head (the worst frames
                           // are segmentation failures, measured in tests/lib/segment)
}

namespace {

// Frames (and their truths) from memory, each halved.
class HalvedSource : public EnrollmentSource {
 public:
  explicit HalvedSource(const SyntheticRecording& r) : frames_(Frames(r)), truths_(Truths(r)) {}
  double fps() const override { return 30; }
  size_t frame_count() const override { return frames_.size(); }
  Result<bool> Next(DepthFrame* frame, std::optional<Skeleton>* truth) override {
    if (next_ == frames_.size()) return false;
    *frame = HalveResolution(frames_[next_]);
    *truth = truths_[next_++];
    return true;
  }

 private:
  std::vector<DepthFrame> frames_;
  std::vector<Skeleton> truths_;
  size_t next_ = 0;
};

}  // namespace

TEST_CASE("A 640x480 recording is enrolled at the working resolution, as the daemon sees it", "[enroll]") {
  SyntheticRecording r = Punch(6);
  r.width = 640;
  r.height = 480;
  auto camera = OpenSyntheticSource(r);
  REQUIRE(camera.ok());
  HalvedSource halved(r);
  Result<Motion> a = EnrollMorph(**camera, r);
  Result<Motion> b = EnrollMorph(halved, r);
  REQUIRE(a.ok());
  REQUIRE(b.ok());
  REQUIRE(a->frames.size() == b->frames.size());
  REQUIRE(a->frames.size() >= 4);
  for (size_t i = 0; i < a->frames.size(); ++i) {
    INFO("frame " << i);
    const MotionFrame &x = a->frames[i], &y = b->frames[i];
    CHECK(x.stats.max_u < 320);  // the working frame's pixels, not the camera's
    CHECK(x.stats.pixel_count == y.stats.pixel_count);
    CHECK(x.descriptor.values == y.descriptor.values);
    CHECK(SamePositions(x.skeleton, y.skeleton));
    CHECK(x.projection == y.projection);
  }
  CHECK(a->content_hash == b->content_hash);
}

TEST_CASE("Enrollment stores each frame's side and top projection descriptors", "[enroll]") {
  const SyntheticRecording r = Punch(10);
  auto source = OpenSyntheticSource(r);
  REQUIRE(source.ok());
  Result<Motion> m = EnrollMotion(**source, SyntheticLabel(r), EnrollOptions{});
  REQUIRE(m.ok());
  REQUIRE(m->frames.size() >= 8);
  // The frames again, to compute what the projection must be: DescribeProjections on
  // the segmented person with ProjectionParams{} and kProjectionDescriptor.
  const std::vector<DepthFrame> frames = Frames(r);
  size_t with = 0;
  for (const MotionFrame& f : m->frames) {
    INFO("frame " << f.frame_index);
    REQUIRE(f.frame_index < frames.size());
    const Result<Segmentation> seg = SegmentPerson(frames[f.frame_index]);
    REQUIRE(seg.ok());
    const Result<Descriptor> want =
        DescribeProjections(frames[f.frame_index], seg->mask, ProjectionParams{}, kProjectionDescriptor);
    if (!want.ok()) {
      CHECK(f.projection.empty());
      continue;
    }
    REQUIRE(f.projection.size() == kProjectionValues);
    CHECK(f.projection == want->values);
    ++with;
  }
  CHECK(with == m->frames.size());  // a whole standing person at 3 m always projects
  // The projections differ between frames of a punch (the arm moves toward the camera).
  CHECK(m->frames.front().projection != m->frames.back().projection);
  // And they are part of the content: the hash differs without them.
  std::vector<MotionFrame> without = m->frames;
  for (MotionFrame& f : without) f.projection.clear();
  CHECK(ContentHash(without) != m->content_hash);
}

TEST_CASE("Frames whose ground truth the tracker lost are not enrolled", "[enroll]") {
  const SyntheticRecording r = Punch(10);
  auto inner = OpenSyntheticSource(r);
  REQUIRE(inner.ok());
  LosingTracker source(std::move(*inner), {3, 4, 7});
  EnrollStats stats;
  Result<Motion> m = EnrollMotion(source, SyntheticLabel(r), EnrollOptions{}, &stats);
  REQUIRE(m.ok());
  CHECK(stats.no_truth == 3);
  CHECK(m->frames.size() + stats.no_person + stats.no_outline + stats.no_truth == 10);
  for (const MotionFrame& f : m->frames) {
    CHECK(f.frame_index != 3);
    CHECK(f.frame_index != 4);
    CHECK(f.frame_index != 7);
    CHECK(HasEveryJoint(f.skeleton));
  }
  // A truth with one joint missing is not a pose either; a whole one is.
  Skeleton one_missing;
  for (JointState& j : one_missing.joints) j.confidence = 1.0f;
  CHECK(HasEveryJoint(one_missing));
  one_missing[Joint::kLeftFoot].confidence = 0;
  CHECK_FALSE(HasEveryJoint(one_missing));
  // The morphological skeleton does not need the truth: every frame with a person enrolls.
  auto again = OpenSyntheticSource(r);
  REQUIRE(again.ok());
  LosingTracker morph_source(std::move(*again), {3, 4, 7});
  EnrollStats morph_stats;
  REQUIRE(EnrollMorph(morph_source, r, &morph_stats).ok());
  CHECK(morph_stats.no_truth == 0);
}

TEST_CASE("A real MSR sequence whose tracker lost the bending person enrolls only its posed frames", "[enroll][data]") {
  const std::string dir = depthcap::testing::SharedDataOrSkip("msr-action3d");
  const std::string name = "a13_s06_e01";  // bend: the truth is every joint at 0 mid-bend
  auto source = OpenMsrSource(dir + "/depth/" + name + "_sdepth.mat", dir + "/skeleton/" + name + "_skeleton3D.txt");
  REQUIRE(source.ok());
  Result<std::vector<MsrSkeleton>> truth = ReadMsrSkeletons(dir + "/skeleton/" + name + "_skeleton3D.txt");
  REQUIRE(truth.ok());
  size_t lost = 0;
  for (const MsrSkeleton& s : *truth) lost += HasEveryJoint(MsrToSkeleton(s, Intrinsics::KinectV1(320, 240))) ? 0 : 1;
  REQUIRE(lost > 0);
  EnrollStats stats;
  Result<Motion> m = EnrollMotion(**source, MsrLabel({13, 6, 1, "", ""}), EnrollOptions{}, &stats);
  REQUIRE(m.ok());
  CHECK(stats.no_truth > 0);
  CHECK(stats.no_truth <= lost);
  CHECK(m->frames.size() + stats.no_person + stats.no_outline + stats.no_truth == stats.frames_read);
  for (const MotionFrame& f : m->frames) {
    REQUIRE(f.frame_index < truth->size());
    CHECK(HasEveryJoint(MsrToSkeleton((*truth)[f.frame_index], Intrinsics::KinectV1(320, 240))));
  }
}

// With a database's joint model (lib/forest): the live skeleton each frame stores is
// the estimator's, run as the database's inference, as the daemon's live skeleton is then.
TEST_CASE("with a joint model, each frame's live skeleton is the estimator's", "[enroll][joint_model]") {
  const SyntheticRecording r = Punch(40);
  const forest::Forest& model = testing::SmallJointModel();
  const std::vector<DepthFrame> frames = Frames(r);
  std::vector<Skeleton> newest;
  size_t unlike_newest = 0;
  for (int inference = forest::kInferenceVersion; inference >= forest::kOldestInference; --inference) {
    INFO("inference " << inference);
    EnrollOptions options;
    options.joint_model = &model;
    options.joint_inference = inference;
    auto source = OpenSyntheticSource(r);
    REQUIRE(source.ok());
    Result<Motion> m = EnrollMotion(**source, SyntheticLabel(r), options);
    REQUIRE(m.ok());
    REQUIRE(m->frames.size() >= 6);
    size_t unlike_morph = 0;
    for (size_t i = 0; i < m->frames.size(); ++i) {
      const MotionFrame& f = m->frames[i];
      INFO("frame " << f.frame_index);
      REQUIRE(f.has_live);
      const Result<Segmentation> seg = SegmentPerson(frames[f.frame_index]);
      REQUIRE(seg.ok());
      const Result<Skeleton> want =
          forest::EstimateSkeleton(model, frames[f.frame_index], seg->mask, forest::InferenceOptions(inference));
      REQUIRE(want.ok());
      CHECK(SamePositions(f.live, *want));
      const Result<Skeleton> morph = MorphologicalSkeleton(frames[f.frame_index], seg->mask);
      unlike_morph += !morph.ok() || !SamePositions(f.live, *morph);
      if (inference == forest::kInferenceVersion) {
        newest.push_back(f.live);
      } else {
        REQUIRE(i < newest.size());
        unlike_newest += !SamePositions(f.live, newest[i]);
      }
    }
    CHECK(unlike_morph == m->frames.size());
    // The pose stays the ground truth (the default source).
    CHECK_FALSE(SamePositions(m->frames[0].skeleton, m->frames[0].live));
  }
  // The punch reaches toward the camera: the inferences differ on some frame (one
  // of these 40 with this model), so each frame above was made by the inference asked for.
  CHECK(unlike_newest > 0);
}

TEST_CASE("enrolling with the estimated skeleton stores it as the pose, and needs a model", "[enroll][joint_model]") {
  const SyntheticRecording r = Punch(5);
  EnrollOptions options;
  options.skeleton = SkeletonSource::kEstimated;
  auto source = OpenSyntheticSource(r);
  REQUIRE(source.ok());
  Result<Motion> refused = EnrollMotion(**source, SyntheticLabel(r), options);
  REQUIRE_FALSE(refused.ok());
  CHECK(refused.status().code() == StatusCode::kInvalidArgument);
  CHECK_THAT(refused.status().message(), Catch::Contains("needs a database with a joint model"));
  options.joint_model = &testing::SmallJointModel();
  auto again = OpenSyntheticSource(r);
  REQUIRE(again.ok());
  Result<Motion> m = EnrollMotion(**again, SyntheticLabel(r), options);
  REQUIRE(m.ok());
  REQUIRE_FALSE(m->frames.empty());
  for (const MotionFrame& f : m->frames) CHECK(SamePositions(f.skeleton, f.live));
}

namespace {

// `empty` frames of the recording's room with nobody in it, then the recording.
class EmptyRoomFirst : public EnrollmentSource {
 public:
  EmptyRoomFirst(const SyntheticRecording& r, size_t empty)
      : inner_(std::move(OpenSyntheticSource(r)).value()),
        renderer_(RandomRoom(r.seed, r.placement.x_mm, r.placement.z_mm), r.width, r.height),
        empty_(empty) {}
  double fps() const override { return inner_->fps(); }
  size_t frame_count() const override { return empty_ + inner_->frame_count(); }
  Result<bool> Next(DepthFrame* frame, std::optional<Skeleton>* truth) override {
    if (shown_ == empty_) return inner_->Next(frame, truth);
    *frame = renderer_.RenderPeople({}, FrameSeed(77, shown_++)).frame;
    truth->reset();
    return true;
  }

 private:
  std::unique_ptr<EnrollmentSource> inner_;
  PerformerRenderer renderer_;
  size_t empty_, shown_ = 0;
};

}  // namespace

TEST_CASE("an empty room first: learned, not enrolled, and the same person after it", "[enroll]") {
  const SyntheticRecording r = Punch(10);
  auto plain = OpenSyntheticSource(r);
  REQUIRE(plain.ok());
  Result<Motion> without = EnrollMorph(**plain, r);
  EmptyRoomFirst room_first(r, 5);
  EnrollStats stats;
  Result<Motion> with = EnrollMorph(room_first, r, &stats, 5);
  REQUIRE(without.ok());
  REQUIRE(with.ok());
  CHECK(stats.room == 5);
  CHECK(stats.frames_read == 15);
  REQUIRE(with->frames.size() == without->frames.size());  // nobody lost
  bool other_masks = false;
  for (size_t i = 0; i < with->frames.size(); ++i) {
    INFO("frame " << i);
    CHECK(with->frames[i].frame_index == without->frames[i].frame_index);
    // The same person (here without furniture beside them), segmented from a frame
    // without its room: the feet are no longer cut where the floor was found.
    const double a = with->frames[i].stats.pixel_count, b = without->frames[i].stats.pixel_count;
    CHECK(std::abs(a - b) <= 0.02 * b);
    other_masks = other_masks || a != b;
  }
  CHECK(other_masks);  // the frames were segmented without their room
}
