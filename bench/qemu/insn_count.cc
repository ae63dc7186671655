// A QEMU TCG plugin that counts the guest instructions a program retires, in all and
// per function: the arm64 counterpart of callgrind's instruction count, used by
// `tools/frame-cost --arm64` (docs/daemon.md, "On arm64").
//
//   qemu-aarch64 -L / -plugin build-arm64/bench/qemu/libdepthcap_qemu_insn_count.so,out=FILE PROGRAM ...
//
// At exit FILE holds "total N" and then one "N SYMBOL" line per function of the
// program's own binary (exclusive counts: a function's own instructions, not its
// callees'). qemu names no symbol outside the binary, so code there (libc, OpenCV,
// OpenNI2 and its drivers) is counted per file that maps it, "N @PATH" (the host's
// /proc/self/maps, where qemu-user maps the guest's files; "N ?" where no file
// does). Each translated block is counted
// as a whole each time it runs, under the function of its first instruction; a block
// left early by a signal counts whole, which is rare and adds a few instructions.
// Counts are atomic, so every guest thread is counted.
//
// The plugin is built for the host (x86-64) by the arm64 cross build
// (bench/qemu/CMakeLists.txt) and loaded by the dynamically linked
// qemu-aarch64 of Debian's qemu-user, which takes plugins (QEMU 7.2: plugin API
// version 1; qemu-aarch64-static cannot load one). The few API declarations it uses
// are written out here, as QEMU 7.2 documents them, since Debian ships no header.
#include <algorithm>
#include <atomic>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <deque>
#include <fstream>
#include <iterator>
#include <map>
#include <mutex>
#include <sstream>
#include <string>
#include <vector>

extern "C" {

using qemu_plugin_id_t = std::uint64_t;
struct qemu_plugin_tb;
struct qemu_plugin_insn;
struct qemu_info_t;
enum qemu_plugin_cb_flags { QEMU_PLUGIN_CB_NO_REGS, QEMU_PLUGIN_CB_R_REGS, QEMU_PLUGIN_CB_RW_REGS };
using qemu_plugin_vcpu_tb_trans_cb_t = void (*)(qemu_plugin_id_t, qemu_plugin_tb*);
using qemu_plugin_vcpu_udata_cb_t = void (*)(unsigned int vcpu_index, void* userdata);
using qemu_plugin_udata_cb_t = void (*)(qemu_plugin_id_t, void* userdata);

void qemu_plugin_register_vcpu_tb_trans_cb(qemu_plugin_id_t id, qemu_plugin_vcpu_tb_trans_cb_t cb);
void qemu_plugin_register_vcpu_tb_exec_cb(qemu_plugin_tb* tb, qemu_plugin_vcpu_udata_cb_t cb,
                                          qemu_plugin_cb_flags flags, void* userdata);
void qemu_plugin_register_atexit_cb(qemu_plugin_id_t id, qemu_plugin_udata_cb_t cb, void* userdata);
std::size_t qemu_plugin_tb_n_insns(const qemu_plugin_tb* tb);
qemu_plugin_insn* qemu_plugin_tb_get_insn(const qemu_plugin_tb* tb, std::size_t index);
const char* qemu_plugin_insn_symbol(const qemu_plugin_insn* insn);
void* qemu_plugin_insn_haddr(const qemu_plugin_insn* insn);
void qemu_plugin_outs(const char* text);

__attribute__((visibility("default"))) extern const int qemu_plugin_version;
__attribute__((visibility("default"))) int qemu_plugin_install(qemu_plugin_id_t id, const qemu_info_t* info, int argc,
                                                               char** argv);
}

namespace {

// One translated block: its instruction count and its function's counter.
struct Block {
  std::uint64_t instructions;
  std::atomic<std::uint64_t>* counter;
};

struct Counts {
  std::mutex mutex;  // guards the maps and deques below (translation may run on any thread)
  std::map<std::string, std::atomic<std::uint64_t>*> by_symbol;
  std::deque<std::atomic<std::uint64_t>> counters;  // stable addresses
  std::deque<Block> blocks;                         // stable addresses, kept to the end
  std::string out_path;
};

Counts& State() {
  static Counts counts;
  return counts;
}

// A file's mapping in this (the host's) process: [begin, end).
struct Mapping {
  std::uintptr_t begin = 0, end = 0;
  std::string path;
};

// The file mappings of /proc/self/maps, by address.
std::vector<Mapping> ReadMappings() {
  std::vector<Mapping> maps;
  std::ifstream in("/proc/self/maps");
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream fields(line);
    std::string range, perms, offset, device, inode, path;
    fields >> range >> perms >> offset >> device >> inode;
    std::getline(fields >> std::ws, path);
    const std::size_t dash = range.find('-');
    if (path.empty() || path[0] != '/' || dash == std::string::npos) continue;
    maps.push_back(
        {std::stoull(range.substr(0, dash), nullptr, 16), std::stoull(range.substr(dash + 1), nullptr, 16), path});
  }
  std::sort(maps.begin(), maps.end(), [](const Mapping& a, const Mapping& b) { return a.begin < b.begin; });
  return maps;
}

// "@PATH" of the file mapped at host address `at`, else "?"; the maps are read again
// when `at` is in none (a library loaded since). Called under Counts::mutex.
std::string FileAt(std::uintptr_t at) {
  static std::vector<Mapping> maps;
  for (int attempt = 0; attempt < 2; ++attempt) {
    auto it =
        std::upper_bound(maps.begin(), maps.end(), at, [](std::uintptr_t a, const Mapping& m) { return a < m.begin; });
    if (it != maps.begin() && at < std::prev(it)->end) return "@" + std::prev(it)->path;
    if (attempt == 0) maps = ReadMappings();
  }
  return "?";
}

void OnBlockRun(unsigned int /*vcpu_index*/, void* userdata) {
  const Block* block = static_cast<const Block*>(userdata);
  block->counter->fetch_add(block->instructions, std::memory_order_relaxed);
}

void OnTranslate(qemu_plugin_id_t /*id*/, qemu_plugin_tb* tb) {
  const std::size_t n = qemu_plugin_tb_n_insns(tb);
  if (n == 0) return;
  const qemu_plugin_insn* first = qemu_plugin_tb_get_insn(tb, 0);
  const char* symbol = qemu_plugin_insn_symbol(first);
  Counts& counts = State();
  Block* block;
  {
    std::lock_guard<std::mutex> lock(counts.mutex);
    const std::string name = symbol != nullptr && symbol[0] != '\0'
                                 ? std::string(symbol)
                                 : FileAt(reinterpret_cast<std::uintptr_t>(qemu_plugin_insn_haddr(first)));
    auto [it, added] = counts.by_symbol.try_emplace(name, nullptr);
    if (added) it->second = &counts.counters.emplace_back(0);
    block = &counts.blocks.emplace_back(Block{n, it->second});
  }
  qemu_plugin_register_vcpu_tb_exec_cb(tb, OnBlockRun, QEMU_PLUGIN_CB_NO_REGS, block);
}

void OnExit(qemu_plugin_id_t /*id*/, void* /*userdata*/) {
  Counts& counts = State();
  std::lock_guard<std::mutex> lock(counts.mutex);
  std::FILE* out = std::fopen(counts.out_path.c_str(), "w");
  if (out == nullptr) {
    qemu_plugin_outs(("qemu_insn_count: cannot write " + counts.out_path + "\n").c_str());
    return;
  }
  unsigned long long total = 0;  // every block counts under exactly one name
  for (const auto& entry : counts.by_symbol) total += entry.second->load();
  std::fprintf(out, "total %llu\n", total);
  for (const auto& [name, counter] : counts.by_symbol) {
    std::fprintf(out, "%llu %s\n", static_cast<unsigned long long>(counter->load()), name.c_str());
  }
  std::fclose(out);
}

}  // namespace

extern "C" {

const int qemu_plugin_version = 1;

int qemu_plugin_install(qemu_plugin_id_t id, const qemu_info_t* /*info*/, int argc, char** argv) {
  for (int i = 0; i < argc; ++i) {
    if (std::strncmp(argv[i], "out=", 4) == 0) State().out_path = argv[i] + 4;
  }
  if (State().out_path.empty()) {
    qemu_plugin_outs("qemu_insn_count: needs out=FILE (-plugin LIBRARY,out=FILE)\n");
    return 1;
  }
  qemu_plugin_register_vcpu_tb_trans_cb(id, OnTranslate);
  qemu_plugin_register_atexit_cb(id, OnExit, nullptr);
  return 0;
}
}
