#include "app/depthcap/eval/cache.h"

#include <cstring>
#include <utility>

#include "lib/io/file_bytes.h"
#include "platform/fs/atomic_file.h"

namespace depthcap::app {
namespace {

constexpr char kMagic[] = "depthcap-eval-cache";
// Raised whenever what a frame holds would be computed differently (the format, or
// segmentation / descriptor / skeleton code): the key is only the version and the
// sequence names, so an old cache would otherwise pass silently.
// 2: lib/segment's flat-face rule (flat_face_min_fill) changed the MSR masks.
// 3: the side/top projection descriptors (EvalFrame::fd_proj; M 64, K 8 each).
// 4: the projection descriptors with M 128, K 16 each.
// 5: the person's view (EvalFrame::view) for the silhouette weights.
// 6: lib/skeleton's hands in front of the body (forward_hand.h).
// 7: the live skeleton's key after the version (the joint model's or morphological).
// 8: lib/forest's per-joint vote radii and bone-bounded candidates (the same model
//    gives other skeletons: the key, the model's hash, does not see that).
constexpr uint32_t kVersion = 8;

class Writer {
 public:
  template <typename T>
  void Pod(const T& v) {
    const auto* p = reinterpret_cast<const uint8_t*>(&v);
    bytes.insert(bytes.end(), p, p + sizeof(T));
  }
  void Text(const std::string& s) {
    Pod(static_cast<uint32_t>(s.size()));
    bytes.insert(bytes.end(), s.begin(), s.end());
  }
  void Values(const std::vector<uint16_t>& v) {
    Pod(static_cast<uint32_t>(v.size()));
    for (uint16_t x : v) Pod(x);
  }
  std::vector<uint8_t> bytes;
};

class Reader {
 public:
  explicit Reader(const std::vector<uint8_t>& b) : bytes_(b) {}
  template <typename T>
  bool Pod(T* v) {
    if (bytes_.size() - at_ < sizeof(T)) return false;
    std::memcpy(v, bytes_.data() + at_, sizeof(T));
    at_ += sizeof(T);
    return true;
  }
  bool Text(std::string* s) {
    uint32_t n = 0;
    if (!Pod(&n) || bytes_.size() - at_ < n) return false;
    s->assign(reinterpret_cast<const char*>(bytes_.data() + at_), n);
    at_ += n;
    return true;
  }
  bool Values(std::vector<uint16_t>* v) {
    uint32_t n = 0;
    if (!Pod(&n) || (bytes_.size() - at_) / 2 < n) return false;
    v->resize(n);
    for (uint16_t& x : *v) Pod(&x);
    return true;
  }

 private:
  const std::vector<uint8_t>& bytes_;
  size_t at_ = 0;
};

void PutFrame(const EvalFrame& f, Writer* w) {
  w->Values(f.fd_paper);
  w->Values(f.fd_both);
  w->Values(f.fd_proj);
  w->Pod(f.stats);
  w->Pod(f.truth);
  w->Pod(f.live);
  w->Pod(static_cast<uint8_t>(f.has_live));
  const PersonCells c = CellsOf(f.view);
  w->Pod(static_cast<int32_t>(c.origin_u)), w->Pod(static_cast<int32_t>(c.origin_v));
  w->Pod(static_cast<int32_t>(c.width)), w->Pod(static_cast<int32_t>(c.height));
  w->Values(c.depth_mm);
}

bool GetFrame(Reader* r, EvalFrame* f) {
  uint8_t has = 0;
  const bool ok = r->Values(&f->fd_paper) && r->Values(&f->fd_both) && r->Values(&f->fd_proj) && r->Pod(&f->stats) &&
                  r->Pod(&f->truth) && r->Pod(&f->live) && r->Pod(&has);
  f->has_live = has != 0;
  int32_t u = 0, v = 0, width = 0, height = 0;
  std::vector<uint16_t> cells;
  if (!ok || !r->Pod(&u) || !r->Pod(&v) || !r->Pod(&width) || !r->Pod(&height) || !r->Values(&cells)) return false;
  f->view = ViewFromCells(kEvalViewStep, u, v, width, height, std::move(cells));
  return true;
}

}  // namespace

Status SaveEvalCache(const std::string& path, const std::vector<EvalSequence>& seqs, const std::string& live_key) {
  Writer w;
  w.Text(kMagic);
  w.Pod(kVersion);
  w.Text(live_key);
  w.Pod(static_cast<uint32_t>(seqs.size()));
  for (const EvalSequence& s : seqs) {
    w.Text(s.seq.name());
    w.Pod(static_cast<uint64_t>(s.frames_read));
    w.Pod(static_cast<uint32_t>(s.frames.size()));
    for (const EvalFrame& f : s.frames) PutFrame(f, &w);
  }
  return WriteFileAtomically(path, w.bytes);
}

Result<std::vector<EvalSequence>> LoadEvalCache(const std::string& path, const std::vector<MsrSequence>& wanted,
                                                const std::string& live_key) {
  Result<std::vector<uint8_t>> bytes = ReadFileBytes(path);
  if (!bytes.ok()) return Status::NotFound(path + ": no eval cache");
  Reader r(*bytes);
  std::string magic;
  uint32_t version = 0, count = 0;
  if (!r.Text(&magic) || magic != kMagic || !r.Pod(&version) || version != kVersion) {
    return Status::InvalidArgument(path + ": not an eval cache of format " + std::to_string(kVersion));
  }
  std::string key;
  if (!r.Text(&key)) return Status::Corruption(path + ": truncated");
  if (key != live_key)
    return Status::InvalidArgument(path + ": cached with live skeleton " + key + ", not " + live_key);
  if (!r.Pod(&count)) return Status::Corruption(path + ": truncated");
  if (count != wanted.size()) return Status::InvalidArgument(path + ": cached for other sequences");
  std::vector<EvalSequence> out(count);
  for (uint32_t i = 0; i < count; ++i) {
    std::string name;
    uint64_t read = 0;
    uint32_t frames = 0;
    if (!r.Text(&name) || !r.Pod(&read) || !r.Pod(&frames)) return Status::Corruption(path + ": truncated");
    if (name != wanted[i].name()) return Status::InvalidArgument(path + ": cached for other sequences");
    out[i].seq = wanted[i];
    out[i].frames_read = read;
    out[i].frames.resize(frames);
    for (EvalFrame& f : out[i].frames) {
      if (!GetFrame(&r, &f)) return Status::Corruption(path + ": truncated");
    }
  }
  return out;
}

}  // namespace depthcap::app
