#include "lib/image/rgb_image.h"

#include <algorithm>
#include <cmath>

namespace depthcap {

RgbImage::RgbImage(int w, int h, Rgb fill)
    : width(w), height(h), pixels(static_cast<size_t>(w) * static_cast<size_t>(h) * 3) {
  for (size_t i = 0; i < pixels.size(); i += 3) {
    pixels[i] = fill.r;
    pixels[i + 1] = fill.g;
    pixels[i + 2] = fill.b;
  }
}

void RgbImage::Set(int u, int v, Rgb c) {
  if (u < 0 || v < 0 || u >= width || v >= height) return;
  const size_t i = (static_cast<size_t>(v) * static_cast<size_t>(width) + static_cast<size_t>(u)) * 3;
  pixels[i] = c.r;
  pixels[i + 1] = c.g;
  pixels[i + 2] = c.b;
}

Rgb RgbImage::Get(int u, int v) const {
  const size_t i = (static_cast<size_t>(v) * static_cast<size_t>(width) + static_cast<size_t>(u)) * 3;
  return Rgb{pixels[i], pixels[i + 1], pixels[i + 2]};
}

RgbImage DepthToImage(const DepthFrame& frame, uint16_t near_mm, uint16_t far_mm) {
  if (near_mm == 0 && far_mm == 0) {
    std::vector<uint16_t> valid;
    for (uint16_t d : frame.depth_mm)
      if (d) valid.push_back(d);
    if (!valid.empty()) {
      std::sort(valid.begin(), valid.end());
      near_mm = valid[valid.size() * 2 / 100];
      far_mm = valid[valid.size() * 98 / 100];
    }
  }
  const double span = std::max(1.0, static_cast<double>(far_mm) - near_mm);
  RgbImage out(frame.width, frame.height);
  for (int v = 0; v < frame.height; ++v) {
    for (int u = 0; u < frame.width; ++u) {
      const uint16_t d = frame.at(u, v);
      if (d == 0) {
        out.Set(u, v, Rgb{10, 10, 40});
        continue;
      }
      const double t = std::clamp((static_cast<double>(far_mm) - d) / span, 0.0, 1.0);
      const auto g = static_cast<uint8_t>(40 + 200 * t);
      out.Set(u, v, Rgb{g, g, g});
    }
  }
  return out;
}

void OverlayMask(RgbImage* image, const Mask& mask, Rgb tint, Rgb outline) {
  for (int v = 0; v < mask.height; ++v) {
    for (int u = 0; u < mask.width; ++u) {
      if (!mask.at(u, v)) continue;
      const bool edge = u == 0 || v == 0 || u == mask.width - 1 || v == mask.height - 1 || !mask.at(u - 1, v) ||
                        !mask.at(u + 1, v) || !mask.at(u, v - 1) || !mask.at(u, v + 1);
      if (edge) {
        image->Set(u, v, outline);
      } else {
        const Rgb p = image->Get(u, v);
        image->Set(u, v,
                   Rgb{static_cast<uint8_t>((p.r + tint.r) / 2), static_cast<uint8_t>((p.g + tint.g) / 2),
                       static_cast<uint8_t>((p.b + tint.b) / 2)});
      }
    }
  }
}

void DrawLine(RgbImage* image, float u0, float v0, float u1, float v1, Rgb c) {
  const float du = u1 - u0, dv = v1 - v0;
  const int steps = std::max(1, static_cast<int>(std::ceil(std::max(std::fabs(du), std::fabs(dv)))));
  if (steps > 100000) return;  // a wild coordinate: nothing sensible to draw
  for (int i = 0; i <= steps; ++i) {
    const float t = static_cast<float>(i) / static_cast<float>(steps);
    image->Set(static_cast<int>(std::lround(u0 + t * du)), static_cast<int>(std::lround(v0 + t * dv)), c);
  }
}

void DrawDisc(RgbImage* image, float u, float v, int radius, Rgb c) {
  if (!std::isfinite(u) || !std::isfinite(v)) return;
  const int cu = static_cast<int>(std::lround(u)), cv = static_cast<int>(std::lround(v));
  for (int y = -radius; y <= radius; ++y) {
    for (int x = -radius; x <= radius; ++x) {
      if (x * x + y * y <= radius * radius) image->Set(cu + x, cv + y, c);
    }
  }
}

RgbImage Enlarge(const RgbImage& image, int factor) {
  RgbImage out(image.width * factor, image.height * factor);
  for (int v = 0; v < out.height; ++v) {
    for (int u = 0; u < out.width; ++u) out.Set(u, v, image.Get(u / factor, v / factor));
  }
  return out;
}

}  // namespace depthcap
