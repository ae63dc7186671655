#include "app/depthcap/bench_dtw.h"

#include <algorithm>
#include <cstdio>
#include <ctime>
#include <sstream>

#include "lib/io/file_bytes.h"
#include "lib/match/dtw.h"
#include "platform/fs/atomic_file.h"

namespace depthcap::app {
namespace {

struct Timed {
  double seconds = 1e300;  // best run, process CPU time (robust to a shared machine)
  std::vector<uint64_t> distances;
};

template <typename Distance>
Timed TimeUpperTriangle(const std::vector<SequenceView>& views, long repeat, Distance distance) {
  Timed t;
  for (long r = 0; r < repeat; ++r) {
    std::vector<uint64_t> out;
    out.reserve(views.size() * views.size() / 2);
    const std::clock_t start = std::clock();
    for (size_t i = 0; i < views.size(); ++i) {
      for (size_t j = i + 1; j < views.size(); ++j) out.push_back(distance(views[i], views[j]));
    }
    const double s = static_cast<double>(std::clock() - start) / CLOCKS_PER_SEC;
    if (s < t.seconds) t.seconds = s;
    t.distances = std::move(out);
  }
  return t;
}

}  // namespace

Result<DtwSequences> ReadDtwSequences(const std::string& path) {
  Result<std::string> text = ReadFileText(path);
  if (!text.ok()) return text.status();
  std::istringstream in(*text);
  const auto bad = [&](const std::string& what) { return Status::Corruption(path + ": " + what); };
  std::string magic;
  int version = 0;
  long count = 0, dim = 0;
  if (!(in >> magic >> version) || magic != "depthcap-dtw-sequences" || version != 1) {
    return bad("not a 'depthcap-dtw-sequences 1' file");
  }
  if (!(in >> count >> dim) || count < 0 || dim < 1 || dim > 4096) return bad("bad COUNT DIM line");
  DtwSequences s;
  s.dim = static_cast<size_t>(dim);
  for (long k = 0; k < count; ++k) {
    long length = 0;
    if (!(in >> length) || length < 1 || length > 100000) return bad("sequence " + std::to_string(k) + ": bad length");
    std::vector<uint16_t> values(static_cast<size_t>(length) * s.dim);
    for (uint16_t& v : values) {
      long x = 0;
      if (!(in >> x) || x < 0 || x > 65535) return bad("sequence " + std::to_string(k) + ": missing or bad value");
      v = static_cast<uint16_t>(x);
    }
    s.values.push_back(std::move(values));
  }
  std::string rest;
  if (in >> rest) return bad("more data after " + std::to_string(count) + " sequences");
  return s;
}

int RunDtwBench(const std::string& path, const std::string& out_path, long repeat) {
  Result<DtwSequences> seqs = ReadDtwSequences(path);
  if (!seqs.ok()) {
    std::fprintf(stderr, "depthcap bench: %s\n", seqs.status().ToString().c_str());
    return 1;
  }
  std::vector<SequenceView> views;
  uint64_t cells = 0;
  for (const std::vector<uint16_t>& v : seqs->values) views.push_back({v.data(), v.size() / seqs->dim, seqs->dim});
  for (size_t i = 0; i < views.size(); ++i) {
    for (size_t j = i + 1; j < views.size(); ++j) cells += views[i].length * views[j].length;
  }
  DtwWorkspace ws;
  const Timed full =
      TimeUpperTriangle(views, repeat, [](const SequenceView& a, const SequenceView& b) { return FullDtw(a, b); });
  const Timed pruned = TimeUpperTriangle(views, repeat, [&ws](const SequenceView& a, const SequenceView& b) {
    return PrunedDtw(a, b, kNoBand, kDtwInfinity, &ws);
  });
  if (full.distances != pruned.distances) {
    std::fprintf(stderr, "depthcap bench: the pruned DTW disagrees with the oracle (a bug)\n");
    return 1;
  }
  const size_t pairs = full.distances.size();
  const double per_pair = pairs > 0 ? 1e6 / static_cast<double>(pairs) : 0;
  std::printf("dtw: %zu sequences of dim %zu, %zu pairs, %llu cells, best of %ld runs\n", views.size(), seqs->dim,
              pairs, static_cast<unsigned long long>(cells), repeat);
  std::printf("dtw full (oracle, eq. 8): %.6f s total, %.3f us per pair\n", full.seconds, full.seconds * per_pair);
  std::printf("dtw pruned, no band, no bound: %.6f s total, %.3f us per pair\n", pruned.seconds,
              pruned.seconds * per_pair);
  if (!out_path.empty()) {
    std::string text;
    size_t k = 0;
    for (size_t i = 0; i < views.size(); ++i) {
      for (size_t j = i + 1; j < views.size(); ++j) {
        text += std::to_string(i) + " " + std::to_string(j) + " " + std::to_string(full.distances[k++]) + "\n";
      }
    }
    const Status written = WriteFileAtomically(out_path, std::vector<uint8_t>(text.begin(), text.end()));
    if (!written.ok()) {
      std::fprintf(stderr, "depthcap bench: %s\n", written.ToString().c_str());
      return 1;
    }
  }
  return 0;
}

}  // namespace depthcap::app
