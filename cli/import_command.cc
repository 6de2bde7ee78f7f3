// sensornoise import LOG.csv [--rate HZ] [--time-column NAME] [--columns A,B,C] [--units U] -o REC.h5
// sensornoise import BAG [--topic /imu0] [--stamp header|receive] -o REC.h5
// sensornoise import BAG --list
//
// Converts a delimited text log (lib/csv_import.h) or one sensor_msgs/Imu topic
// of a ROS 1 or ROS 2 bag (lib/bag/bag_import.h) to the contract's layout.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "cli/command.h"
#include "lib/bag/bag_import.h"
#include "lib/csv_import.h"
#include "lib/message_text.h"

namespace sn::cli {
namespace {

struct ImportOptions {
  std::string input;
  std::string output;
  bool force = false;
  bool list = false;
  std::string stamp = "header";
  CsvImportOptions csv;
  BagImportOptions bag;
  bool csv_flags = false;  ///< a CSV-only flag was given
  bool bag_flags = false;  ///< a bag-only flag (--topic, --stamp) was given
};

Status PrintTopics(const ImportInput& input, const std::string& name) {
  auto topics = ListBagTopics(input.path());
  if (!topics) return std::unexpected(input.Named(topics.error()));
  std::printf("%s: %s, %zu topic%s\n", EscapeControl(name).c_str(), BagFormatName(*input.format()), topics->size(),
              topics->size() == 1 ? "" : "s");
  std::printf("%-32s %-32s %10s %10s\n", "topic", "type", "messages", "rate_hz");
  for (const BagTopic& t : *topics)
    std::printf("%-32s %-32s %10lld %10s%s\n", EscapeControl(t.name).c_str(), EscapeControl(t.type).c_str(), t.count,
                t.count > 1 ? FormatNumber(t.rate_hz).c_str() : "-", IsImuType(t.type) ? "  (importable)" : "");
  return {};
}

Status Run(ImportOptions& o) {
  if (o.output.empty() && !o.list) return UsageError("-o REC.h5 is required (or --list to see a bag's topics)");
  // A piped bag is copied beside the output (the same file system the output
  // needs room on), or to the temporary folder for --list.
  std::error_code ec;
  const std::filesystem::path spool_parent = o.output.empty() ? std::filesystem::temp_directory_path(ec)
                                                              : std::filesystem::absolute(o.output, ec).parent_path();
  auto input = ImportInput::Open(o.input, spool_parent);
  if (!input) return std::unexpected(input.error());
  if (!input->format()) {
    if (o.list) return UsageError("--list: " + EscapeControl(o.input) + " is not a ROS bag (by its first bytes)");
    if (o.bag_flags)
      return UsageError("--topic and --stamp are for ROS bags; " + EscapeControl(o.input) +
                        " is not one (by its first bytes)");
    if (std::istream* piped = input->stream()) return ImportCsv(*piped, o.input, o.output, o.force, o.csv);
    return ImportCsv(o.input, o.output, o.force, o.csv);
  }
  if (o.csv_flags)
    return UsageError(
        "--rate, --time-column, --columns, --units and --dataset are for text logs; a bag's "
        "sensor_msgs/Imu is rad/s and m/s^2 (REP-103) with its own stamps");
  if (o.list) return PrintTopics(*input, o.input);
  if (o.stamp == "header") {
    o.bag.stamps = StampSource::kHeader;
  } else if (o.stamp == "receive") {
    o.bag.stamps = StampSource::kReceive;
  } else {
    return UsageError("--stamp " + Quote(o.stamp) + ": expected header or receive");
  }
  if (input->copied()) o.bag.source = o.input;
  if (Status imported = ImportBag(input->path(), o.output, o.force, o.bag); !imported)
    return std::unexpected(input->Named(imported.error()));
  return {};
}

}  // namespace

void RegisterImportCommand(CLI::App& root, std::vector<Command>& commands, const CommonFlags&) {
  auto options = std::make_shared<ImportOptions>();
  CLI::App* app =
      root.add_subcommand("import", "convert a ROS 1/ROS 2 bag's IMU topic or a text log (CSV) to an HDF5 recording");
  app->add_option("input", options->input,
                  "ROS 1 bag, ROS 2 bag (.db3, .mcap or its folder), or text log with a header row")
      ->required();
  // CLI::PositiveNumber lets nan and inf through (no comparison with them is false).
  const CLI::Validator finite_positive(
      [](std::string& text) -> std::string {
        double v = 0.0;
        if (!CLI::detail::lexical_cast(text, v) || !std::isfinite(v) || v <= 0.0)
          return "the sample rate must be a finite number > 0, not " + text;
        return {};
      },
      "RATE>0");
  app->add_option("--rate", options->csv.rate_hz, "sample rate [Hz] (else from the time column)")
      ->check(finite_positive);
  app->add_option("--time-column", options->csv.time_column,
                  "name of the time column [s] (default: time, t or timestamp)");
  app->add_option("--columns", options->csv.columns, "data columns to import, comma separated (default: all but time)")
      ->delimiter(',');
  app->add_option("--units", options->csv.units, "units of the data columns (rad/s, deg/s, m/s^2, g, ...; default 1)");
  app->add_option("--dataset", options->csv.dataset,
                  "dataset name (default: gyro for rate units, accel for acceleration units)");
  app->add_option("--topic", options->bag.topic, "bag: the sensor_msgs/Imu topic (default: the only one)");
  app->add_option("--stamp", options->stamp, "bag: header (header.stamp, the default) or receive (record time)");
  app->add_flag("--list", options->list, "bag: list the topics with type, count and rate, and stop");
  app->add_option("-o,--output", options->output, "output recording (.h5)");
  app->add_flag("--force", options->force, "replace an existing output file");
  commands.push_back({app, [options, app] {
                        for (const char* flag : {"--rate", "--time-column", "--columns", "--units", "--dataset"})
                          options->csv_flags = options->csv_flags || app->count(flag) > 0;
                        options->bag_flags = app->count("--topic") > 0 || app->count("--stamp") > 0;
                        return Run(*options);
                      }});
}

}  // namespace sn::cli
