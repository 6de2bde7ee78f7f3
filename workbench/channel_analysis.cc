#include "workbench/channel_analysis.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <numeric>

#include "analyzers/allan_kernels.h"
#include "workbench/channel_runner.h"
#include "workbench/progress_note.h"
#include "workbench/streamed_channels.h"

namespace sn {
namespace {

std::string Num(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.3g", v);
  return buf;
}

}  // namespace

void ScreenChannel(std::span<double> samples, double fs, RobustMode mode, ChannelAnalysis& out, int threads) {
  constexpr std::size_t kResolutionSamples = std::size_t{1} << 20;
  out.resolution = EstimateResolution(samples.first(std::min(samples.size(), kResolutionSamples)));
  out.outliers = ScanOutliers(samples, out.resolution.quantized ? out.resolution.lsb : 0.0, threads);
  out.warmup = TestWarmupDrift(samples, fs);
  const OutlierScan& o = out.outliers;
  const bool robust = mode == RobustMode::kOn || (mode == RobustMode::kAuto && o.far_above_gaussian());
  if (robust && o.count > 0) out.outliers_replaced = CleanOutliers(samples, o, 1, threads);
  AddScreeningNotes(out, fs, mode, robust);
}

void AddScreeningNotes(ChannelAnalysis& out, double fs, RobustMode mode, bool robust) {
  const OutlierScan& o = out.outliers;
  if (o.count > 0)
    out.notes.push_back(std::to_string(o.count) + " outliers (" + Num(100.0 * o.fraction) + " %) beyond " +
                        Num(o.threshold_sigma) + " robust sigma, largest " + Num(o.largest_sigma) + " sigma");
  for (const Shock& s : o.shocks)
    out.warnings.push_back("shock at t = " + Num(static_cast<double>(s.first) / fs) + " s for " +
                           Num(static_cast<double>(s.samples) / fs) + " s (peak " + Num(s.peak_sigma) +
                           " robust sigma): cut it out with --exclude T0:T1");
  if (out.warmup.significant)
    out.warnings.push_back("warm-up drift: the mean moves by " + Num(out.warmup.change) + " over the first " +
                           Num(out.warmup.window_s) + " s (" +
                           Num(std::abs(out.warmup.change) / out.warmup.change_sigma) +
                           "x the scatter of later stretches); consider --skip-start");
  if (robust && o.count > 0) {
    out.notes.push_back("robust mode" +
                        std::string(mode == RobustMode::kAuto ? " (on: the outlier fraction is far "
                                                                "above Gaussian)"
                                                              : "") +
                        ": " + std::to_string(out.outliers_replaced) +
                        " outliers replaced by their block median plus Gaussian noise of the robust sigma before the "
                        "analysis and the validation");
  } else if (o.far_above_gaussian()) {
    out.warnings.push_back(
        "the outlier fraction is far above Gaussian and --no-robust keeps them: they count as "
        "white noise");
  }
}

Status AddSpectralLines(ChannelAnalysis& out, const AnalysisOptions& options) {
  if (!options.find_lines) return {};
  // Lines from the Welch PSD already computed: no second pass over the samples
  // (resolution fs / segment instead of a longer dedicated FFT).
  auto lines = FindSpectralLinesInPsd(out.psd, options.welch.overlap, options.lines.detection);
  if (!lines && lines.error().code == ErrorCode::kUsage) return std::unexpected(lines.error());
  if (lines) {
    out.lines = std::move(*lines);
  } else {
    out.notes.push_back("spectral lines skipped: " + lines.error().message);
  }
  return {};
}

std::string CutNote(long long before, long long kept, long long joints) {
  return "cut: " + std::to_string(before - kept) + " of " + std::to_string(before) +
         " samples left out (--skip-start/--exclude); the kept stretches are joined end to end at " +
         std::to_string(joints) + " joint(s), where averages that straddle a joint see the bias change across the cut";
}

Expected<ChannelAnalysis> AnalyzeChannel(SampleBuffer& buffer, double sample_rate_hz, const AnalysisOptions& options,
                                         SampleBuffer& workspace, int threads) {
  const auto start = std::chrono::steady_clock::now();
  ChannelAnalysis out;
  if (!options.cuts.empty()) {
    const std::size_t before = buffer.size();
    std::vector<char> drop(before, 0);
    for (const auto& [t0, t1] : options.cuts) {
      const auto i0 =
          static_cast<std::size_t>(std::clamp(std::ceil(t0 * sample_rate_hz), 0.0, static_cast<double>(before)));
      const auto i1 =
          static_cast<std::size_t>(std::clamp(std::ceil(t1 * sample_rate_hz), 0.0, static_cast<double>(before)));
      for (std::size_t i = i0; i < i1; ++i) drop[i] = 1;
    }
    std::span<double> all = buffer.span();
    std::size_t kept = 0, joints = 0;
    for (std::size_t i = 0; i < before; ++i) {
      if (drop[i]) continue;
      if (kept > 0 && i > 0 && drop[i - 1]) ++joints;
      all[kept++] = all[i];
    }
    if (kept < 100)
      return InputError("--skip-start/--exclude leave " + std::to_string(kept) + " of " + std::to_string(before) +
                        " samples; at least 100 are needed");
    buffer.Resize(kept);
    out.notes.push_back(
        CutNote(static_cast<long long>(before), static_cast<long long>(kept), static_cast<long long>(joints)));
  }
  std::span<double> samples = buffer.span();
  out.sample_rate_hz = sample_rate_hz;
  out.samples = static_cast<long long>(samples.size());
  ScreenChannel(samples, sample_rate_hz, options.robust, out, std::max(1, threads));
  out.mean = AccurateMean(samples);

  // Every m costs a full pass: on a long record `all` would run for hours, not a result anyone waits for.
  constexpr long long kMaxSamplesForAllTaus = 1'000'000;
  if (options.allan.grid == TauGridKind::kAll && out.samples > kMaxSamplesForAllTaus)
    return InputError("--taus all on " + std::to_string(out.samples) + " samples needs one pass per tau (" +
                      std::to_string(out.samples / 4) + " passes); use --taus K (K per decade) or octave, or at most " +
                      std::to_string(kMaxSamplesForAllTaus) + " samples");
  WelchOptions welch = options.welch;
  welch.threads = std::max(1, threads);
  // A stage the record is too short for is skipped with a note; the rest is
  // delivered. A wrong option stops the analysis, and so does a PSD segment the
  // user asked for that the record cannot give (an explicit request not met).
  auto psd = ComputeWelchPsd(samples, sample_rate_hz, welch);
  if (!psd && (psd.error().code == ErrorCode::kUsage || options.welch.segment_s > 0.0))
    return std::unexpected(psd.error());
  if (psd) {
    out.psd = std::move(*psd);
  } else {
    out.notes.push_back("PSD skipped: " + psd.error().message);
  }

  std::vector<AllanSummary> summaries;
  AllanOptions allan = options.allan;
  allan.threads = std::max(1, threads);
  // Samples the caller gives up hold the phase in place (the PSD has read
  // them by then); otherwise OADEV of rate samples needs no phase buffer: the
  // phase is kept every 64 samples and rebuilt window by window
  // (analyzers/blocked_phase.h), equal to the buffered curve within 1e-12,
  // n * 8 bytes less per channel.
  const bool in_place = options.samples_expendable && !allan.phase_input;
  allan.bounded_memory = !in_place && !allan.phase_input &&
                         std::all_of(options.statistics.begin(), options.statistics.end(),
                                     [](AllanStatistic s) { return s == AllanStatistic::kOverlapping; });
  if (in_place) buffer.Resize(samples.size() + 1), buffer.Resize(samples.size());  // room for x_n
  auto curves = ComputeAllanCurves(buffer.span(), sample_rate_hz, options.statistics, allan, &summaries,
                                   in_place ? &buffer : &workspace);
  if (!curves) return std::unexpected(curves.error());
  out.allan = std::move(*curves);
  for (const AllanSummary& s : summaries)
    if (!s.clip_message.empty()) out.notes.push_back(s.clip_message);

  if (psd)
    if (auto ok = AddSpectralLines(out, options); !ok) return std::unexpected(ok.error());
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return out;
}

Expected<std::vector<ChannelAnalysis>> AnalyzeRecording(const RecordingInfo& recording, const AnalysisOptions& options,
                                                        const ChannelPlan& plan, const ProgressNote& note) {
  if (NeedsStreaming(plan)) {
    auto streamed_plan =
        PlanStreaming(recording, options, plan.memory_limit_bytes, plan.workers * plan.threads_per_channel);
    if (!streamed_plan) return std::unexpected(streamed_plan.error());
    auto streamed = AnalyzeRecordingStreamed(recording, options, *streamed_plan, note);
    if (!streamed) return std::unexpected(streamed.error());
    return std::move(streamed->channels);
  }
  ChannelProgress progress("analyze", static_cast<int>(ListChannels(recording).size()), recording.signals[0].samples,
                           note);
  // Each channel is read for this analysis alone.
  AnalysisOptions once = options;
  once.samples_expendable = true;
  return ForEachChannel<ChannelAnalysis>(
      recording, plan, [&](const ChannelRef& ref, WorkerBuffers& buffers) -> Expected<ChannelAnalysis> {
        Note(note, "analyze " + ref.name());
        auto a = AnalyzeChannel(buffers.samples, ref.signal->sample_rate_hz, once, buffers.scratch, buffers.threads);
        if (!a) return std::unexpected(a.error().WithContext(recording.path + ": " + ref.name()));
        a->name = ref.name();
        a->units = ref.signal->units;
        if (!ref.signal->rate_note.empty()) a->warnings.push_back("sample rate: " + ref.signal->rate_note);
        progress.Done(ref.name(), "analysed");
        return a;
      });
}

}  // namespace sn
