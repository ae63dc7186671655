#include "app/depthcap/enroll_items.h"

#include <utility>

#include "lib/enroll/msr_source.h"
#include "platform/term/progress.h"

namespace depthcap::app {

EnrollItem MsrItem(const std::string& depth_path, const std::string& skeleton_path, MotionLabel label) {
  return {[depth_path, skeleton_path] { return OpenMsrSource(depth_path, skeleton_path); }, std::move(label),
          depth_path};
}

EnrollItem MsrItem(const MsrSequence& seq) { return MsrItem(seq.depth_path, seq.skeleton_path, MsrLabel(seq)); }

Status EnrollEach(const std::vector<EnrollItem>& items, const EnrollOptions& options, const std::string& title,
                  const EnrollSink& sink, EnrollStats* total) {
  Progress progress(title, items.size());
  for (size_t i = 0; i < items.size(); ++i) {
    progress.Update(i, items[i].label.name);
    Result<std::unique_ptr<EnrollmentSource>> source = items[i].open();
    if (!source.ok()) return source.status();
    MotionLabel label = items[i].label;
    if (sink.relabel) sink.relabel(i, &label);
    EnrollStats stats;
    Result<Motion> motion = EnrollMotion(**source, label, options, &stats);
    if (!motion.ok()) return motion.status().WithContext(items[i].where);
    DEPTHCAP_RETURN_IF_ERROR(sink.put(std::move(*motion)));
    if (total != nullptr) {
      total->frames_read += stats.frames_read;
      total->room += stats.room;
      total->no_person += stats.no_person;
      total->no_outline += stats.no_outline;
      total->no_truth += stats.no_truth;
    }
  }
  progress.Update(items.size());
  progress.Finish();
  return Status::Ok();
}

}  // namespace depthcap::app
