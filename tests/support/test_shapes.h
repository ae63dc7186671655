// Masks for contour and descriptor tests, generated (never loaded): integer shapes
// that are bit-exact on every machine (for golden vectors), and float-rasterised
// rotated/scaled polygons (for invariance tests, which use tolerances).
#pragma once

#include <cmath>
#include <cstdint>
#include <fstream>
#include <string>
#include <utility>
#include <vector>

#include "lib/core/mask.h"

namespace depthcap::testing {

// Sets the pixels with (u-cu)^2 b^2 + (v-cv)^2 a^2 <= a^2 b^2 (integer test).
inline void FillEllipse(Mask* m, int cu, int cv, int a, int b) {
  for (int v = 0; v < m->height; ++v) {
    for (int u = 0; u < m->width; ++u) {
      const int64_t du = u - cu, dv = v - cv;
      if (du * du * b * b + dv * dv * a * a <= int64_t{a} * a * b * b) m->at(u, v) = 1;
    }
  }
}

inline void FillRect(Mask* m, int u0, int v0, int u1, int v1) {  // inclusive corners
  for (int v = v0; v <= v1; ++v)
    for (int u = u0; u <= u1; ++u)
      if (u >= 0 && v >= 0 && u < m->width && v < m->height) m->at(u, v) = 1;
}

// A stick person (head, torso, raised left arm, lowered right arm, legs) from integer
// ellipses and rectangles, scaled by `s` (a whole number) and placed at (ou, ov).
inline Mask IntegerPersonMask(int width, int height, int s = 1, int ou = 0, int ov = 0) {
  Mask m(width, height);
  FillEllipse(&m, ou + 80 * s, ov + 18 * s, 9 * s, 11 * s);           // head
  FillRect(&m, ou + 66 * s, ov + 30 * s, ou + 94 * s, ov + 70 * s);   // torso
  FillRect(&m, ou + 40 * s, ov + 14 * s, ou + 65 * s, ov + 21 * s);   // left upper arm
  FillRect(&m, ou + 40 * s, ov + 14 * s, ou + 47 * s, ov + 35 * s);   // (bent up)
  FillRect(&m, ou + 95 * s, ov + 32 * s, ou + 102 * s, ov + 66 * s);  // right arm
  FillRect(&m, ou + 67 * s, ov + 71 * s, ou + 77 * s, ov + 110 * s);  // left leg
  FillRect(&m, ou + 83 * s, ov + 71 * s, ou + 93 * s, ov + 110 * s);  // right leg
  return m;
}

// The polygon `vertices` (pixels, about the origin) rotated by `degrees`, scaled by
// `scale` and moved to (cu, cv), rasterised by pixel centres (even-odd rule).
inline Mask RasterisePolygon(int width, int height, const std::vector<std::pair<double, double>>& vertices,
                             double degrees, double scale, double cu, double cv) {
  const double a = degrees * 3.14159265358979323846 / 180.0;
  std::vector<std::pair<double, double>> p;
  for (const auto& [x, y] : vertices) {
    p.emplace_back(cu + scale * (x * std::cos(a) - y * std::sin(a)), cv + scale * (x * std::sin(a) + y * std::cos(a)));
  }
  Mask m(width, height);
  for (int v = 0; v < height; ++v) {
    for (int u = 0; u < width; ++u) {
      bool inside = false;
      for (size_t i = 0, j = p.size() - 1; i < p.size(); j = i++) {
        const auto [xi, yi] = p[i];
        const auto [xj, yj] = p[j];
        if ((yi > v) != (yj > v) && u < (xj - xi) * (v - yi) / (yj - yi) + xi) inside = !inside;
      }
      m.at(u, v) = inside ? 1 : 0;
    }
  }
  return m;
}

// An irregular 9-vertex polygon about the origin, radius about 40 pixels.
inline std::vector<std::pair<double, double>> IrregularPolygon() {
  return {{0, -42}, {14, -20}, {38, -24}, {30, 4}, {44, 30}, {10, 26}, {-6, 44}, {-22, 12}, {-40, -8}};
}

// A raw Kinect frame's mask: pixel set where depth != 0. Empty mask if unreadable.
inline Mask RawFrameMask(const std::string& path, int width = 640, int height = 480) {
  std::ifstream in(path, std::ios::binary);
  std::vector<unsigned char> bytes(static_cast<size_t>(width) * static_cast<size_t>(height) * 2);
  in.read(reinterpret_cast<char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
  Mask m(width, height);
  if (static_cast<size_t>(in.gcount()) != bytes.size()) return Mask();
  for (size_t i = 0; i < m.data.size(); ++i) m.data[i] = (bytes[2 * i] | bytes[2 * i + 1]) != 0 ? 1 : 0;
  return m;
}

}  // namespace depthcap::testing
