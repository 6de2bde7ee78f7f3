// Writing recordings in the contract's layout (docs/formats.md, Recordings), for
// `simulate` and `import`. The file is written under a temporary name in the
// target folder and renamed into place by Commit(): an interrupted or failed
// write never leaves a half-written file where a good one was.
#pragma once

#include <filesystem>
#include <initializer_list>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "lib/error.h"

namespace sn {

class RecordingWriter {
 public:
  /// Fails when `path` exists and `overwrite` is false, when it is one of
  /// `inputs` (by identity, lib/atomic_file.h CheckOutputPath), or the folder is
  /// not writable. Without `overwrite`, Commit() also fails when another process
  /// created `path` meanwhile.
  static Expected<RecordingWriter> Create(const std::string& path, bool overwrite,
                                          std::initializer_list<std::filesystem::path> inputs = {});
  RecordingWriter(RecordingWriter&&) noexcept;
  RecordingWriter& operator=(RecordingWriter&&) noexcept;
  /// Without Commit(), removes the temporary file.
  ~RecordingWriter();

  Status SetAttribute(const std::string& object_path, const std::string& name, double value);
  Status SetAttribute(const std::string& object_path, const std::string& name, const std::string& value);

  /// Creates a float64 dataset of `rows` x axes.size() (rows <= 0: extendible,
  /// growing with each WriteRows, for streamed imports) (or (rows) when
  /// `as_vector` and one axis), chunked by rows, with `units` and `axes`
  /// attributes; intermediate groups are created. Returns its index.
  Expected<int> AddSignal(const std::string& dataset_path, long long rows, const std::vector<std::string>& axes,
                          const std::string& units, bool as_vector = false);
  /// Writes `values` (row-major, rows x k) starting at `first_row`.
  Status WriteRows(int signal, long long first_row, std::span<const double> values);
  /// Flushes, closes and renames the temporary file onto the target path.
  Status Commit();

 private:
  struct State;
  explicit RecordingWriter(std::unique_ptr<State> state);
  std::unique_ptr<State> state_;
};

}  // namespace sn
