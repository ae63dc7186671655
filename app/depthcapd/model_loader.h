// ModelLoader: loads a motion database and builds its MatchingModel on a thread of
// its own, so a SIGHUP reload never stalls the frames; the pipeline thread polls for
// the result between frames and swaps it in (or keeps the old model on failure).
// Also the start-up load (Load(), synchronous) and the identity file.
//
// Thread-safety: Begin/Poll from one thread (the pipeline's).
#pragma once

#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

#include "lib/core/status.h"
#include "lib/pipeline/matching_model.h"

namespace depthcap::daemon {

using ModelResult = Result<std::shared_ptr<const MatchingModel>>;
using ModelLoadFn = std::function<ModelResult()>;

// LoadMotionDatabase (read-only, quick_check and content hashes verified) +
// MatchingModel::Build with `options`.
ModelLoadFn DatabaseModelLoader(const std::string& path, const ModelOptions& options);

class ModelLoader {
 public:
  explicit ModelLoader(ModelLoadFn load) : load_(std::move(load)) {}
  ~ModelLoader();  // waits for a load in progress

  ModelResult Load() const { return load_(); }
  // Starts a background load; false (nothing started) when one is still running.
  bool Begin();
  bool busy() const;
  // The finished background load's result, once; nothing while running or idle.
  std::optional<ModelResult> Poll();

 private:
  ModelLoadFn load_;
  std::thread thread_;
  mutable std::mutex mutex_;
  bool running_ = false;
  std::optional<ModelResult> done_;
};

// Writes "<identity>\n" to DIR/database.identity atomically (creating DIR).
Status WriteIdentityFile(const std::string& runtime_dir, const std::string& identity);

}  // namespace depthcap::daemon
