#include "app/depthcap/eval/plots.h"

#include <algorithm>
#include <cstdint>

namespace depthcap::app {

namespace {

Rgb Heat(double x) {
  const double c = std::clamp(x, 0.0, 1.0);
  return {static_cast<uint8_t>(255 * (1 - c)), static_cast<uint8_t>(255 * (1 - c)), 255};
}

}  // namespace

RgbImage ConfusionImage(const std::vector<std::vector<int>>& m) {
  const int cell = 16;
  RgbImage img(21 * cell, 21 * cell, {255, 255, 255});
  for (size_t t = 1; t <= 20; ++t) {
    int row = 0;
    for (int v : m[t]) row += v;
    for (size_t p = 0; p <= 20; ++p) {
      const double share = row > 0 ? static_cast<double>(m[t][p]) / row : 0;
      for (int y = 0; y < cell - 1; ++y)
        for (int x = 0; x < cell - 1; ++x)
          img.Set(static_cast<int>(p) * cell + x, static_cast<int>(t) * cell + y, Heat(share));
    }
  }
  return Enlarge(img, 2);
}

RgbImage CdfImage(const std::vector<const PoseTally*>& tallies) {
  const int w = 500, h = 300;
  RgbImage img(w, h, {255, 255, 255});
  const Rgb colours[] = {{200, 0, 0}, {0, 120, 0}, {0, 0, 200}, {200, 120, 0}, {120, 0, 160}};
  for (int x = 0; x <= 400; x += 50)
    DrawLine(&img, static_cast<float>(x + 50), 0, static_cast<float>(x + 50), h - 20, {220, 220, 220});
  DrawLine(&img, 50 + 150, 0, 50 + 150, h - 20, {120, 120, 120});  // 150 mm
  for (size_t k = 0; k < tallies.size(); ++k) {
    std::vector<float> e = tallies[k]->frame_errors;
    std::sort(e.begin(), e.end());
    for (size_t i = 1; i < e.size(); ++i) {
      const float y0 = static_cast<float>(h - 20) * (1.0f - static_cast<float>(i - 1) / static_cast<float>(e.size()));
      const float y1 = static_cast<float>(h - 20) * (1.0f - static_cast<float>(i) / static_cast<float>(e.size()));
      DrawLine(&img, 50 + std::min(e[i - 1], 450.0f), y0, 50 + std::min(e[i], 450.0f), y1, colours[k % 5]);
    }
  }
  return img;
}

RgbImage JointImage(const std::vector<const PoseTally*>& tallies) {
  const int bar = 8, group = bar * static_cast<int>(tallies.size()) + 6, h = 300;
  RgbImage img(group * static_cast<int>(kJointCount) + 10, h, {255, 255, 255});
  const Rgb colours[] = {{200, 0, 0}, {0, 120, 0}, {0, 0, 200}, {200, 120, 0}, {120, 0, 160}};
  for (int mm = 0; mm <= 300; mm += 50)
    DrawLine(&img, 0, static_cast<float>(h - mm * h / 320), static_cast<float>(img.width),
             static_cast<float>(h - mm * h / 320), {225, 225, 225});
  for (size_t j = 0; j < kJointCount; ++j) {
    for (size_t k = 0; k < tallies.size(); ++k) {
      const long n = tallies[k]->joint_count[j];
      const double e = n ? tallies[k]->joint_sum[j] / static_cast<double>(n) : 0;
      const int top = h - static_cast<int>(std::min(e, 320.0) * h / 320);
      const int x0 = 5 + static_cast<int>(j) * group + static_cast<int>(k) * bar;
      for (int y = top; y < h; ++y)
        for (int x = x0; x < x0 + bar - 1; ++x) img.Set(x, y, colours[k % 5]);
    }
  }
  return img;
}

}  // namespace depthcap::app
