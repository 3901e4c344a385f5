#pragma once
// Findings from any file polyaudit writes or reads: a case file, a JSONL log,
// a JSON report's witnesses (its bugs', or its classes'), or a corpus entry. The input of `minimize`,
// `corpus add` and `show`.
#include <string>
#include <vector>

#include "report/finding_read.h"

namespace polyaudit {

/// Every finding in `path`, in file order (of a JSON report: the witnesses
/// `which` says). A log's partial last line (a killed writer's) is left out
/// and described in *notice. False and *err naming the file, line and field
/// on bad input.
bool read_findings(const std::string& path, std::vector<RecordedFinding>* out, std::string* notice, std::string* err,
                   ReportWitnesses which = ReportWitnesses::bugs);

}  // namespace polyaudit
