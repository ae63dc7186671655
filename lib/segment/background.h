// The empty room as background: the depth every pixel reads with nobody in view,
// learned from the first frames a camera gives, and removed from every frame after
// them, so that furniture, walls and the floor never reach segmentation (they can
// only become false people there).
//
// Contract (depths in mm, per pixel of the working frame):
//   - learning: over the first `learn_frames` frames the background is the deepest
//     reading each pixel gave (0 where it gave none); those frames come out empty.
//   - removal: with B the least background among the pixel and its 8 neighbours (a
//     pixel beside a depth edge of the room is judged by the edge's nearer side), a
//     reading is kept when there is no B (none of them read in the empty room) or
//     when it is nearer than B by more than BackgroundMarginMm(B): the sensor's noise
//     and quantisation at that depth, so that no reading of the room itself is kept
//     and a person stands out from a wall a hand's width behind them (the margin is
//     59 mm at 2 m, 96 at 3 m, 148 at 4 m). Every other reading becomes 0 (no
//     reading), so segmentation sees a background-free frame (as MSR Action3D's).
//   - uncovering: a pixel that reads deeper than its background by more than its
//     margin for `reveal_frames` frames in a row, each reading within the margin of
//     the first, takes the first as its background: a visitor present while the room
//     was learned, or furniture taken away, stops hiding what is behind after about
//     half a second. Nothing nearer ever becomes background after the learning: a
//     person standing still stays a person; furniture brought in later needs the
//     room learned again (Reset(), or the daemon restarted).
//   - a frame of another size than the first starts learning again from that frame;
//     a malformed one (its sample count not width x height) passes unchanged, for the
//     stages after to report, and the room is learned again after it.
// Integer arithmetic only: the same output on every machine. Deterministic.
// Thread-safety: one thread per BackgroundModel.
#pragma once

#include <cstdint>
#include <vector>

#include "lib/core/depth_frame.h"

namespace depthcap {

struct BackgroundTuning {
  int learn_frames = 0;    // frames the empty room is learned from; 0 = off (frames pass unchanged)
  int reveal_frames = 15;  // frames of a deeper reading before it becomes the background (>= 1)
};

// The largest difference (mm) from a background at `background_mm` that is still the
// background: 30 mm plus 7.4 mm per square metre of depth (about three times the
// Kinect v1's noise, Khoshelham & Elberink 2012, and one disparity step).
int BackgroundMarginMm(int background_mm);

class BackgroundModel {
 public:
  explicit BackgroundModel(const BackgroundTuning& tuning = {});

  // Whether it removes anything (learn_frames > 0).
  bool enabled() const { return tuning_.learn_frames > 0; }
  // Whether the frames given so far are still the room's learning.
  bool learning() const { return enabled() && learned_ < tuning_.learn_frames; }

  // `frame` with the background removed into *out (see the file comment); *out is
  // `frame` unchanged when not enabled. `out` may not be `frame`.
  void Apply(const DepthFrame& frame, DepthFrame* out);

  // Forgets the room: the next frames are learned again.
  void Reset();

 private:
  void Start(const DepthFrame& frame);
  void Learn(const DepthFrame& frame);
  void Remove(const DepthFrame& frame, DepthFrame* out);
  void Uncover(size_t i, uint16_t depth_mm);
  // The thresholds of pixel (u, v) from the backgrounds around it.
  void UpdateThresholds(int u, int v);

  BackgroundTuning tuning_;
  int width_ = 0, height_ = 0;
  int learned_ = 0;
  std::vector<uint16_t> background_;    // mm, 0 = none
  std::vector<uint16_t> keep_below_;    // a reading is kept when below: B - margin(B), 0xFFFF without B
  std::vector<uint16_t> deeper_above_;  // a reading uncovers when above: background + margin, 0xFFFF without
  std::vector<uint16_t> candidate_;     // the deeper reading being uncovered, mm
  std::vector<uint16_t> run_;           // frames in a row `candidate_` was read
};

}  // namespace depthcap
