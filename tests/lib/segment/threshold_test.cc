// Eq. (1) on constructed histograms, against a direct per-sample implementation.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>
#include <vector>

#include "lib/segment/threshold.h"

namespace depthcap {
namespace {

// Adds a triangular bump of `peak` samples at `centre`, `half_width` mm wide.
void AddBump(std::vector<uint32_t>& h, int centre, int half_width, uint32_t peak) {
  for (int d = -half_width; d <= half_width; ++d) {
    const size_t i = static_cast<size_t>(centre + d);
    if (i >= h.size()) h.resize(i + 1, 0);
    h[i] += peak - peak * static_cast<uint32_t>(std::abs(d)) / static_cast<uint32_t>(half_width + 1);
  }
}

// The textbook isodata loop over individual samples (the oracle).
double ReferenceIsodata(const std::vector<uint32_t>& h) {
  std::vector<double> s;
  for (size_t i = 1; i < h.size(); ++i)
    for (uint32_t k = 0; k < h[i]; ++k) s.push_back(static_cast<double>(i));
  double lo = 1e9, hi = -1e9;
  for (double x : s) lo = std::min(lo, x), hi = std::max(hi, x);
  double t = (lo + hi) / 2;
  for (int it = 0; it < 64; ++it) {
    double s1 = 0, s2 = 0, n1 = 0, n2 = 0;
    for (double x : s) (x <= std::floor(t) ? (s1 += x, n1 += 1) : (s2 += x, n2 += 1));
    const double next = (s1 / n1 + s2 / n2) / 2;
    const bool done = std::fabs(next - t) <= 0.5;
    t = next;
    if (done) break;
  }
  return t;
}

TEST_CASE("IterativeThreshold of an empty histogram is 0", "[segment][threshold]") {
  CHECK(IterativeThreshold({}) == 0);
  CHECK(IterativeThreshold(std::vector<uint32_t>(5000, 0)) == 0);
  std::vector<uint32_t> only_zero(10, 0);
  only_zero[0] = 1000;  // bin 0 = no reading, ignored
  CHECK(IterativeThreshold(only_zero) == 0);
}

TEST_CASE("IterativeThreshold of a single value is that value", "[segment][threshold]") {
  std::vector<uint32_t> h(3001, 0);
  h[1500] = 77;
  CHECK(IterativeThreshold(h) == 1500);
  h[0] = 5000;
  CHECK(IterativeThreshold(h) == 1500);
}

TEST_CASE("IterativeThreshold splits a bimodal histogram in its valley", "[segment][threshold]") {
  std::vector<uint32_t> h;
  AddBump(h, 2500, 150, 40);   // a person
  AddBump(h, 4000, 100, 200);  // a wall
  const uint16_t t = IterativeThreshold(h);
  CHECK(t > 2650);
  CHECK(t < 3900);
  const DepthSplit s = AnalyzeSplit(h, t, 25);
  CHECK(s.near_mean_mm == Approx(2500).margin(1));
  CHECK(s.far_mean_mm == Approx(4000).margin(1));
  CHECK(s.valley_ratio == Approx(0.0).margin(1e-9));
}

TEST_CASE("IterativeThreshold cuts a unimodal histogram through its body", "[segment][threshold]") {
  std::vector<uint32_t> h;
  AddBump(h, 2800, 250, 100);
  const uint16_t t = IterativeThreshold(h);
  CHECK(std::abs(static_cast<int>(t) - 2800) < 30);
  const DepthSplit s = AnalyzeSplit(h, t, 25);
  CHECK(s.far_mean_mm - s.near_mean_mm < 300);  // no person/background separation
  CHECK(s.valley_ratio > 0.8);                  // and no valley at T
}

TEST_CASE("IterativeThreshold matches the per-sample isodata loop", "[segment][threshold]") {
  uint32_t state = 12345;
  auto next = [&] {
    state = state * 1664525u + 1013904223u;
    return state >> 8;
  };
  for (int trial = 0; trial < 40; ++trial) {
    std::vector<uint32_t> h;
    const int bumps = 1 + static_cast<int>(next() % 3);
    for (int b = 0; b < bumps; ++b)
      AddBump(h, 600 + static_cast<int>(next() % 4000), 5 + static_cast<int>(next() % 200), 1 + next() % 30);
    const double reference = ReferenceIsodata(h);
    INFO("trial " << trial << " reference " << reference);
    CHECK(std::abs(static_cast<double>(IterativeThreshold(h)) - std::floor(reference)) <= 1.0);
  }
}

}  // namespace
}  // namespace depthcap
