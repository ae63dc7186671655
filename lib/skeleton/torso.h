// Internal to lib/skeleton: the torso (steps 1-3 of morphological_skeleton.h).
#pragma once

#include <opencv2/core.hpp>

#include "lib/core/depth_frame.h"
#include "lib/core/status.h"
#include "lib/skeleton/body_image.h"
#include "lib/skeleton/morphological_skeleton.h"

namespace depthcap::skeleton_internal {

struct Torso {
  cv::Mat region;                        // 255 on the torso (the opened body), image size
  cv::Mat grown;                         // the region grown by one pixel, within the body
  int top = 0, bottom = 0;               // first and last torso rows
  double mean_width = 0;                 // W: torso pixels / torso rows, pixels
  int shoulder_row = 0;                  // first row from the top about W wide
  int hip_row = 0;                       // first row from the bottom about W wide
  RowSpan shoulder_span;                 // a1 .. a2
  RowSpan hip_span;                      // d1 .. d2
  Point2 left_shoulder, right_shoulder;  // person's left = image left (smaller u)
  Point2 left_hip, right_hip;
  Point2 neck;        // b: on top of the torso, between the shoulders
  Point2 hip_centre;  // e: midpoint of the hips
  Point2 centre;      // the torso joint: between neck and hip centre
};

// The torso of `body` (8-bit, 255 = the person, one component).
// Errors: NotFound when the body is too thin to hold a torso.
Result<Torso> FindTorso(const cv::Mat& body, const SkeletonTuning& tuning);

struct HeadEstimate {
  Point2 pixel;
  float confidence = 0;
};

// Head c: the body above the neck within a band of half the torso width; its centre
// lies between the topmost point and the torso's top. Confidence 0.3 (put above
// the neck) when nothing of the body is there.
HeadEstimate FindHead(const cv::Mat& body, const Torso& torso);

}  // namespace depthcap::skeleton_internal
