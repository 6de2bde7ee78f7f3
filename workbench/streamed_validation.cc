// The validation pass of a streamed recording (streamed_channels.h).
#include "workbench/stream_feed.h"
#include "workbench/streamed_channels.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstdio>
#include <deque>
#include <functional>
#include <mutex>
#include <new>
#include <semaphore>
#include <string>
#include <system_error>
#include <thread>

#include <fmt/format.h>

#include "analyzers/allan_deviation.h"
#include "analyzers/streaming_allan.h"
#include "analyzers/tau_grid.h"
#include "lib/kalman/bias_filter.h"
#include "lib/kalman/consistency.h"
#include "lib/recording_blocks.h"
#include "workbench/truth.h"
#include "workbench/validation_step.h"

namespace sn {

using namespace stream_detail;

Expected<std::vector<std::optional<ChannelValidation>>> ValidateRecordingStreamed(
    const RecordingInfo& recording, const std::vector<std::optional<NoiseModel>>& models,
    const StreamedAnalysis& analysis, const AnalysisOptions& options, const StreamPlan& plan,
    const ProgressNote& note) {
  const std::vector<ChannelIndex> channels = Channels(recording);
  struct State {
    bool active = false;
    double fs = 0.0;
    long long kept = 0;
    std::optional<ChannelFeed> feed;
    KalmanBiasModel model;
    std::optional<BiasFilter> filter;
    std::optional<OverlappingAllanStream> corrected;
    std::optional<OverlappingAllanStream> innovations;
    std::optional<LaggedSumsStream> lagged;
    long long skip = 0;
    long long seen = 0;
    std::vector<double> corr, nu, bias, var, truth_piece;
    bool with_truth = false;
    double truth_bias = 0.0;
    std::deque<double> truth_pending;
    TruthAccumulator truth;
    std::optional<Error> error;
  };
  std::vector<State> states(channels.size());
  const ChannelValidationOptions vo = StandardValidationOptions(1, false);

  // The simulated truth of each signal, read beside it (uncut records only).
  std::vector<std::optional<RecordingInfo>> truth_info(recording.signals.size());
  std::vector<std::optional<RecordingBlockReader>> truth_reader(recording.signals.size());
  if (options.cuts.empty() && RecordingHasTruth(recording.path)) {
    for (std::size_t si = 0; si < recording.signals.size(); ++si) {
      const SignalInfo& s = recording.signals[si];
      RecordingOptions ro;
      ro.datasets = {"/truth/" + s.name + "_bias"};
      ro.rate_hz = s.sample_rate_hz;
      ro.check_timestamps = false;
      auto info = InspectRecording(recording.path, ro);
      if (!info || info->signals[0].samples != s.samples || info->signals[0].axis_count() != s.axis_count()) continue;
      truth_info[si] = std::move(*info);
      auto reader = RecordingBlockReader::Open(*truth_info[si]);
      if (!reader) return std::unexpected(reader.error());
      truth_reader[si] = std::move(*reader);
    }
  }

  for (std::size_t c = 0; c < channels.size(); ++c) {
    if (!models[c]) continue;
    const SignalInfo& s = *channels[c].signal;
    State& st = states[c];
    st.active = true;
    st.fs = s.sample_rate_hz;
    st.kept = analysis.channels[c].samples;
    KalmanModelOptions mo = vo.model;
    mo.sample_rate_hz = st.fs;
    mo.record_duration_s = static_cast<double>(st.kept) / st.fs;
    auto model = BuildKalmanBiasModel(*models[c], mo);
    if (!model) return std::unexpected(model.error().WithContext(recording.path + ": " + analysis.channels[c].name));
    st.model = *model;
    auto filter = BiasFilter::Create(st.model);
    if (!filter) return std::unexpected(filter.error());
    st.filter.emplace(std::move(*filter));
    st.skip = st.model.diffuse_count();
    st.corrected.emplace(st.kept, OctaveFactors(st.kept, plan.exact_limit, plan.stride), plan.exact_limit, plan.stride,
                         plan.block);
    st.innovations.emplace(st.kept - st.skip, OctaveFactors(st.kept - st.skip, plan.exact_limit, plan.stride),
                           plan.exact_limit, plan.stride, plan.block);
    st.lagged.emplace(VerdictLags(vo.validation.whiteness));
    st.feed.emplace(MergedCuts(options.cuts, st.fs, s.samples), st.kept, plan.head);
    const auto si = static_cast<std::size_t>(channels[c].signal - recording.signals.data());
    st.with_truth = truth_reader[si].has_value();
    if (st.with_truth) {
      auto bias = TruthConstantBias(recording.path, analysis.channels[c].name);
      if (!bias) return std::unexpected(bias.error());
      st.truth_bias = *bias;
    }
  }

  auto fixed = [&](std::size_t c) { return [&, c](std::span<double>) { return analysis.cleaning[c]; }; };
  auto run_piece = [&](State& st) {
    return [&st](std::span<double> piece, long long) {
      if (st.error) return;
      const std::size_t len = piece.size();
      st.corr.resize(len);
      st.nu.resize(len);
      BiasFilterOutputs o;
      o.corrected = st.corr;
      o.normalized_innovation = st.nu;
      if (st.with_truth) {
        st.bias.resize(len);
        st.var.resize(len);
        o.bias = st.bias;
        o.bias_variance = st.var;
      }
      if (auto ok = st.filter->Process(piece, o); !ok) {
        st.error = ok.error();
        return;
      }
      st.corrected->Add(st.corr);
      // The first innovations carry the diffuse prior: left out, as in memory.
      const auto drop =
          static_cast<std::size_t>(std::clamp<long long>(st.skip - st.seen, 0, static_cast<long long>(len)));
      const std::span<const double> nu = std::span<const double>(st.nu).subspan(drop);
      st.innovations->Add(nu);
      st.lagged->Add(nu);
      if (st.with_truth) {
        st.truth_piece.resize(len);
        for (std::size_t k = 0; k < len; ++k) {
          st.truth_piece[k] = st.truth_pending.front() + st.truth_bias;
          st.truth_pending.pop_front();
        }
        if (auto ok = st.truth.Add(st.bias, st.var, st.truth_piece); !ok) st.error = ok.error();
      }
      st.seen += static_cast<long long>(len);
    };
  };
  auto ignore = [](std::span<double>, long long) {};
  // A slot holds each channel's rows, then each channel's truth rows (empty without truth).
  auto reader = RecordingBlockReader::Open(recording);
  if (!reader) return std::unexpected(reader.error());
  const std::size_t n_channels = channels.size();
  std::vector<std::vector<double>> file_rows, truth_rows;
  auto read = [&](long long first, std::vector<std::vector<double>>& rows) -> Status {
    if (auto ok = reader->Read(first, plan.block, file_rows); !ok) return ok;
    rows.resize(2 * n_channels);
    for (std::size_t c = 0; c < n_channels; ++c) rows[c].swap(file_rows[c]);
    std::size_t channel = 0;
    for (std::size_t si = 0; si < recording.signals.size(); ++si) {
      const auto k = static_cast<std::size_t>(recording.signals[si].axis_count());
      if (truth_reader[si]) {
        if (auto ok = truth_reader[si]->Read(first, plan.block, truth_rows); !ok) return ok;
        for (std::size_t a = 0; a < k; ++a) rows[n_channels + channel + a].swap(truth_rows[a]);
      }
      channel += k;
    }
    return {};
  };
  auto status = StreamBlocks(
      LongestSignal(recording), n_channels, plan, note, "stream validate", read,
      [&](std::size_t c, long long block, long long first, std::vector<std::vector<double>>& rows) -> Status {
        State& st = states[c];
        if (!st.active) return {};
        if (st.with_truth) {
          const std::vector<double>& t = rows[n_channels + c];
          st.truth_pending.insert(st.truth_pending.end(), t.begin(), t.end());
        }
        st.feed->Add(rows[c], first, block, fixed(c), ignore, run_piece(st));
        if (st.error) return std::unexpected(*st.error);
        return {};
      });
  if (!status) return std::unexpected(status.error());

  std::vector<std::optional<ChannelValidation>> out(channels.size());
  for (std::size_t c = 0; c < channels.size(); ++c) {
    State& st = states[c];
    if (!st.active) continue;
    const std::string where = recording.path + ": " + analysis.channels[c].name;
    st.feed->Finish(fixed(c), ignore, run_piece(st));
    if (st.error) return std::unexpected(st.error->WithContext(where));
    ChannelValidation v;
    v.samples = st.kept;
    v.final_bias = (st.model.H * st.filter->state())(0);
    v.final_bias_std = std::sqrt(std::max(0.0, (st.model.H * st.filter->covariance() * st.model.H.transpose())(0, 0)));
    auto steady = SolveSteadyState(st.model);
    if (!steady) return std::unexpected(steady.error().WithContext(where));
    std::optional<TruthComparison> truth;
    if (st.with_truth) {
      auto t = st.truth.Finish(st.model.dt_s, steady->time_constant_s, vo.validation.display_confidence);
      if (!t) return std::unexpected(t.error().WithContext(where));
      truth = *t;
    }
    const AllanOptions allan;  // OADEV, octave taus, with EDF and intervals (StandardValidationAllan)
    auto corrected = AllanCurveFromStream(*st.corrected, st.fs, allan);
    if (!corrected) return std::unexpected(corrected.error().WithContext(where + ": ADEV of the corrected signal"));
    auto innovations = AllanCurveFromStream(*st.innovations, st.fs, allan);
    if (!innovations)
      return std::unexpected(innovations.error().WithContext(where + ": ADEV of the normalised innovations"));
    auto judged = JudgeFilterRun(st.model, st.lagged->Finish(), *corrected, *innovations, truth, vo.validation);
    if (!judged) return std::unexpected(judged.error().WithContext(where));
    v.result = *std::move(judged);
    v.corrected_adev = *std::move(corrected);
    v.innovation_adev = *std::move(innovations);
    v.model = st.model;
    out[c] = std::move(v);
  }
  return out;
}

}  // namespace sn
