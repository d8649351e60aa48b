#include "ui/settings/job_queue_settings.h"

#include <QtGlobal>

namespace fabricqa::ui {

// The help texts stay English in the OptionSet (that is what --help prints); OptionForm looks
// them up in the "Options" translation context, where QT_TRANSLATE_NOOP makes lupdate put them.
void DescribeJobQueueOptions(JobQueueOptions& options, OptionSet& set) {
  set.Add("analysis_workers", &options.analysis_workers,
          QT_TRANSLATE_NOOP("Options", "worker threads for analysis jobs (default: cores - 1)"), 1, 256);
  set.Add("camera_workers", &options.camera_workers,
          QT_TRANSLATE_NOOP("Options", "worker threads reserved for camera jobs (one per camera)"), 1, 16);
  set.Add("history_limit", &options.history_limit,
          QT_TRANSLATE_NOOP("Options", "finished jobs kept in the history"), 1, 100000);
  set.Add("progress_interval_ms", &options.progress_interval_ms,
          QT_TRANSLATE_NOOP("Options", "shortest interval between progress updates of one job, in ms"), 0, 10000);
}

}  // namespace fabricqa::ui
