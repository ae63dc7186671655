#include "app/depthcapd/model_loader.h"

#include <string_view>

#include <filesystem>
#include <vector>

#include "lib/store/load.h"
#include "platform/fs/atomic_file.h"

namespace depthcap::daemon {

ModelLoadFn DatabaseModelLoader(const std::string& path, const ModelOptions& options) {
  return [path, options]() -> ModelResult {
    LoadOptions load;
    load.verify_hashes = true;
    load.verify_identity = true;  // the identity published is the one the content gives
    Result<MotionDatabase> db = LoadMotionDatabase(path, load);
    if (!db.ok()) return db.status();
    return MatchingModel::Build(std::move(*db), options);
  };
}

ReloadFn DatabaseOnlyReload(ModelLoadFn load) {
  return [load]() -> ReloadResult {
    ModelResult m = load();
    if (!m.ok()) return m.status();
    Reloaded r;
    r.model = *m;
    return r;
  };
}

namespace {
constexpr std::string_view kConfigRefused = "configuration refused: ";
}  // namespace

Status ConfigRefused(const Status& why) { return why.WithContext("configuration refused"); }

bool IsConfigRefused(const Status& status) { return !status.ok() && status.message().rfind(kConfigRefused, 0) == 0; }

std::string ConfigRefusedReason(const Status& status) {
  if (status.code() == StatusCode::kInvalidArgument) return status.message().substr(kConfigRefused.size());
  std::string text = status.ToString();  // "<code>: configuration refused: ..."
  if (const size_t at = text.find(kConfigRefused); at != std::string::npos) text.erase(at, kConfigRefused.size());
  return text;
}

ModelLoader::~ModelLoader() {
  if (thread_.joinable()) thread_.join();
}

bool ModelLoader::Begin() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (running_) return false;
  if (thread_.joinable()) thread_.join();  // finished: its result is in done_
  running_ = true;
  done_.reset();
  thread_ = std::thread([this] {
    ReloadResult r = reload_();
    std::lock_guard<std::mutex> done_lock(mutex_);
    done_.emplace(std::move(r));
    running_ = false;
  });
  return true;
}

bool ModelLoader::busy() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return running_;
}

std::optional<ReloadResult> ModelLoader::Poll() {
  std::lock_guard<std::mutex> lock(mutex_);
  std::optional<ReloadResult> out = std::move(done_);
  done_.reset();
  return out;
}

Status WriteIdentityFile(const std::string& runtime_dir, const std::string& identity) {
  std::error_code ec;
  std::filesystem::create_directories(runtime_dir, ec);
  if (ec) return Status::IOError(runtime_dir + ": cannot create: " + ec.message());
  const std::string line = identity + "\n";
  return WriteFileAtomically(runtime_dir + "/database.identity", std::vector<uint8_t>(line.begin(), line.end()));
}

}  // namespace depthcap::daemon
