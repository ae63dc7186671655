#include <catch2/catch.hpp>

#include "lib/pipeline/feature_names.h"
#include "lib/pipeline/presence.h"

using namespace depthcap;

TEST_CASE("a user enters after enter_frames seen frames and leaves after leave_frames missed", "[pipeline]") {
  PresenceFilter p(2, 3);
  CHECK(p.Update(true) == PresenceChange::kNone);
  CHECK_FALSE(p.present());
  CHECK(p.Update(true) == PresenceChange::kEntered);
  CHECK(p.present());
  CHECK(p.Update(false) == PresenceChange::kNone);
  CHECK(p.Update(false) == PresenceChange::kNone);
  CHECK(p.Update(true) == PresenceChange::kNone);  // the run of misses starts over
  CHECK(p.Update(false) == PresenceChange::kNone);
  CHECK(p.Update(false) == PresenceChange::kNone);
  CHECK(p.Update(false) == PresenceChange::kLeft);
  CHECK_FALSE(p.present());
  CHECK(p.Update(true) == PresenceChange::kNone);  // one spurious frame is no user
  CHECK(p.Update(false) == PresenceChange::kNone);
  CHECK_FALSE(p.present());
}

TEST_CASE("hysteresis of 0 or 1 frame follows every frame", "[pipeline]") {
  PresenceFilter p(0, 1);
  CHECK(p.Update(true) == PresenceChange::kEntered);
  CHECK(p.Update(false) == PresenceChange::kLeft);
  p.Update(true);
  p.Reset();
  CHECK_FALSE(p.present());
}

TEST_CASE("feature set names of the config", "[pipeline]") {
  for (FeatureSet f :
       {FeatureSet::kPaper, FeatureSet::kBothSigns, FeatureSet::kShape, FeatureSet::kSkeleton, FeatureSet::kBody}) {
    const Result<FeatureSet> back = ParseFeatureSet(FeatureSetConfigName(f));
    REQUIRE(back.ok());
    CHECK(*back == f);
  }
  CHECK(ParseFeatureSet("depth").value() == FeatureSet::kSkeleton);
  CHECK(ParseFeatureSet("skeleton").value() == FeatureSet::kSkeleton);
  CHECK(ParseFeatureSet("both_signs").value() == FeatureSet::kBothSigns);
  const Result<FeatureSet> bad = ParseFeatureSet("colour");
  REQUIRE_FALSE(bad.ok());
  CHECK(bad.status().message().find("'colour'") != std::string::npos);
}
