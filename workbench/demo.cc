#include "workbench/demo.h"

#include <chrono>
#include <filesystem>
#include <utility>

#include "lib/parallel.h"
#include "workbench/model_simulation.h"
#include "workbench/presets.h"

namespace sn {

Status PrepareDemo(const DemoOptions& options, OutputFolder& output, PipelineOptions& pipeline) {
  namespace fs = std::filesystem;
  const auto start = std::chrono::steady_clock::now();
  auto model = PresetModel("table1");
  if (!model) return std::unexpected(model.error());
  auto simulation = ModelSimulation::Create(std::move(*model), options.duration_s, std::nullopt, options.seed, "");
  if (!simulation) return std::unexpected(simulation.error());
  const std::string path = (output.staging() / kDemoRecordingName).string();
  const int jobs = options.jobs > 0 ? options.jobs : DefaultJobs();
  if (auto ok = WriteSimulatedRecording(*simulation, path, /*overwrite=*/false, /*input=*/"", /*no_truth=*/false, jobs);
      !ok)
    return ok;
  pipeline.recording = path;
  SimulatedInput simulated;
  simulated.display_path = (fs::path(pipeline.outdir) / kDemoRecordingName).string();
  simulated.keep = options.keep_recording;
  simulated.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  pipeline.simulated_input = std::move(simulated);
  return {};
}

}  // namespace sn
