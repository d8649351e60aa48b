#pragma once
// Lets JobSnapshot travel through queued signals and QVariant.
#include <QMetaType>

#include "core/jobs/job.h"

Q_DECLARE_METATYPE(fabricqa::JobSnapshot)
