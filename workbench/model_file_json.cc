#include "workbench/model_file_json.h"

#include "workbench/result/model_json.h"

namespace sn {

nlohmann::json ModelFileToJson(const ModelFile& file) {
  nlohmann::json out;
  if (file.sample_rate_hz) out["sample_rate_hz"] = *file.sample_rate_hz;
  out["channels"] = nlohmann::json::object();
  for (const ChannelModel& c : file.channels) {
    nlohmann::json ch = NoiseModelToJson(c.model);
    ch["units"] = c.units;
    out["channels"][c.name] = ch;
  }
  return out;
}

}  // namespace sn
