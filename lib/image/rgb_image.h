// RgbImage: an 8-bit RGB picture for people to look at (depthcap inspect, eval plots),
// and the few drawing operations those pictures need. Drawing clips at the borders.
#pragma once

#include <cstdint>
#include <vector>

#include "lib/core/depth_frame.h"
#include "lib/core/mask.h"

namespace depthcap {

struct Rgb {
  uint8_t r = 0, g = 0, b = 0;
};

struct RgbImage {
  int width = 0;
  int height = 0;
  std::vector<uint8_t> pixels;  // row-major, 3 bytes (R, G, B) per pixel

  RgbImage() = default;
  RgbImage(int w, int h, Rgb fill = {});
  void Set(int u, int v, Rgb c);  // ignores pixels outside the image
  Rgb Get(int u, int v) const;    // REQUIRES: inside the image
};

// Depth as grey levels: near is bright, far is dark, no reading is dark blue.
// `near_mm`/`far_mm` set the range; 0, 0 takes the frame's own 2nd/98th percentile.
RgbImage DepthToImage(const DepthFrame& frame, uint16_t near_mm = 0, uint16_t far_mm = 0);

// Tints the mask's pixels and draws its outline (pixels set with an unset 4-neighbour).
void OverlayMask(RgbImage* image, const Mask& mask, Rgb tint, Rgb outline);

void DrawLine(RgbImage* image, float u0, float v0, float u1, float v1, Rgb c);
void DrawDisc(RgbImage* image, float u, float v, int radius, Rgb c);

// Nearest-neighbour enlargement by a whole factor (pictures of 320x240 frames are
// easier to read at twice the size).
RgbImage Enlarge(const RgbImage& image, int factor);

}  // namespace depthcap
