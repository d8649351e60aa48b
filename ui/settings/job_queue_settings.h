#pragma once
// The job queue's tunables as an OptionSet (group "jobs"), for the Settings dialog and for
// building the queue at start-up. core/jobs' JobQueueOptions predates Describe(); this lists its
// fields once, here, until that struct grows its own Describe().
#include "core/common/option_set.h"
#include "core/jobs/job_queue.h"

namespace fabricqa::ui {

void DescribeJobQueueOptions(JobQueueOptions& options, OptionSet& set);

}  // namespace fabricqa::ui
