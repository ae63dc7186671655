#include "app/depthcap/eval/load.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <future>

#include "app/depthcap/eval/cache.h"
#include "lib/descriptor/descriptor.h"
#include "lib/descriptor/projection.h"
#include "lib/match/features.h"
#include "lib/segment/segment.h"
#include "lib/skeleton/live_skeleton.h"
#include "platform/term/progress.h"

namespace depthcap::app {

Status LoadSequence(const MsrSequence& seq, const forest::Forest* joint_model, EvalSequence* out) {
  out->seq = seq;
  Result<DepthSequence> depth = ReadMsrDepth(seq.depth_path);
  if (!depth.ok()) return depth.status();
  Result<std::vector<MsrSkeleton>> truth = ReadMsrSkeletons(seq.skeleton_path);
  if (!truth.ok()) return truth.status();
  const size_t n = std::min(depth->frames.size(), truth->size());
  out->frames_read = n;
  const DescriptorParams paper{128, 16, false}, both{128, 16, true};
  for (size_t i = 0; i < n; ++i) {
    const DepthFrame& frame = depth->frames[i];
    const Result<Segmentation> person = SegmentPerson(frame);
    if (!person.ok()) continue;
    const Result<Descriptor> a = DescribeMask(person->mask, paper), b = DescribeMask(person->mask, both);
    if (!a.ok() || !b.ok()) continue;
    EvalFrame f;
    f.fd_paper = a->values;
    f.fd_both = b->values;
    const Result<Descriptor> proj = DescribeProjections(frame, person->mask, ProjectionParams{}, kProjectionDescriptor);
    if (proj.ok()) f.fd_proj = proj->values;
    f.stats = ToStoredStats(person->stats);
    f.truth = MsrToSkeleton((*truth)[i], frame.intrinsics);
    const Result<Skeleton> live = LiveSkeleton(frame, person->mask, joint_model);
    f.has_live = live.ok();
    if (live.ok()) f.live = *live;
    f.view = ViewPerson(frame, person->mask, kEvalViewStep);
    out->frames.push_back(std::move(f));
  }
  return Status::Ok();
}

namespace {

// Reads and describes every sequence, two at a time, with progress on a terminal.
std::vector<EvalSequence> LoadAll(const std::vector<MsrSequence>& seqs, const forest::Forest* joint_model) {
  std::vector<EvalSequence> out(seqs.size());
  std::atomic<size_t> next{0};
  Progress progress("eval: reading", seqs.size());
  auto worker = [&]() {
    for (size_t i = next++; i < seqs.size(); i = next++) {
      const Status s = LoadSequence(seqs[i], joint_model, &out[i]);
      if (!s.ok()) std::fprintf(stderr, "depthcap eval: %s\n", s.ToString().c_str());
    }
  };
  std::future<void> other = std::async(std::launch::async, worker);
  while (other.wait_for(std::chrono::milliseconds(200)) != std::future_status::ready) {
    progress.Update(std::min(next.load(), seqs.size()), "");
  }
  progress.Finish();
  other.get();
  (void)worker;
  return out;
}

}  // namespace

std::vector<EvalSequence> LoadOrCache(const std::vector<MsrSequence>& seqs, const forest::Forest* joint_model,
                                      const std::string& live_key, const std::string& cache) {
  if (!cache.empty()) {
    Result<std::vector<EvalSequence>> cached = LoadEvalCache(cache, seqs, live_key);
    if (cached.ok()) return std::move(*cached);
    std::fprintf(stderr, "depthcap eval: %s; computing\n", cached.status().ToString().c_str());
  }
  std::vector<EvalSequence> loaded = LoadAll(seqs, joint_model);
  if (!cache.empty()) {
    const Status s = SaveEvalCache(cache, loaded, live_key);
    if (!s.ok()) std::fprintf(stderr, "depthcap eval: %s\n", s.ToString().c_str());
  }
  return loaded;
}

std::vector<EvalSequence> LoadCrossFitted(const std::vector<MsrSequence>& seqs, const LiveModel& model,
                                          const std::map<int, LiveModel>& without, const std::string& cache) {
  std::map<std::string, EvalSequence> by_name;
  auto load = [&](const std::vector<MsrSequence>& group, const LiveModel& m, const std::string& suffix) {
    for (EvalSequence& s : LoadOrCache(group, m.forest, m.key, cache.empty() ? "" : cache + suffix)) {
      by_name[s.seq.name()] = std::move(s);
    }
  };
  std::vector<MsrSequence> others;
  for (const MsrSequence& s : seqs)
    if (!without.count(s.subject)) others.push_back(s);
  load(others, model, ".others");
  for (const auto& [subject, m] : without) {
    std::vector<MsrSequence> mine;
    for (const MsrSequence& s : seqs)
      if (s.subject == subject) mine.push_back(s);
    load(mine, m, ".without-s" + std::to_string(subject));
  }
  std::vector<EvalSequence> out;
  out.reserve(seqs.size());
  for (const MsrSequence& s : seqs) out.push_back(std::move(by_name[s.name()]));
  return out;
}

}  // namespace depthcap::app
