// The raw 11-bit <-> mm conversion of the Kinect v1 driver and of the fakenect dump
// writer (platform/kinect/raw_depth.h), and freenect:// URIs.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdlib>

#include "lib/core/depth_frame.h"
#include "platform/kinect/raw_depth.h"
#include "platform/kinect/uri.h"

namespace depthcap::kinect {
namespace {

TEST_CASE("the nominal table follows libfreenect's formula: raw 4 * const_shift + 1.5 is the zero plane") {
  const RawToMmTable t = MakeRawToMmTable(DepthParameters::Nominal());
  // x = 0 at raw 801.5: 10 * reference_distance = 1200 mm; raw 800 is a little nearer.
  CHECK(t[800] == 1193);  // 10 * (120 - 0.6279): libfreenect truncates
  CHECK(t[802] == 1202);
  CHECK(t[0] == 314);
  CHECK(t[1000] == 3948);
  CHECK(t[kRawNoReading] == 0);
}

TEST_CASE("the table rises over one run of valid entries, then reports no depth") {
  const RawToMmTable t = MakeRawToMmTable(DepthParameters::Nominal());
  int last_valid = -1;
  for (int raw = 0; raw < kRawNoReading; ++raw) {
    if (t[static_cast<size_t>(raw)] == 0) continue;
    REQUIRE(last_valid == raw - 1);  // no gap inside the run
    if (raw > 0) REQUIRE(t[static_cast<size_t>(raw)] >= t[static_cast<size_t>(raw - 1)]);
    REQUIRE(t[static_cast<size_t>(raw)] < kMaxDepthMm);
    last_valid = raw;
  }
  CHECK(last_valid > 1040);  // the far end, about 9.3 m, near raw 1050
  CHECK(last_valid < 1060);
  CHECK(t[static_cast<size_t>(last_valid)] > 9000);
}

TEST_CASE("mm -> raw -> mm is off by at most the quantisation error, which grows with depth") {
  const RawToMmTable t = MakeRawToMmTable(DepthParameters::Nominal());
  for (int mm = 400; mm < 9300; ++mm) {
    const auto depth = static_cast<uint16_t>(mm);
    const uint16_t raw = MmToRaw(t, depth);
    REQUIRE(raw != kRawNoReading);
    const int error = std::abs(static_cast<int>(t[raw]) - mm);
    INFO("mm " << mm << " raw " << raw << " back " << t[raw]);
    REQUIRE(error <= QuantisationErrorMm(t, depth));
  }
  CHECK(QuantisationErrorMm(t, 1000) <= 2);
  CHECK(QuantisationErrorMm(t, 2500) == 10);
  CHECK(QuantisationErrorMm(t, 4000) == 24);
  CHECK(MmToRaw(t, 0) == kRawNoReading);
  CHECK(MmToRaw(t, 9999) == 1052);            // the farthest entry, 9870 mm, within half its step
  CHECK(MmToRaw(t, 20000) == kRawNoReading);  // beyond it by more
  CHECK(MmToRaw(t, 100) == kRawNoReading);    // nearer than raw 0 reaches
}

TEST_CASE("MmToRawLookup answers what MmToRaw and QuantisationErrorMm answer, for every depth") {
  RawToMmTable odd = MakeRawToMmTable(DepthParameters::Nominal());
  odd[600] = 0;  // a table cut short: the functions and the lookup stop at the same entry
  for (const RawToMmTable& t : {MakeRawToMmTable(DepthParameters::Nominal()), odd, RawToMmTable{}}) {
    const MmToRawLookup lookup(t);
    long differences = 0;
    for (int mm = 0; mm <= 65535; ++mm) {
      const auto depth = static_cast<uint16_t>(mm);
      if (lookup.Raw(depth) != MmToRaw(t, depth) || lookup.ErrorMm(depth) != QuantisationErrorMm(t, depth))
        ++differences;
    }
    CHECK(differences == 0);
  }
}

TEST_CASE("every valid raw value survives raw -> mm -> raw as the same depth") {
  const RawToMmTable t = MakeRawToMmTable(DepthParameters::Nominal());
  for (size_t raw = 0; raw < kRawNoReading; ++raw) {
    if (t[raw] == 0) continue;
    REQUIRE(t[MmToRaw(t, t[raw])] == t[raw]);  // equal entries near the camera: any of them
  }
}

TEST_CASE("a device's own parameters change the table and the focal length") {
  DepthParameters p = DepthParameters::Nominal();
  p.const_shift = 205;  // a Kinect whose zero plane sits 20 raw steps further
  const RawToMmTable own = MakeRawToMmTable(p);
  const RawToMmTable nominal = MakeRawToMmTable(DepthParameters::Nominal());
  CHECK(own[820] == nominal[800]);
  p = DepthParameters::Nominal();
  CHECK(FocalLengthPx(p) == Approx(570.342).epsilon(1e-5));
  // The project's Kinect v1 intrinsics (fitted on MSR Action3D) agree within 0.1%.
  CHECK(FocalLengthPx(p) == Approx(Intrinsics::KinectV1(kWidth, kHeight).fx).epsilon(1e-3));
  p.reference_pixel_size_mm = 0.1042;
  CHECK(FocalLengthPx(p) == Approx(575.816).epsilon(1e-5));
}

TEST_CASE("freenect:// URIs name a device by number") {
  CHECK(KinectUri(0) == "freenect://0");
  CHECK(IsKinectUri("freenect://x"));
  CHECK_FALSE(IsKinectUri("depthcap-virtual://synthetic"));
  REQUIRE(ParseKinectUri("freenect://0").ok());
  CHECK(*ParseKinectUri("freenect://12") == 12);
  for (const char* bad : {"freenect://", "freenect://-1", "freenect://+1", "freenect://1x", "freenect://1234",
                          "freenect:/0", "kinect://0"}) {
    INFO(bad);
    const Result<int> r = ParseKinectUri(bad);
    REQUIRE_FALSE(r.ok());
    CHECK(r.status().code() == StatusCode::kInvalidArgument);
    CHECK(r.status().message().find(bad) != std::string::npos);
  }
}

}  // namespace
}  // namespace depthcap::kinect
