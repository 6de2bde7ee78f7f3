// An output folder written as one transaction (docs/reliability.md): the command
// holds an exclusive lock on the folder (a second process is refused, not
// interleaved), builds everything in a private staging folder inside it, and
// publishes the finished files by rename at the end, results.json last. An
// interruption or failure before that leaves the folder as it was.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "lib/error.h"
#include "lib/temporary_folder.h"

namespace sn {

struct OutputFolderOptions {
  /// Replace files of the same names (an earlier run's) without asking.
  bool force = false;
  /// Names the command is going to write (checked before any work starts).
  std::vector<std::string> names;
  /// Files the command reads: never replaced, even with force.
  std::vector<std::filesystem::path> inputs;
  /// Written last on Publish(): its presence marks a complete output.
  std::string completion_name = "results.json";
};

class OutputFolder {
 public:
  /// Creates the folder when absent, takes its lock (`.sensornoise.lock`, held
  /// until this object ends; the file stays), removes staging folders that a
  /// killed process left, and refuses when one of `names` exists without
  /// `force` (unless an interrupted publication left it, see Publish) or is an
  /// input. Input errors name the folder and the reason.
  static Expected<OutputFolder> Open(const std::filesystem::path& folder, const OutputFolderOptions& options);
  OutputFolder(OutputFolder&&) noexcept;
  OutputFolder& operator=(OutputFolder&&) = delete;
  ~OutputFolder();

  /// Where the command writes; published by Publish().
  [[nodiscard]] const std::filesystem::path& staging() const { return staging_->path(); }
  [[nodiscard]] const std::filesystem::path& folder() const { return folder_; }

  /// Moves every file of the staging folder (and of its sub-folders) onto the
  /// same relative name in the folder, the completion file last. Refuses before
  /// moving anything when a name exists and force was not given. While it moves,
  /// `.sensornoise-publishing` lists the names, so a run that dies in between
  /// lets the next one replace them.
  Status Publish();

 private:
  OutputFolder(std::filesystem::path folder, OutputFolderOptions options, int lock_fd, bool created,
               TemporaryFolder staging);
  std::filesystem::path folder_;
  OutputFolderOptions options_;
  int lock_fd_ = -1;
  bool created_ = false;  ///< the folder did not exist before Open
  bool published_ = false;
  std::optional<TemporaryFolder> staging_;
  /// A folder this command created goes entirely when it is interrupted before publishing.
  RegisteredTemporary created_registration_;
};

}  // namespace sn
