#include "workbench/validation_json.h"

#include "workbench/result/run_result_json.h"

namespace sn {

nlohmann::json ValidationToJson(const ChannelValidation& v) { return ValidationRecordToJson(ValidationRecordOf(v)); }

}  // namespace sn
