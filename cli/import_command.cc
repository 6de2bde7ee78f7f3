// sensornoise import LOG.csv [--rate HZ] [--time-column NAME] [--columns A,B,C] [--units U] -o REC.h5
//
// Converts a delimited text log to the contract's layout (lib/csv_import.h).
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "cli/command.h"
#include "lib/csv_import.h"

namespace sn::cli {
namespace {

struct ImportOptions {
  std::string input;
  std::string output;
  bool force = false;
  CsvImportOptions csv;
};

}  // namespace

void RegisterImportCommand(CLI::App& root, std::vector<Command>& commands, const CommonFlags&) {
  auto options = std::make_shared<ImportOptions>();
  CLI::App* app = root.add_subcommand("import", "convert a delimited text log (CSV) to an HDF5 recording");
  app->add_option("input", options->input, "text log with a header row")->required();
  // CLI::PositiveNumber lets nan and inf through (no comparison with them is false).
  const CLI::Validator finite_positive(
      [](std::string& text) -> std::string {
        double v = 0.0;
        if (!CLI::detail::lexical_cast(text, v) || !std::isfinite(v) || v <= 0.0)
          return "the sample rate must be a finite number > 0, not " + text;
        return {};
      },
      "RATE>0");
  app->add_option("--rate", options->csv.rate_hz, "sample rate [Hz] (else from the time column)")->check(finite_positive);
  app->add_option("--time-column", options->csv.time_column, "name of the time column [s] (default: time, t or timestamp)");
  app->add_option("--columns", options->csv.columns, "data columns to import, comma separated (default: all but time)")
      ->delimiter(',');
  app->add_option("--units", options->csv.units, "units of the data columns (rad/s, deg/s, m/s^2, g, ...; default 1)");
  app->add_option("--dataset", options->csv.dataset, "dataset name (default: gyro for rate units, accel for acceleration units)");
  app->add_option("-o,--output", options->output, "output recording (.h5)")->required();
  app->add_flag("--force", options->force, "replace an existing output file");
  commands.push_back({app, [options] { return ImportCsv(options->input, options->output, options->force, options->csv); }});
}

}  // namespace sn::cli
