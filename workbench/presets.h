// Built-in sensor models for `simulate --preset NAME`.
#pragma once

#include <string>

#include "workbench/params_yaml.h"

namespace sn {

/// "table1": the angular-rate sensor of Table 1 of the seed paper (Vaispacher,
/// Breda, Ceskovic), with its units corrected (docs/theory.md, Conventions): GM
/// stationary variances 0.01, 0.015, 0.02 (rad/s)^2 (sigma = 0.1, 0.1225,
/// 0.1414 rad/s), T = 10 000 s on every axis, wide-band noise of variance
/// 0.01 (rad/s)^2 per 100 Hz sample, i.e. N = 0.01 rad/s/sqrt(Hz).
/// "mems": an illustrative consumer MEMS IMU (gyro + accel) with white noise,
/// bias instability, rate random walk and turn-on bias, for 6-channel work.
Expected<ModelFile> PresetModel(const std::string& name);

/// Names of the presets, for help texts.
const char* PresetNames();

}  // namespace sn
