#pragma once
// Tools > Self-test: a short real job that checks what every later capability relies on — the
// resources folder is there and readable, the data folder takes files (written atomically and
// read back bit for bit), and the image codecs round-trip a 16-bit image exactly.
#include <string>

#include "core/jobs/job.h"

namespace fabricqa::ui {

// Stage labels and the job name are translated at the time of the call.
JobSpec MakeSelfTestJob(const std::string& data_folder);

}  // namespace fabricqa::ui
