// The PNG plots of `depthcap eval`'s report: the action confusion matrix, the
// distribution of the frames' root-relative errors and the error per joint.
#pragma once
#include <vector>

#include "app/depthcap/eval/tally.h"
#include "lib/image/rgb_image.h"

namespace depthcap::app {

// Rows: true action 1-20, columns: predicted 0-20 (0 = none); darker = larger share
// of the row. m: [truth][predicted] counts, 21 x 21.
RgbImage ConfusionImage(const std::vector<std::vector<int>>& m);
// Share of frames against root-relative mean joint error 0-450 mm, one curve per tally
// (red, green, blue, orange, purple), a grey line at 150 mm.
RgbImage CdfImage(const std::vector<const PoseTally*>& tallies);
// Per joint (skeleton.h's order) a bar per tally in the same colours; grid every 50 mm.
RgbImage JointImage(const std::vector<const PoseTally*>& tallies);

}  // namespace depthcap::app
