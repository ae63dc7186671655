#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <random>

#include "lib/track/assignment.h"

using namespace depthcap;

namespace {

struct Score {
  int pairs = 0;
  double cost = 0;
};

Score ScoreOf(const CostMatrix& m, const Assignment& a, double gate) {
  Score s;
  std::array<bool, kMaxAssignSize> used{};
  for (size_t r = 0; r < m.rows; ++r) {
    if (a[r] == kUnassigned) continue;
    const size_t c = static_cast<size_t>(a[r]);
    REQUIRE(c < m.cols);
    REQUIRE_FALSE(used[c]);  // one-to-one
    used[c] = true;
    REQUIRE(m.at(r, c) <= gate);
    ++s.pairs;
    s.cost += m.at(r, c);
  }
  for (size_t r = m.rows; r < kMaxAssignSize; ++r) REQUIRE(a[r] == kUnassigned);
  return s;
}

// Every partial one-to-one matching of rows [row, rows): the best score (most pairs,
// then least cost).
void BruteForce(const CostMatrix& m, double gate, size_t row, std::array<bool, kMaxAssignSize>& used, Score now,
                Score& best) {
  if (row == m.rows) {
    if (now.pairs > best.pairs || (now.pairs == best.pairs && now.cost < best.cost)) best = now;
    return;
  }
  BruteForce(m, gate, row + 1, used, now, best);
  for (size_t c = 0; c < m.cols; ++c) {
    const double x = m.at(row, c);
    if (used[c] || !std::isfinite(x) || x > gate) continue;
    used[c] = true;
    BruteForce(m, gate, row + 1, used, {now.pairs + 1, now.cost + x}, best);
    used[c] = false;
  }
}

}  // namespace

TEST_CASE("gated assignment equals exhaustive search up to 6x6", "[track]") {
  std::mt19937 rng(20261222);
  std::uniform_real_distribution<double> cost(0.0, 1000.0);
  std::uniform_int_distribution<int> size(0, static_cast<int>(kMaxAssignSize));
  const double gate = 500.0;
  for (int trial = 0; trial < 3000; ++trial) {
    CostMatrix m;
    m.rows = static_cast<size_t>(size(rng));
    m.cols = static_cast<size_t>(size(rng));
    for (size_t r = 0; r < m.rows; ++r) {
      for (size_t c = 0; c < m.cols; ++c) m.at(r, c) = cost(rng);
    }
    if (trial % 7 == 0 && m.rows > 0 && m.cols > 0) m.at(0, 0) = std::numeric_limits<double>::infinity();
    const Score got = ScoreOf(m, AssignGated(m, gate), gate);
    Score best;
    std::array<bool, kMaxAssignSize> used{};
    BruteForce(m, gate, 0, used, {}, best);
    INFO("trial " << trial << ": " << m.rows << "x" << m.cols);
    REQUIRE(got.pairs == best.pairs);
    REQUIRE(got.cost == Approx(best.cost).margin(1e-6));
  }
}

TEST_CASE("gated assignment prefers more pairs over a cheaper single pair", "[track]") {
  CostMatrix m;
  m.rows = m.cols = 2;
  m.at(0, 0) = 10;   // the cheapest pair alone ...
  m.at(0, 1) = 450;  // ... loses to two dearer ones
  m.at(1, 0) = 400;
  m.at(1, 1) = 900;  // beyond the gate
  const Assignment a = AssignGated(m, 500);
  CHECK(a[0] == 1);
  CHECK(a[1] == 0);
}

TEST_CASE("nothing beyond the gate pairs, and empty problems are empty", "[track]") {
  CostMatrix m;
  m.rows = 1;
  m.cols = 3;
  m.at(0, 0) = 501;
  m.at(0, 1) = std::numeric_limits<double>::quiet_NaN();
  m.at(0, 2) = 500;  // at the gate: pairs
  CHECK(AssignGated(m, 500)[0] == 2);
  m.at(0, 2) = 600;
  CHECK(AssignGated(m, 500)[0] == kUnassigned);
  CostMatrix empty;
  CHECK(AssignGated(empty, 500)[0] == kUnassigned);
  empty.rows = 3;  // tracks but no detections
  for (int r : AssignGated(empty, 500)) CHECK(r == kUnassigned);
}
