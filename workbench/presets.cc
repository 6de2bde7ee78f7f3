#include "workbench/presets.h"

#include <cmath>

namespace sn {
namespace {

ChannelModel Channel(const std::string& name, const std::string& units) {
  ChannelModel c;
  c.name = name;
  c.units = units;
  return c;
}

ModelFile Table1() {
  ModelFile file;
  file.sample_rate_hz = 100.0;
  constexpr double kSampleVariance = 0.01;                    // (rad/s)^2 per sample at 100 Hz
  const double density = std::sqrt(kSampleVariance / 100.0);  // N = sigma_sample / sqrt(fs)
  const char* axes[] = {"x", "y", "z"};
  const double gm_variance[] = {0.01, 0.015, 0.02};  // (rad/s)^2, Table 1
  for (int i = 0; i < 3; ++i) {
    ChannelModel c = Channel(std::string("gyro/") + axes[i], "rad/s");
    c.model.white = Parameter{density};
    GaussMarkovTerm gm;
    gm.sigma = Parameter{std::sqrt(gm_variance[i])};
    gm.correlation_time_s = Parameter{10000.0};
    c.model.gauss_markov.push_back(gm);
    file.channels.push_back(c);
  }
  return file;
}

ModelFile Mems() {
  ModelFile file;
  file.sample_rate_hz = 100.0;
  const char* axes[] = {"x", "y", "z"};
  for (int i = 0; i < 3; ++i) {
    ChannelModel g = Channel(std::string("gyro/") + axes[i], "rad/s");
    g.model.white = Parameter{1.5e-4 * (1.0 + 0.1 * i)};  // ~0.5 deg/sqrt(h)
    g.model.bias_instability = Parameter{3.0e-5};         // ~6 deg/h
    g.model.random_walk = Parameter{2.0e-6};
    g.model.bias = Parameter{2.0e-3 * (i - 1)};
    file.channels.push_back(g);
  }
  for (int i = 0; i < 3; ++i) {
    ChannelModel a = Channel(std::string("accel/") + axes[i], "m/s^2");
    a.model.white = Parameter{1.0e-3 * (1.0 + 0.1 * i)};  // ~100 ug/sqrt(Hz)
    a.model.bias_instability = Parameter{2.0e-4};
    a.model.random_walk = Parameter{3.0e-5};
    a.model.bias = Parameter{i == 2 ? -9.80665 : 0.05 * (i + 1)};
    file.channels.push_back(a);
  }
  return file;
}

}  // namespace

const char* PresetNames() { return "table1, mems"; }

Expected<ModelFile> PresetModel(const std::string& name) {
  if (name == "table1") return Table1();
  if (name == "mems") return Mems();
  return UsageError("unknown preset '" + name + "'; known: " + PresetNames());
}

}  // namespace sn
