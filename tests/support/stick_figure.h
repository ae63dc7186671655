// Synthetic people for the skeleton tests: a figure of capsules (head disc, torso
// block, two-segment limbs) drawn into a mask and a flat depth frame, with the joint
// pixels it was drawn from as the truth.
#pragma once

#include <array>

#include "lib/core/depth_frame.h"
#include "lib/core/mask.h"
#include "lib/core/skeleton.h"

namespace depthcap::testing {

struct StickFigure {
  std::array<Point2, kJointCount> joints{};  // truth, pixels
  float limb_radius = 5;                     // arms, pixels; legs are 1.4 times thicker
  float head_radius = 11;
  float torso_half_width = 25;

  Point2& operator[](Joint j) { return joints[static_cast<size_t>(j)]; }
  const Point2& operator[](Joint j) const { return joints[static_cast<size_t>(j)]; }
};

// A standing figure at 320x240 with arms held out sideways and legs apart.
StickFigure ArmsOutFigure();

// The figure scaled by `s` about the image origin (for 640x480: s = 2).
StickFigure Scaled(StickFigure f, float s);

// Draws the figure; every body pixel gets depth `depth_mm`.
void DrawFigure(const StickFigure& f, float depth_mm, DepthFrame* frame, Mask* mask);

}  // namespace depthcap::testing
