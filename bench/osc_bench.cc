// Encoder::EncodeFrame for one user with all 15 joints and a matched motion, per
// profile (the touchdesigner profile splits into two datagrams).
#include <benchmark/benchmark.h>

#include "lib/osc/messages.h"

namespace depthcap::osc {
namespace {

FrameMessage OneUser() {
  FrameMessage m;
  m.frame_number = 123456;
  m.capture_time_us = 98765432;
  UserFrame u;
  for (size_t j = 0; j < kJointCount; ++j) {
    u.skeleton.joints[j].position = {static_cast<float>(j) * 50 - 350, 900 - static_cast<float>(j) * 60, 2600};
    u.skeleton.joints[j].confidence = 1;
  }
  u.matched = true;
  u.motion_name = "a01_s01_e01";
  u.action = "high arm wave";
  u.progress = 0.4f;
  u.match_cost = 0.3f;
  u.match_confidence = 0.8f;
  m.users.push_back(u);
  return m;
}

void BM_EncodeFrame(benchmark::State& state) {
  TargetFormat f;
  f.profile = static_cast<Profile>(state.range(0));
  f.units = f.profile == Profile::kOsceleton ? Units::kOsceletonNormalised : Units::kMetres;
  Encoder enc(f);
  const FrameMessage m = OneUser();
  size_t bytes = 0;
  for (auto _ : state) {
    const std::vector<Datagram> d = enc.EncodeFrame(m);
    bytes = 0;
    for (const Datagram& x : d) bytes += x.size();
    benchmark::DoNotOptimize(bytes);
  }
  state.SetLabel(ProfileName(f.profile));
  state.counters["bytes"] = static_cast<double>(bytes);
}
BENCHMARK(BM_EncodeFrame)->Arg(0)->Arg(1)->Arg(2);

}  // namespace
}  // namespace depthcap::osc

BENCHMARK_MAIN();
