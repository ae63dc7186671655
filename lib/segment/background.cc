#include "lib/segment/background.h"

#include <algorithm>
#include <cstdlib>

namespace depthcap {
namespace {

constexpr uint16_t kNone = 0xFFFF;  // a threshold no reading passes (deeper_above_) or every one does (keep_below_)

}  // namespace

int BackgroundMarginMm(int background_mm) {
  const int64_t z = background_mm;
  return 30 + static_cast<int>(74 * z * z / 10'000'000);
}

BackgroundModel::BackgroundModel(const BackgroundTuning& tuning) : tuning_(tuning) {
  tuning_.reveal_frames = std::clamp(tuning_.reveal_frames, 1, 255);
}

void BackgroundModel::Reset() { learned_ = 0, width_ = 0, height_ = 0; }

void BackgroundModel::Start(const DepthFrame& frame) {
  width_ = frame.width, height_ = frame.height;
  learned_ = 0;
  const size_t n = frame.depth_mm.size();
  background_.assign(n, 0);
  keep_below_.assign(n, kNone);
  deeper_above_.assign(n, kNone);
  candidate_.assign(n, 0);
  run_.assign(n, 0);
}

void BackgroundModel::Learn(const DepthFrame& frame) {
  for (size_t i = 0; i < background_.size(); ++i) background_[i] = std::max(background_[i], frame.depth_mm[i]);
  if (++learned_ < tuning_.learn_frames) return;
  for (int v = 0; v < height_; ++v) {
    for (int u = 0; u < width_; ++u) UpdateThresholds(u, v);
  }
}

void BackgroundModel::UpdateThresholds(int u, int v) {
  const size_t i = static_cast<size_t>(v) * static_cast<size_t>(width_) + static_cast<size_t>(u);
  const int bg = background_[i];
  deeper_above_[i] = bg == 0 ? kNone : static_cast<uint16_t>(std::min<int>(kNone, bg + BackgroundMarginMm(bg)));
  int nearest = 0;
  for (int y = std::max(0, v - 1); y <= std::min(height_ - 1, v + 1); ++y) {
    for (int x = std::max(0, u - 1); x <= std::min(width_ - 1, u + 1); ++x) {
      const int b = background_[static_cast<size_t>(y) * static_cast<size_t>(width_) + static_cast<size_t>(x)];
      if (b != 0 && (nearest == 0 || b < nearest)) nearest = b;
    }
  }
  keep_below_[i] = nearest == 0 ? kNone : static_cast<uint16_t>(std::max(0, nearest - BackgroundMarginMm(nearest)));
}

void BackgroundModel::Uncover(size_t i, uint16_t depth_mm) {
  if (run_[i] > 0 && std::abs(depth_mm - candidate_[i]) <= BackgroundMarginMm(candidate_[i])) {
    ++run_[i];
  } else {
    candidate_[i] = depth_mm;
    run_[i] = 1;
  }
  if (run_[i] < tuning_.reveal_frames) return;
  background_[i] = candidate_[i];
  run_[i] = 0;
  const int u = static_cast<int>(i % static_cast<size_t>(width_)),
            v = static_cast<int>(i / static_cast<size_t>(width_));
  for (int y = std::max(0, v - 1); y <= std::min(height_ - 1, v + 1); ++y) {
    for (int x = std::max(0, u - 1); x <= std::min(width_ - 1, u + 1); ++x) UpdateThresholds(x, y);
  }
}

void BackgroundModel::Remove(const DepthFrame& frame, DepthFrame* out) {
  // Per row, one branch-free pass (the compiler vectorises it), then, in the rows
  // where some pixel reads deeper than its background (few), those pixels.
  const size_t w = static_cast<size_t>(width_);
  for (size_t row = 0; row < background_.size(); row += w) {
    const uint16_t* in = frame.depth_mm.data() + row;
    const uint16_t *keep_below = keep_below_.data() + row, *deeper_above = deeper_above_.data() + row;
    uint16_t* kept = out->depth_mm.data() + row;
    uint16_t* run = run_.data() + row;
    uint16_t deeper_seen = 0;
    for (size_t i = 0; i < w; ++i) {
      const uint16_t d = in[i];
      kept[i] = d < keep_below[i] ? d : 0;
      const uint16_t deeper = d > deeper_above[i] ? 0xFFFF : 0;
      run[i] &= deeper;  // a run ends where the reading is not deeper
      deeper_seen |= deeper;
    }
    if (deeper_seen == 0) continue;
    for (size_t i = 0; i < w; ++i) {
      if (in[i] > deeper_above[i]) Uncover(row + i, in[i]);
    }
  }
}

void BackgroundModel::Apply(const DepthFrame& frame, DepthFrame* out) {
  out->width = frame.width, out->height = frame.height;
  out->capture_time_us = frame.capture_time_us, out->frame_number = frame.frame_number;
  out->intrinsics = frame.intrinsics;
  if (!enabled()) {
    out->depth_mm = frame.depth_mm;
    return;
  }
  const bool sized = frame.width > 0 && frame.height > 0 &&
                     frame.depth_mm.size() == static_cast<size_t>(frame.width) * static_cast<size_t>(frame.height);
  if (!sized) {  // malformed: passed on for the stages to report, and the room learned again after it
    out->depth_mm = frame.depth_mm;
    width_ = height_ = 0;
    return;
  }
  if (frame.width != width_ || frame.height != height_) Start(frame);
  out->depth_mm.resize(frame.depth_mm.size());
  if (learning()) {
    Learn(frame);
    std::fill(out->depth_mm.begin(), out->depth_mm.end(), uint16_t{0});
    return;
  }
  Remove(frame, out);
}

}  // namespace depthcap
