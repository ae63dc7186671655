// Background removal for several people: every person in a depth frame, each with
// its own mask, nearest first.
//
// The same steps as SegmentPerson (segment.h, segment_steps.h), with these changes:
//   1. Floor, candidates and eq. (1) as SegmentPerson. When the split separates a
//      near class holding a person from a background, the far class is labelled too
//      (people further back are in it); otherwise every candidate is labelled, as
//      SegmentPerson does. A person the threshold cuts through (their front near,
//      their back far) is joined again: regions of the two classes that touch with
//      continuous depth (DepthContinuity), chained, SegmentPerson's choice left out,
//      become one region of the near class when together they are person-like and
//      pass step 3 as a person; else they stay apart (after each class's cuts of
//      step 2). Furniture just behind a person, touching their edge with continuous
//      depth, can join them (then their mask holds it).
//   2. Two people side by side touching (holding hands, shoulder to shoulder) at one
//      depth are one region. A person-like region is cut in two (when both sides are
//      person-like) if it is wider than
//      PeopleTuning::split_min_width_mm at its mean depth and its column occupancy
//      (region pixels per column) has a valley between two peaks: both peaks at
//      least split_min_peak_share of the highest column, the valley at most
//      split_max_valley_share of the lower peak, and each side person-sized. One
//      person's occupancy has one peak (arms spread: low-high-low; legs apart: the
//      torso keeps the middle above half), so they are not cut.
//   3. People: every person-like region (SegmentPerson's hard checks) that also
//      covers min_person_area_m2 to max_person_area_m2 at its mean depth (strips of
//      furniture edges between shadows and pieces of the back wall pass the hard
//      checks), is at least min_person_height_mm tall and has a FurnitureLikeness
//      of at most max_furniture_likeness (these two are waived for the region
//      SegmentPerson chooses, among the near class's when eq. (1) splits) and, when
//      cut by the image's left or right border (furniture often is), has a top
//      (its top eighth of rows) spanning at most side_max_top_share of its width (a
//      head, not the top of a box). A person-like region that would be a satellite
//      of a larger one (inside its box, small, at its depth) is a satellite, not a
//      person. A region refused only by the height or the FurnitureLikeness check
//      is doubtful: when no person takes it (steps 4 and 5), it is returned alone in
//      PeopleSegmentation::doubtful (someone bending or crouching, or a box).
//   4. A person partly hidden by a nearer one falls into pieces with the nearer person
//      between them or in front. A piece (at least min_person_pixels / 4) joins a
//      person when
//      - the two are within merge_max_depth_mm in mean depth, together at most
//        merge_max_width_mm wide, side by side overlapping in rows by half the
//        smaller's height (or one above the other, in columns), and of the pixels
//        between them (the columns between over the common rows, or the rows between
//        over the common columns) at least merge_min_occluded have no depth or are
//        another person's, nearer than both by merge_occluder_step_mm, and at least
//        a third are that person's; or
//      - another person nearer by merge_occluder_step_mm has a box meeting the
//        person's (the person is partly hidden), and the piece, at most the person's
//        size, has a box meeting the person's, lies from satellite_nearer_mm in front
//        of to merge_max_depth_mm behind the person's mean depth, and together they
//        are at most merge_max_width_mm wide (an arm in front of a body cut by the
//        nearer person). Two people found this way are joined the same way (the
//        smaller into the larger; never a person into one it hides).
//      With one person nothing joins.
//   5. Satellites (step 4 of segment.h) go to the person they are nearest to (mean
//      depth difference plus box-centre distance in mm) among those they qualify
//      for; near contacts are added person by person, nearest first, a few rounds;
//      no region is given to two people, and only regions of the person's own eq. (1)
//      class are added.
//   6. Holes filled and stats per person. People are ordered by median depth
//      (nearest first; ties: smaller min_u first); beyond max_people the furthest
//      are dropped and counted.
// A frame of one person (nobody else passing step 3, the person passing its area
// and side-border checks and not cut by step 2) gives that person exactly as
// SegmentPerson does.
//
// Cost: SegmentPerson's, plus one more labelling and a pass over the labels' box
// (the touching regions of the two classes) when eq. (1) splits, a column
// histogram per large region, and the near-contact filter once per person.
// Thread-safety: pure function.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "lib/core/depth_frame.h"
#include "lib/core/mask.h"
#include "lib/core/status.h"
#include "lib/segment/floor.h"
#include "lib/segment/segment.h"
#include "lib/segment/threshold.h"

namespace depthcap {

inline constexpr int kMaxSegmentPeople = 6;

// Measured constants of SegmentPeople beyond SegmenterTuning (see steps 2 and 4).
struct PeopleTuning {
  // Step 3, measured on the scenes and on empty rooms (RandomRoom) at 320x240.
  double min_person_area_m2 = 0.12;       // strips of furniture edges: < 0.08
  double max_person_area_m2 = 1.0;        // pieces of the back wall: > 1.5
  double min_person_height_mm = 1000;     // low boxes: < 0.95 m
  double max_furniture_likeness = 0.955;  // people measured up to 0.94, a cabinet 0.96
  // At a side border: people (1.2-1.8 m tall, top share 0.19-0.39), furniture
  // (1.0-1.6 m, top share 0.42 at 1.27 m, else 0.72-1.0).
  double side_max_top_share = 0.5;       // the top eighth of rows' span / box width
  double split_min_width_mm = 900;       // narrower regions are never cut
  double split_min_peak_share = 0.5;     // of the highest column
  double split_max_valley_share = 0.25;  // of the lower peak
  double merge_max_depth_mm = 350;
  double merge_min_occluded = 0.8;
  double merge_occluder_step_mm = 250;
  double merge_max_width_mm = 1200;  // wider: a piece of furniture beside the nearer person
  // Step 1's join of a person eq. (1)'s threshold cuts through (off: the classes'
  // regions stay apart, as before the join; for measuring what it does).
  bool join_across_threshold = true;
};

struct SegmentedPerson {
  Mask mask;  // the frame's size; 1 = this person
  PersonStats stats;
  double plane_share = 0;  // the main region's one-plane share (PlaneShares), for diagnostics
  bool cut = false;        // whether its main region was cut from a wider one (step 2)
};

struct PeopleSegmentation {
  std::vector<SegmentedPerson> people;  // nearest first, at most max_people
  size_t dropped = 0;                   // person-like regions beyond max_people
  // Regions refused in step 3 only by the height or the FurnitureLikeness check and
  // given to no person, each alone (no satellites, no pieces), nearest first, at most
  // max_people: not people, but a known person bending or crouching may be one of
  // them (a tracker may let a user it follows continue on one; lib/track).
  std::vector<SegmentedPerson> doubtful;
  uint16_t threshold_mm = 0;      // as Segmentation
  bool background_split = false;  // eq. (1)'s classes labelled apart
  bool floor_removed = false;
  FloorPlane floor;
  DepthSplit split;
};

// Every person in `frame` (none: an empty `people`, not an error). InvalidArgument for
// an empty or malformed frame, or max_people outside 1..kMaxSegmentPeople.
Result<PeopleSegmentation> SegmentPeople(const DepthFrame& frame, const SegmenterOptions& options = {},
                                         int max_people = kMaxSegmentPeople, const PeopleTuning& tuning = {});

// Found people matched to true ones (for evaluation: a renderer's visible masks) by
// mask IoU, greedily: the pair of highest IoU first (ties: lower found, then lower
// truth index), then the highest of the rest, never a pair below min_iou.
struct PeopleMatch {
  std::vector<int> truth_of_found;   // per found mask: truth index, or -1 (a false person)
  std::vector<int> found_of_truth;   // per truth mask: found index, or -1 (missed)
  std::vector<double> iou_of_truth;  // per truth mask: the IoU of its match (0: none)
};
PeopleMatch MatchPeople(const std::vector<Mask>& found, const std::vector<Mask>& truth, double min_iou);

}  // namespace depthcap
