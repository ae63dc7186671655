// The limbs of the 15-joint skeleton (lib/core/skeleton.h) as joint pairs, the joint
// nearer the trunk first, for tests that walk a body's rigid segments (bone lengths,
// rendered tubes). Header-only.
#pragma once

#include <array>
#include <utility>

#include "lib/core/skeleton.h"

namespace depthcap::testing {

// Upper and lower arm, thigh and shin, left side before right: 8 segments.
inline constexpr std::array<std::pair<Joint, Joint>, 8> kLimbs = {{{Joint::kLeftShoulder, Joint::kLeftElbow},
                                                                   {Joint::kLeftElbow, Joint::kLeftHand},
                                                                   {Joint::kRightShoulder, Joint::kRightElbow},
                                                                   {Joint::kRightElbow, Joint::kRightHand},
                                                                   {Joint::kLeftHip, Joint::kLeftKnee},
                                                                   {Joint::kLeftKnee, Joint::kLeftFoot},
                                                                   {Joint::kRightHip, Joint::kRightKnee},
                                                                   {Joint::kRightKnee, Joint::kRightFoot}}};

}  // namespace depthcap::testing
