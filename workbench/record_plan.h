// `sensornoise plan`: how long to record, or how precise a record of a given
// length will be, from a noise model (a fitted params.yaml, or datasheet
// figures). Each answer is the Cramér-Rao bound of the parameter for one
// contiguous record at the model's rate (fitters/cramer_rao.h): no estimator
// does better, ours reaches it where docs/theory.md, "Precision and record
// length" says so. Commands and flags: docs/commands.md, "How long to record".
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "lib/error.h"
#include "workbench/params_yaml.h"

namespace sn {

/// One "--precision" item: a parameter symbol (N, B, K, R, Q, sigma1, T1, A1;
/// T and sigma name the first Gauss-Markov term; * every parameter) and the
/// relative 1-sigma precision wanted.
struct PrecisionTarget {
  std::string symbol;
  double relative = 0.0;
};

/// "K=10%,T=30%" (a percentage, or a fraction "K=0.1"). Usage error otherwise.
Expected<std::vector<PrecisionTarget>> ParsePrecisionTargets(const std::string& text);

/// Datasheet figures, each a number with a spec-file unit ("0.3deg/sqrt(h)").
struct DatasheetFigures {
  std::optional<std::string> white;             ///< --arw / --vrw / --noise-density: N
  std::optional<std::string> bias_instability;  ///< --bias-instability: B
  std::optional<std::string> random_walk;       ///< --rrw: K
};

/// The datasheet's model in SI units (rad/s or m/s^2), one channel "datasheet".
/// Usage error when no figure is given, a unit is not one of its figure's, or
/// the figures mix a gyroscope's and an accelerometer's units.
Expected<ChannelModel> DatasheetChannel(const DatasheetFigures& figures);

struct PlanOptions {
  std::optional<double> duration_s;      ///< --duration: the precision each parameter reaches
  std::vector<PrecisionTarget> targets;  ///< --precision: the length each named parameter needs
  [[nodiscard]] Status Validate() const;
};

struct PlanRow {
  std::string name;    ///< "random_walk.density"
  std::string symbol;  ///< "K"
  double value = 0.0;  ///< the model's value [channel units]
  /// At duration_s: the bound [channel units], relative to the value, and
  /// whether that is "determined" (<= 30 %); NaN / false without a duration.
  double crb = 0.0, relative = 0.0;
  bool determined = false;
  double target = 0.0;    ///< the relative precision aimed at (NaN: none asked for this parameter)
  double length_s = 0.0;  ///< one record's length that reaches it (NaN: out of reach, or no target)
};

struct ChannelPlan {
  std::string channel;
  std::string units;
  double sample_rate_hz = 0.0;
  std::optional<double> duration_s;
  std::vector<PlanRow> rows;  ///< the model's parameters in the layout order
};

/// The plan of one channel's model at `sample_rate_hz`. Without targets, every
/// parameter aims at 10 %. Usage error for a target symbol the model lacks.
Expected<ChannelPlan> PlanChannel(const ChannelModel& channel, double sample_rate_hz, const PlanOptions& options);

/// What `plan` is asked: a model file (its channels, its rate) or datasheet
/// figures (with a rate), and the options.
struct PlanRequest {
  std::optional<ModelFile> model;  ///< a params.yaml; exclusive with figures
  std::string model_source;        ///< its path, for messages
  DatasheetFigures figures;
  std::optional<double> rate_hz;  ///< overrides the model file's rate; required with figures
  PlanOptions options;
};

/// The plan of every channel with a noise term. Usage error for a request
/// with both or neither a model and figures, or without a rate.
Expected<std::vector<ChannelPlan>> Plan(const PlanRequest& request);

nlohmann::json PlanToJson(const std::vector<ChannelPlan>& plans);
std::string PlanToText(const std::vector<ChannelPlan>& plans);

}  // namespace sn
