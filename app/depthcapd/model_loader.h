// ModelLoader: loads a motion database and builds its MatchingModel on a thread of
// its own, so a SIGHUP reload never stalls the frames; the pipeline thread polls for
// the result between frames and swaps it in (or keeps the old model on failure).
// A reload may also bring the re-read configuration and the targets built from it
// (Reloaded). Also the start-up load (Load(), synchronous) and the identity file.
//
// Thread-safety: Begin/Poll from one thread (the pipeline's).
#pragma once

#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

#include <vector>

#include "app/depthcapd/output.h"
#include "app/depthcapd/settings.h"
#include "lib/core/status.h"
#include "lib/pipeline/matching_model.h"

namespace depthcap::daemon {

using ModelResult = Result<std::shared_ptr<const MatchingModel>>;
using ModelLoadFn = std::function<ModelResult()>;

// LoadMotionDatabase (read-only; quick_check, every content hash and the identity
// recomputed, as `depthcap db verify` does: a mismatch is Corruption, so a reload keeps
// the old model) + MatchingModel::Build with `options`. The model's identity is the
// stored one only because it equals the computed one.
ModelLoadFn DatabaseModelLoader(const std::string& path, const ModelOptions& options);

// What a reload brings: the new model, and, when the configuration was read again,
// the new settings and the targets built from them.
struct Reloaded {
  std::shared_ptr<const MatchingModel> model;
  bool has_settings = false;
  ServiceSettings settings;
  std::vector<std::unique_ptr<OutputTarget>> targets;
};
using ReloadResult = Result<Reloaded>;
using ReloadFn = std::function<ReloadResult()>;

// A reload of the database alone, through `load`.
ReloadFn DatabaseOnlyReload(ModelLoadFn load);

// A ReloadFn's failure for a configuration it refused (not a database that failed to
// load): `why` (its file and line) with its code, the message prefixed with
// "configuration refused: ", which IsConfigRefused recognises; the service then logs
// that the configuration was refused and the running one is kept.
Status ConfigRefused(const Status& why);
bool IsConfigRefused(const Status& status);
// The refusal's reason, without the prefix (and without the code for an
// InvalidArgument: "live.toml:1: unknown key ..."); `status` REQUIRES IsConfigRefused.
std::string ConfigRefusedReason(const Status& status);

class ModelLoader {
 public:
  ModelLoader(ModelLoadFn load, ReloadFn reload) : load_(std::move(load)), reload_(std::move(reload)) {}
  ~ModelLoader();  // waits for a load in progress

  ModelResult Load() const { return load_(); }
  // Starts a background load; false (nothing started) when one is still running.
  bool Begin();
  bool busy() const;
  // The finished background reload's result, once; nothing while running or idle.
  std::optional<ReloadResult> Poll();

 private:
  ModelLoadFn load_;
  ReloadFn reload_;
  std::thread thread_;
  mutable std::mutex mutex_;
  bool running_ = false;
  std::optional<ReloadResult> done_;
};

// Writes "<identity>\n" to DIR/database.identity atomically (creating DIR).
Status WriteIdentityFile(const std::string& runtime_dir, const std::string& identity);

}  // namespace depthcap::daemon
