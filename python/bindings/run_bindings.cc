// sensornoise.run: the whole job of `sensornoise run` (workbench/pipeline.h),
// the same files in the same folder, with the summary returned instead of printed.
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <optional>

#include "lib/output_folder.h"
#include "lib/parallel.h"
#include "python/bindings/python_errors.h"
#include "python/bindings/python_settings.h"
#include "python/bindings/python_values.h"
#include "python/bindings/without_gil.h"
#include "workbench/pipeline.h"
#include "workbench/result/run_result_json.h"

namespace sn::python {
namespace {

namespace py = pybind11;

py::dict Run(const std::string& recording, const std::string& outdir, bool force, const py::dict& analysis,
             const py::dict& fit, const std::vector<std::string>& datasets, std::optional<double> rate, bool allow_gaps,
             int jobs, double max_memory_gb, bool smoother, bool fallback) {
  PipelineOptions p;
  p.recording = recording;
  p.outdir = outdir;
  const AnalysisSettings analysis_settings = ToAnalysisSettings(analysis);
  p.analysis = Unwrap(analysis_settings.ToOptions());
  p.analysis_description = analysis_settings.Describe();
  const FitSettings fit_settings = ToFitSettings(fit);
  p.fit = Unwrap(fit_settings.ToOptions());
  p.fit_description = fit_settings.Describe();
  p.recording_options.datasets = datasets;
  p.recording_options.rate_hz = rate;
  p.recording_options.allow_gaps = allow_gaps;
  p.jobs = jobs > 0 ? jobs : DefaultJobs();
  if (!(max_memory_gb > 0.0)) Raise(Error{ErrorCode::kUsage, "max_memory_gb must be > 0"});
  p.max_memory_gb = max_memory_gb;
  p.smoother = smoother;
  p.fallback = fallback;
  p.command_line = "sensornoise.run (Python)";
  if (outdir.empty()) Raise(Error{ErrorCode::kUsage, "outdir: the output folder name is empty"});
  OutputFolderOptions folder_options;
  folder_options.force = force;
  folder_options.names = PipelineOutputNames();
  folder_options.inputs.push_back(recording);
  auto summary = WithoutGil([&]() -> Expected<PipelineSummary> {
    auto output = OutputFolder::Open(outdir, folder_options);
    if (!output) return std::unexpected(output.error());
    return RunPipeline(p, *output);
  });
  const PipelineSummary s = Unwrap(std::move(summary), InputKind::kFile);
  // As the command line: the files are written, then an unusable fit is an error.
  Check(PipelineStatus(s, recording, false));
  py::dict out;
  out["channel_lines"] = s.channel_lines;
  out["all_pass"] = s.all_pass;
  out["seconds"] = s.seconds;
  return out;
}

// results.json through the one codec (workbench/result/run_result_json.h): a
// file it refuses raises; the dict is the file as the codec writes it (its
// nulls are None, as json.load gives them).
py::object ReadResults(const std::string& path) {
  auto result = WithoutGil([&] { return ReadRunResult(path); });
  const RunResult r = Unwrap(std::move(result), InputKind::kFile);
  return ToPython(nlohmann::json::parse(RunResultText(r)));
}

}  // namespace

void RegisterRun(py::module_& m) {
  m.def("_run", &Run, py::arg("recording"), py::arg("outdir"), py::arg("force"), py::arg("analysis"), py::arg("fit"),
        py::arg("datasets"), py::arg("rate"), py::arg("allow_gaps"), py::arg("jobs"), py::arg("max_memory_gb"),
        py::arg("smoother"), py::arg("fallback"));
  m.def("_read_results", &ReadResults, py::arg("path"));
}

}  // namespace sn::python
