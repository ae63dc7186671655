// Fixed point against the double reference on the same Q8 contour points: what the
// integer DFT, the Q16 rounding of Z(k), the floor sqrt and the UQ1.15 rounding cost.
// The measured maxima are quoted in docs/fixed-point.md.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <filesystem>
#include <vector>

#include "lib/descriptor/descriptor.h"
#include "lib/descriptor/reference.h"
#include "tests/support/shared_data.h"
#include "tests/support/test_shapes.h"

using namespace depthcap;

namespace {

// Contours of generated shapes: person masks at 3 scales, an irregular polygon at
// 12 angles, 20 ellipses of assorted sizes.
std::vector<Contour> GeneratedContours(int sample_count) {
  std::vector<Mask> masks;
  for (int s = 1; s <= 3; ++s) masks.push_back(testing::IntegerPersonMask(320, 360, s, 5, 3));
  for (int a = 0; a < 180; a += 15) {
    masks.push_back(testing::RasterisePolygon(200, 200, testing::IrregularPolygon(), a, 2.0, 100, 100));
  }
  for (int i = 0; i < 20; ++i) {
    Mask m(320, 240);
    testing::FillEllipse(&m, 160 + i, 120 - i, 10 + 7 * i, 100 - 4 * i);
    masks.push_back(m);
  }
  std::vector<Contour> out;
  for (const Mask& m : masks) {
    Result<Contour> c = ExtractContour(m, sample_count);
    REQUIRE(c.ok());
    out.push_back(*c);
  }
  return out;
}

struct Errors {
  double descriptor = 0;   // max |FD_fixed - FD_double|, FD units
  double coefficient = 0;  // max |Z_fixed - Z_double|, pixels
};

void Accumulate(const Contour& c, const DescriptorParams& p, Errors* e) {
  const std::vector<int> k = DescriptorFrequencies(p);
  Result<std::vector<ComplexQ16>> z = FourierCoefficients(c.points, k);
  REQUIRE(z.ok());
  const std::vector<std::complex<double>> zr = reference::FourierCoefficients(c.points, k);
  for (size_t i = 0; i < k.size(); ++i) {
    const std::complex<double> zf(static_cast<double>((*z)[i].re) / 65536.0, static_cast<double>((*z)[i].im) / 65536.0);
    e->coefficient = std::max(e->coefficient, std::abs(zf - zr[i]));
  }
  Result<Descriptor> d = FourierDescriptor(c.points, p);
  REQUIRE(d.ok());
  const std::vector<double> dr = reference::FourierDescriptor(c.points, p);
  for (size_t i = 0; i < dr.size(); ++i) {
    e->descriptor = std::max(e->descriptor, std::fabs(d->values[i] / 32768.0 - dr[i]));
  }
}

}  // namespace

TEST_CASE("Fixed-point descriptor matches the double reference on generated shapes", "[descriptor]") {
  for (const DescriptorParams& p : {DescriptorParams{128, 16, false}, DescriptorParams{128, 16, true},
                                    DescriptorParams{64, 8, false}, DescriptorParams{256, 32, true}}) {
    Errors e;
    for (const Contour& c : GeneratedContours(p.sample_count)) Accumulate(c, p, &e);
    std::printf("fixed vs double, %s: max |dFD| = %.3g (%.2f LSB), max |dZ| = %.3g px\n", DescriptorParamsId(p).c_str(),
                e.descriptor, e.descriptor * 32768, e.coefficient);
    // Z(k) is rounded once to Q16 (error 2^-17 per part) after an exact sum of terms
    // whose twiddles are off by at most 2^-31 each; FD rounds once to 2^-16.
    CHECK(e.coefficient <= 1.5 / 65536);  // measured 0.69 Q16 steps
    CHECK(e.descriptor <= 0.75 / 32768);  // measured 0.51 LSB
  }
}

TEST_CASE("Fixed-point descriptor matches the double reference on real Kinect frames", "[descriptor][data]") {
  const std::string dir = testing::SharedDataOrSkip("kinect-raw-640x480");
  Errors e;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (entry.path().extension() != ".u16") continue;
    Result<Contour> c = ExtractContour(testing::RawFrameMask(entry.path().string()), 128);
    REQUIRE(c.ok());
    Accumulate(*c, {128, 16, false}, &e);
    Accumulate(*c, {128, 16, true}, &e);
  }
  std::printf("fixed vs double, real frames: max |dFD| = %.3g (%.2f LSB), max |dZ| = %.3g px\n", e.descriptor,
              e.descriptor * 32768, e.coefficient);
  CHECK(e.coefficient <= 1.5 / 65536);  // measured 0.69 Q16 steps
  CHECK(e.descriptor <= 0.75 / 32768);  // measured 0.51 LSB
}
