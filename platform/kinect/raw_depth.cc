#include "platform/kinect/raw_depth.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>

namespace depthcap::kinect {
namespace {

constexpr double kParameterCoefficient = 4;  // libfreenect's parameter_coefficient
constexpr double kShiftScale = 10;           // cm -> mm
constexpr double kShiftOffset = 0.375;       // libfreenect's S2D_CONST_OFFSET

double RawToMm(int raw, const DepthParameters& p) {
  const double x = (raw - kParameterCoefficient * p.const_shift) / kParameterCoefficient - kShiftOffset;
  const double m = x * p.reference_pixel_size_mm;
  return kShiftScale * (m * p.reference_distance_mm / (p.dcmos_emitter_dist_cm - m) + p.reference_distance_mm);
}

// Valid entries of the table form one increasing run from raw 0: the first raw at or
// after which the table is 0 again (the far end) is where the run stops.
int ValidEnd(const RawToMmTable& table) {
  int end = 0;
  while (end < kRawNoReading && table[static_cast<size_t>(end)] != 0) ++end;
  return end;
}

// MmToRaw over the table's first `end` entries (ValidEnd).
uint16_t RawWithin(const RawToMmTable& table, int end, uint16_t mm) {
  if (mm == 0 || end == 0) return kRawNoReading;
  const uint16_t* first = table.data();
  const uint16_t* it = std::lower_bound(first, first + end, mm);  // first entry >= mm
  if (it == first + end) {
    // Beyond the farthest entry: only within half a step of it counts as that entry.
    const int last = end - 1;
    const int step = last > 0 ? table[static_cast<size_t>(last)] - table[static_cast<size_t>(last - 1)] : 0;
    return mm - table[static_cast<size_t>(last)] <= step / 2 ? static_cast<uint16_t>(last) : kRawNoReading;
  }
  if (it == first) return *it - mm <= (end > 1 ? (first[1] - first[0]) / 2 : 0) ? 0 : kRawNoReading;
  const uint16_t* below = it - 1;
  return static_cast<uint16_t>((mm - *below <= *it - mm ? below : it) - first);
}

// QuantisationErrorMm over the table's first `end` entries.
uint16_t ErrorWithin(const RawToMmTable& table, int end, uint16_t mm) {
  const uint16_t raw = RawWithin(table, end, mm);
  if (raw == kRawNoReading) return 0;
  const int at = table[raw];
  const int below = raw > 0 ? at - table[raw - 1u] : 0;
  const int above = raw + 1 < end ? table[raw + 1u] - at : below;
  return static_cast<uint16_t>((std::max(below, above) + 1) / 2);
}

}  // namespace

RawToMmTable MakeRawToMmTable(const DepthParameters& p) {
  RawToMmTable table{};
  bool past_far_end = false;
  for (int raw = 0; raw < kRawNoReading; ++raw) {
    const double mm = RawToMm(raw, p);
    const bool valid = !past_far_end && mm >= 1.0 && mm < kMaxDepthMm;
    if (!valid && raw > 0 && table[static_cast<size_t>(raw - 1)] != 0) past_far_end = true;
    table[static_cast<size_t>(raw)] = valid ? static_cast<uint16_t>(mm) : 0;
  }
  table[kRawNoReading] = 0;
  return table;
}

uint16_t MmToRaw(const RawToMmTable& table, uint16_t mm) { return RawWithin(table, ValidEnd(table), mm); }

uint16_t QuantisationErrorMm(const RawToMmTable& table, uint16_t mm) { return ErrorWithin(table, ValidEnd(table), mm); }

MmToRawLookup::MmToRawLookup(const RawToMmTable& table) : raw_(65536), error_mm_(65536) {
  const int end = ValidEnd(table);
  for (size_t mm = 0; mm < raw_.size(); ++mm) {
    raw_[mm] = RawWithin(table, end, static_cast<uint16_t>(mm));
    error_mm_[mm] = ErrorWithin(table, end, static_cast<uint16_t>(mm));
  }
}

double FocalLengthPx(const DepthParameters& p) { return p.reference_distance_mm / (2.0 * p.reference_pixel_size_mm); }

}  // namespace depthcap::kinect
