#include "lib/skeleton/limbs.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include <opencv2/imgproc.hpp>

#include "lib/skeleton/geodesic.h"

namespace depthcap::skeleton_internal {
namespace {

enum class PieceKind { kHead, kArm, kLeg };

struct Piece {
  cv::Mat pixels;  // 255 on the piece
  int area = 0;
  double join_u = 0;  // mean of the pixels touching the torso
  double join_v = 0;
  int bottom = 0;  // lowest row
  PieceKind kind = PieceKind::kArm;
};

Point2 ToPoint(Pixel p) { return Point2{static_cast<float>(p.u), static_cast<float>(p.v)}; }
Pixel ToPixel(Point2 p) { return Pixel{static_cast<int>(std::lround(p.u)), static_cast<int>(std::lround(p.v))}; }

float Distance(Point2 a, Point2 b) { return std::hypot(a.u - b.u, a.v - b.v); }

// Where the piece touches the torso: its pixels within 2.5 px of the torso.
bool MeasureJoin(const cv::Mat& near_torso, Piece* piece) {
  cv::Mat join = piece->pixels & near_torso;
  const cv::Moments m = cv::moments(join, true);
  if (m.m00 <= 0) return false;
  piece->join_u = m.m10 / m.m00;
  piece->join_v = m.m01 / m.m00;
  return true;
}

PieceKind Classify(const Piece& piece, const Torso& torso) {
  const double torso_height = torso.hip_row - torso.shoulder_row;
  if (piece.join_v >= torso.hip_row - 0.25 * torso_height && piece.bottom > torso.hip_row) return PieceKind::kLeg;
  const bool above = piece.join_v <= torso.shoulder_row;
  if (above && std::abs(piece.join_u - torso.neck.u) < 0.3 * torso.mean_width) return PieceKind::kHead;
  return PieceKind::kArm;
}

// The body's pieces outside the torso, each classified; noise pieces (too small,
// or reaching less than `min_reach` pixels from the torso) dropped.
std::vector<Piece> CutPieces(const cv::Mat& body, const Torso& torso, int min_area, double min_reach) {
  cv::Mat dist;
  cv::Mat rest = body & ~torso.grown;
  cv::distanceTransform(~torso.region, dist, cv::DIST_L2, 3);
  const cv::Mat near_torso = dist <= 2.5f;
  const Components parts = LabelComponents(rest);
  std::vector<Piece> pieces;
  for (int i = 1; i <= parts.count(); ++i) {
    Piece piece;
    piece.area = parts.area[static_cast<size_t>(i)];
    if (piece.area < min_area) continue;
    piece.pixels = parts.labels == i;
    double reach = 0;
    cv::minMaxLoc(dist, nullptr, &reach, nullptr, nullptr, piece.pixels);
    if (reach < min_reach) continue;
    piece.bottom = parts.box[static_cast<size_t>(i)].br().y - 1;
    if (!MeasureJoin(near_torso, &piece)) continue;
    piece.kind = Classify(piece, torso);
    pieces.push_back(std::move(piece));
  }
  return pieces;
}

// The largest piece of `kind` whose join lies on the given side of `split_u`.
const Piece* LargestOnSide(const std::vector<Piece>& pieces, PieceKind kind, double split_u, bool left) {
  const Piece* best = nullptr;
  for (const Piece& p : pieces) {
    if (p.kind != kind || (p.join_u < split_u) != left) continue;
    if (!best || p.area > best->area) best = &p;
  }
  return best;
}

// The bend of the path from the tip back to the root: its point farthest from the
// straight root-tip line; the line's midpoint (confidence 0.5) when the path stays
// within `straight_share` of the length.
void PlaceMiddle(const std::vector<Pixel>& path, Point2 root, double straight_share, LimbJoints* limb) {
  const Point2 tip = limb->end;
  const float length = Distance(root, tip);
  float best = 0;
  Point2 bend = tip;
  for (const Pixel& p : path) {
    const Point2 q = ToPoint(p);
    if (length <= 0) break;
    const float cross = (tip.u - root.u) * (q.v - root.v) - (tip.v - root.v) * (q.u - root.u);
    const float off = std::abs(cross) / length;
    if (off > best) {
      best = off;
      bend = q;
    }
  }
  if (length > 0 && best > straight_share * length) {
    limb->middle = bend;
    limb->middle_confidence = 1.0f;
  } else {
    limb->middle = Point2{(root.u + tip.u) / 2.0f, (root.v + tip.v) / 2.0f};
    limb->middle_confidence = 0.5f;
  }
}

// Hand or foot: the piece's point farthest from the root along the body (the
// piece together with the torso); elbow or knee: the bend of that path.
bool TraceLimb(const cv::Mat& piece, const Torso& torso, Point2 root, const SkeletonTuning& tuning, LimbJoints* limb) {
  const cv::Mat walkable = piece | torso.grown;
  const GeodesicField field(walkable, ToPixel(root));
  Pixel tip;
  if (!field.Farthest(piece, &tip)) return false;
  const std::vector<Pixel> path = field.PathFrom(tip);
  limb->end = ToPoint(tip);
  limb->end_confidence = 1.0f;
  PlaceMiddle(path, root, tuning.straight_limb_share, limb);
  return true;
}

LimbJoints Guess(Point2 root, Point2 end) {
  LimbJoints limb;
  limb.end = end;
  limb.middle = Point2{(root.u + end.u) / 2.0f, (root.v + end.v) / 2.0f};
  limb.end_confidence = 0.2f;
  limb.middle_confidence = 0.2f;
  return limb;
}

LimbJoints FindArm(const std::vector<Piece>& pieces, const Torso& torso, bool left, const SkeletonTuning& tuning) {
  const Point2 shoulder = left ? torso.left_shoulder : torso.right_shoulder;
  LimbJoints arm;
  const Piece* piece = LargestOnSide(pieces, PieceKind::kArm, torso.centre.u, left);
  if (piece && TraceLimb(piece->pixels, torso, shoulder, tuning, &arm)) return arm;
  const float side_u = static_cast<float>(left ? torso.hip_span.left : torso.hip_span.right);
  return Guess(shoulder, Point2{side_u, static_cast<float>(torso.hip_row)});
}

// The leg pieces as one image per side; a single piece spanning both sides (legs
// together below the torso) is cut at the hip centre.
cv::Mat LegSide(const std::vector<Piece>& pieces, const Torso& torso, bool left) {
  const Piece* own = LargestOnSide(pieces, PieceKind::kLeg, torso.hip_centre.u, left);
  const Piece* other = LargestOnSide(pieces, PieceKind::kLeg, torso.hip_centre.u, !left);
  if (!own && !other) return cv::Mat();
  if (own && other) return own->pixels;
  cv::Mat side = (own ? own : other)->pixels.clone();
  const int cut = std::clamp(static_cast<int>(torso.hip_centre.u), 0, side.cols);
  if (left) {
    side.colRange(cut, side.cols).setTo(0);
  } else {
    side.colRange(0, cut).setTo(0);
  }
  return side;
}

LimbJoints FindLeg(const std::vector<Piece>& pieces, const Torso& torso, const cv::Mat& body, bool left,
                   const SkeletonTuning& tuning) {
  const Point2 hip = left ? torso.left_hip : torso.right_hip;
  LimbJoints leg;
  const cv::Mat side = LegSide(pieces, torso, left);
  if (!side.empty() && cv::countNonZero(side) > 0 && TraceLimb(side, torso, hip, tuning, &leg)) return leg;
  const cv::Rect box = cv::boundingRect(body);
  return Guess(hip, Point2{hip.u, static_cast<float>(box.y + box.height - 1)});
}

}  // namespace

int MinLimbArea(int body_pixels, const SkeletonTuning& tuning) {
  return std::max(4, static_cast<int>(tuning.min_limb_share * body_pixels));
}

Limbs FindLimbs(const cv::Mat& body, const Torso& torso, int min_area, const SkeletonTuning& tuning) {
  const double min_reach = tuning.min_limb_reach_share * torso.mean_width;
  const std::vector<Piece> pieces = CutPieces(body, torso, min_area, min_reach);
  Limbs limbs;
  limbs.left_arm = FindArm(pieces, torso, true, tuning);
  limbs.right_arm = FindArm(pieces, torso, false, tuning);
  limbs.left_leg = FindLeg(pieces, torso, body, true, tuning);
  limbs.right_leg = FindLeg(pieces, torso, body, false, tuning);
  return limbs;
}

}  // namespace depthcap::skeleton_internal
