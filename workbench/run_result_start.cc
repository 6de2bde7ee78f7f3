#include "workbench/run_result_start.h"

#include "workbench/result/run_result_json.h"
#include "workbench/tool_version.h"

namespace sn {

RunResult NewRunResult(const RecordingInfo& recording) {
  RunResult r;
  r.tool.version = ToolVersion();
  r.recording = RecordingRecordOf(recording);
  return r;
}

nlohmann::json ResultsSkeleton(const RecordingInfo& recording) { return RunResultToJson(NewRunResult(recording)); }

}  // namespace sn
