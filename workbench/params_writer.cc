#include "workbench/params_writer.h"

#include <yaml-cpp/yaml.h>

#include <cmath>

#include "lib/kalman/bias_model.h"
#include "lib/message_text.h"
#include "lib/noise_terms.h"
#include "workbench/tool_version.h"

namespace sn {
namespace {

void EmitParameter(YAML::Emitter& out, std::string_view key, const Parameter& p) {
  out << YAML::Key << std::string(key) << YAML::Value << p.value;
  if (p.has_stderr()) out << YAML::Key << (std::string(key) + "_stderr") << YAML::Value << p.stderr_;
  if (p.has_crb()) out << YAML::Key << (std::string(key) + "_crb") << YAML::Value << p.crb;
}

void EmitMatrix(YAML::Emitter& out, const Eigen::MatrixXd& m) {
  out << YAML::Flow << YAML::BeginSeq;
  for (Eigen::Index r = 0; r < m.rows(); ++r) {
    out << YAML::Flow << YAML::BeginSeq;
    for (Eigen::Index c = 0; c < m.cols(); ++c) out << m(r, c);
    out << YAML::EndSeq;
  }
  out << YAML::EndSeq;
}

void EmitJson(YAML::Emitter& out, const nlohmann::json& j) {
  if (j.is_object()) {
    out << YAML::BeginMap;
    for (auto it = j.begin(); it != j.end(); ++it) {
      out << YAML::Key << it.key() << YAML::Value;
      EmitJson(out, it.value());
    }
    out << YAML::EndMap;
  } else if (j.is_array()) {
    const bool flat = std::all_of(j.begin(), j.end(), [](const auto& v) { return v.is_primitive(); });
    if (flat) out << YAML::Flow;
    out << YAML::BeginSeq;
    for (const auto& v : j) EmitJson(out, v);
    out << YAML::EndSeq;
  } else if (j.is_boolean()) {
    out << j.get<bool>();
  } else if (j.is_number_integer()) {
    out << j.get<long long>();
  } else if (j.is_number()) {
    out << j.get<double>();
  } else if (j.is_string()) {
    out << j.get<std::string>();
  } else {
    out << YAML::Null;
  }
}

// The noise terms of `m` in the table's order, the Gauss-Markov terms at their
// place in it (the keys ReadModelFile reads).
void EmitTerms(YAML::Emitter& out, const NoiseModel& m) {
  for (std::size_t k = 0; k < kScalarNoiseTerms.size(); ++k) {
    if (k == kScalarTermsBeforeGaussMarkov) {
      if (!m.gauss_markov.empty()) {
        out << YAML::Key << std::string(kGaussMarkovBlockName) << YAML::Value << YAML::BeginSeq;
        for (const GaussMarkovTerm& gm : m.gauss_markov) {
          out << YAML::Flow << YAML::BeginMap;
          EmitParameter(out, "sigma", gm.sigma);
          EmitParameter(out, "tau_c_s", gm.correlation_time_s);
          out << YAML::Key << "identifiable" << YAML::Value << gm.identifiable;
          if (!gm.identifiable)
            out << YAML::Key << "random_walk_equivalent" << YAML::Value << std::sqrt(gm.DrivingPsd());
          out << YAML::EndMap;
        }
        out << YAML::EndSeq;
      }
    }
    const ScalarNoiseTerm& t = kScalarNoiseTerms[k];
    if (const std::optional<Parameter>& p = m.*t.in_model) {
      out << YAML::Key << std::string(t.name) << YAML::Value << YAML::Flow << YAML::BeginMap;
      EmitParameter(out, t.parameter, *p);
      out << YAML::EndMap;
    }
  }
  if (!m.sinusoids.empty()) {
    out << YAML::Key << std::string(kSinusoidBlockName) << YAML::Value << YAML::BeginSeq;
    for (const SinusoidTerm& s : m.sinusoids) {
      out << YAML::Flow << YAML::BeginMap;
      EmitParameter(out, "amplitude", s.amplitude);
      out << YAML::Key << "frequency_hz" << YAML::Value << s.frequency_hz;
      out << YAML::EndMap;
    }
    out << YAML::EndSeq;
  }
}

}  // namespace

Expected<std::string> ParamsToYaml(const ParamsDocument& doc) {
  YAML::Emitter out;
  out.SetDoublePrecision(10);
  out << YAML::BeginMap;
  out << YAML::Key << "tool" << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key << "name" << YAML::Value
      << "sensornoise" << YAML::Key << "version" << YAML::Value << ToolVersion() << YAML::EndMap;
  out << YAML::Key << "recording" << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key << "path" << YAML::Value
      << doc.recording_path;
  // A model that is not from a recording (a preset, one built by hand) may have no rate.
  if (doc.sample_rate_hz > 0.0) out << YAML::Key << "sample_rate_hz" << YAML::Value << doc.sample_rate_hz;
  out << YAML::Key << "samples" << YAML::Value << doc.samples << YAML::EndMap;
  out << YAML::Key << "conventions" << YAML::Value
      << "values in the signal's units and seconds; white.density = N, the ARW/VRW coefficient "
         "(AV = N^2/tau; sqrt of the two-sided PSD; one-sided PSD level 2 N^2); gauss_markov sigma is the "
         "stationary std, tau_c_s the correlation time; random_walk.density = K (AV = K^2 tau/3); the kalman "
         "block is derived from the terms and recomputed when the file is read";
  out << YAML::Key << "channels" << YAML::Value << YAML::BeginMap;
  for (const ParamsChannel& pc : doc.channels) {
    const NoiseModel& m = pc.model.model;
    out << YAML::Key << pc.model.name << YAML::Value << YAML::BeginMap;
    out << YAML::Key << "units" << YAML::Value << pc.model.units;
    out << YAML::Key << "bias" << YAML::Value << YAML::Flow << YAML::BeginMap;
    EmitParameter(out, "value", m.bias);
    out << YAML::EndMap;
    EmitTerms(out, m);
    if (!pc.model.alternatives.empty()) {
      out << YAML::Key << "alternatives" << YAML::Value << YAML::BeginSeq;
      for (const AlternativeModel& a : pc.model.alternatives) {
        out << YAML::BeginMap << YAML::Key << "spec" << YAML::Value << a.spec << YAML::Key << "delta_criterion"
            << YAML::Value << a.delta_criterion;
        EmitTerms(out, a.model);
        out << YAML::EndMap;
      }
      out << YAML::EndSeq;
    }
    for (auto it = pc.extra.begin(); it != pc.extra.end(); ++it) {
      out << YAML::Key << it.key() << YAML::Value;
      EmitJson(out, it.value());
    }
    // The Kalman block needs the record duration: a model without a recording has none.
    if (doc.sample_rate_hz > 0 && doc.samples > 0 && HasMeasurementNoise(m, 1.0 / doc.sample_rate_hz)) {
      KalmanModelOptions ko;
      ko.sample_rate_hz = doc.sample_rate_hz;
      ko.record_duration_s = doc.sample_rate_hz > 0 ? static_cast<double>(doc.samples) / doc.sample_rate_hz : 0.0;
      auto km = BuildKalmanBiasModel(m, ko);
      if (!km) return std::unexpected(km.error().WithContext(Clip(pc.model.name)));
      out << YAML::Key << "kalman" << YAML::Value << YAML::BeginMap;
      out << YAML::Key << "states" << YAML::Value << YAML::Flow << YAML::BeginSeq;
      for (const BiasStateInfo& s : km->states) out << s.label;
      out << YAML::EndSeq;
      out << YAML::Key << "continuous" << YAML::Value << YAML::BeginMap;
      out << YAML::Key << "F" << YAML::Value;
      EmitMatrix(out, km->F);
      out << YAML::Key << "G" << YAML::Value;
      EmitMatrix(out, km->G);
      out << YAML::Key << "Q" << YAML::Value;
      EmitMatrix(out, km->Q);
      out << YAML::Key << "R" << YAML::Value << km->r_continuous << YAML::EndMap;
      out << YAML::Key << "discrete" << YAML::Value << YAML::BeginMap;
      out << YAML::Key << "dt_s" << YAML::Value << km->dt_s;
      out << YAML::Key << "Phi" << YAML::Value;
      EmitMatrix(out, km->Phi);
      out << YAML::Key << "Qd" << YAML::Value;
      EmitMatrix(out, km->Qd);
      out << YAML::Key << "H" << YAML::Value;
      EmitMatrix(out, km->H);
      out << YAML::Key << "R" << YAML::Value << km->r << YAML::EndMap;
      if (auto ss = SolveSteadyState(*km)) {
        out << YAML::Key << "steady_state" << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key << "bias_gain"
            << YAML::Value << ss->bias_gain << YAML::Key << "time_constant_s" << YAML::Value << ss->time_constant_s
            << YAML::Key << "innovation_variance" << YAML::Value << ss->s << YAML::EndMap;
      }
      if (km->flicker) {
        out << YAML::Key << "bias_instability_approximation" << YAML::Value
            << "sum of Gauss-Markov states fitted to the flicker Allan curve over the record's tau range";
      }
      out << YAML::EndMap;
    }
    out << YAML::EndMap;
  }
  out << YAML::EndMap << YAML::EndMap;
  if (!out.good()) return InputError(std::string("params.yaml: ") + out.GetLastError());
  return std::string(out.c_str()) + "\n";
}

}  // namespace sn
