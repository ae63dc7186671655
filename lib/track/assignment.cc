#include "lib/track/assignment.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>

namespace depthcap {
namespace {

constexpr size_t kSide = kMaxAssignSize + 1;  // 1-based arrays, index 0 is the sentinel
using Square = std::array<std::array<double, kSide>, kSide>;
using Line = std::array<double, kSide>;
using Index = std::array<size_t, kSide>;

bool Pairs(const CostMatrix& m, size_t r, size_t c, double gate) {
  if (r >= m.rows || c >= m.cols) return false;
  const double x = m.at(r, c);
  return std::isfinite(x) && x <= gate;
}

// The square problem: a pair costs its cost minus a bonus larger than any sum of
// pair costs, so one more pair always beats a cheaper matching with fewer; "no pair"
// costs 0. Minimising it gives the most pairs, then the cheapest.
Square PaddedCosts(const CostMatrix& m, size_t n, double gate) {
  const double bonus = (gate + 1.0) * static_cast<double>(n + 1);
  Square a{};
  for (size_t r = 0; r < n; ++r) {
    for (size_t c = 0; c < n; ++c) a[r + 1][c + 1] = Pairs(m, r, c, gate) ? m.at(r, c) - bonus : 0.0;
  }
  return a;
}

// Adds row `row` to the matching (column_row: the row of each column, 0 = none) along
// a shortest augmenting path, keeping the potentials u (rows) and v (columns) feasible.
void AugmentRow(const Square& a, size_t n, size_t row, Line& u, Line& v, Index& column_row) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  Line min_slack;
  min_slack.fill(kInf);
  Index previous{};
  std::array<bool, kSide> used{};
  column_row[0] = row;
  size_t col = 0;
  do {
    used[col] = true;
    const size_t r = column_row[col];
    double delta = kInf;
    size_t next = 0;
    for (size_t c = 1; c <= n; ++c) {
      if (used[c]) continue;
      const double slack = a[r][c] - u[r] - v[c];
      if (slack < min_slack[c]) {
        min_slack[c] = slack;
        previous[c] = col;
      }
      if (min_slack[c] < delta) {
        delta = min_slack[c];
        next = c;
      }
    }
    for (size_t c = 0; c <= n; ++c) {
      if (used[c]) {
        u[column_row[c]] += delta;
        v[c] -= delta;
      } else {
        min_slack[c] -= delta;
      }
    }
    col = next;
  } while (column_row[col] != 0);
  while (col != 0) {  // flip the path back to the root
    const size_t back = previous[col];
    column_row[col] = column_row[back];
    col = back;
  }
}

}  // namespace

Assignment AssignGated(const CostMatrix& m, double gate) {
  assert(m.rows <= kMaxAssignSize && m.cols <= kMaxAssignSize);
  assert(std::isfinite(gate) && gate >= 0);
  Assignment out;
  out.fill(kUnassigned);
  const size_t n = std::max(m.rows, m.cols);
  if (n == 0) return out;
  const Square a = PaddedCosts(m, n, gate);
  Line u{}, v{};
  Index column_row{};
  for (size_t r = 1; r <= n; ++r) AugmentRow(a, n, r, u, v, column_row);
  for (size_t c = 1; c <= n; ++c) {
    const size_t r = column_row[c] - 1;
    if (Pairs(m, r, c - 1, gate)) out[r] = static_cast<int>(c - 1);
  }
  return out;
}

}  // namespace depthcap
