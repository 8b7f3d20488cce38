// What the claims audit reads of each finished run of a report's cases.
#pragma once

#include <vector>

#include "report/ReportInput.h"
#include "study/Claims.h"

namespace spacearm::report {

// One AuditedRun per run that finished with metrics, in case and controller order: the kind of
// its case from the scenario (not from its name), the sliding-mode constants, the end S.
std::vector<study::AuditedRun> auditedRuns(const std::vector<ReportCase>& cases);

}  // namespace spacearm::report
