#include "lib/output_folder.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <set>
#include <utility>

#include "lib/atomic_file.h"

namespace sn {
namespace fs = std::filesystem;
namespace {

constexpr const char* kLockName = ".sensornoise.lock";
constexpr const char* kPublishingName = ".sensornoise-publishing";
constexpr const char* kStagingPrefix = "staging";

// Names an interrupted publication left: they are ours to replace.
std::set<std::string> InterruptedPublication(const fs::path& folder) {
  std::set<std::string> names;
  std::ifstream in(folder / kPublishingName);
  for (std::string line; std::getline(in, line);)
    if (!line.empty()) names.insert(line);
  return names;
}

// What a killed process can leave in a folder we now hold the lock of: staging
// folders, the report's temporary folders, atomic-write temporaries.
bool IsLeftover(const std::string& name) {
  if (name.rfind(std::string(".") + kStagingPrefix + "-", 0) == 0) return true;
  if (name.rfind(".report-tmp-", 0) == 0) return true;
  return name.size() > 1 && name[0] == '.' && name.find(".tmp-") != std::string::npos;
}

// Whether `name` in `folder` may be written: absent, or neither an input nor
// (without force) anything but a file an interrupted publication left.
Status CheckReplaceable(const fs::path& folder, const std::string& name, const OutputFolderOptions& options,
                        const std::set<std::string>& ours) {
  const fs::path target = folder / name;
  std::error_code ec;
  if (!fs::exists(fs::symlink_status(target, ec))) return {};
  for (const fs::path& input : options.inputs)
    if (SameFile(target, input))
      return InputError(target.string() + ": is the input " + input.string() + "; write the output elsewhere");
  if (!options.force && !ours.contains(name))
    return InputError(folder.string() + ": holds " + name +
                      " already (an earlier run's, or yours); not overwritten (use --force to replace it)");
  return {};
}

}  // namespace

Expected<OutputFolder> OutputFolder::Open(const fs::path& folder, const OutputFolderOptions& options) {
  if (folder.empty()) return UsageError("the output folder name is empty");
  std::error_code ec;
  const bool existed = fs::exists(folder, ec);
  if (existed && !fs::is_directory(folder, ec)) return InputError(folder.string() + ": exists and is not a folder");
  if (!existed && !fs::create_directories(folder, ec) && !fs::is_directory(folder))
    return InputError(folder.string() + ": cannot create the output folder: " + ec.message());
  const fs::path lock_path = folder / kLockName;
  const int fd = ::open(lock_path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd < 0) return InputError(folder.string() + ": cannot write in the output folder: " + std::strerror(errno));
  if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
    const int err = errno;
    ::close(fd);
    if (err == EWOULDBLOCK)
      return InputError(folder.string() + ": in use by another sensornoise process; not written (wait for it)");
    return InputError(folder.string() + ": cannot lock the output folder: " + std::strerror(err));
  }
  // Everything below fails through `fail`, which releases the lock and
  // removes a folder that we created.
  auto fail = [&](Status why) -> Expected<OutputFolder> {
    ::close(fd);
    if (!existed) {
      std::error_code ignored;
      fs::remove(lock_path, ignored);
      fs::remove(folder, ignored);
    }
    return std::unexpected(why.error());
  };
  const std::set<std::string> ours = InterruptedPublication(folder);
  for (const std::string& name : options.names)
    if (auto ok = CheckReplaceable(folder, name, options, ours); !ok) return fail(ok);
  for (const fs::directory_entry& e : fs::directory_iterator(folder, ec)) {
    if (IsLeftover(e.path().filename().string())) fs::remove_all(e.path(), ec);
  }
  auto staging = TemporaryFolder::Create(folder, kStagingPrefix);
  if (!staging) return fail(std::unexpected(staging.error()));
  return OutputFolder(folder, options, fd, !existed, std::move(*staging));
}

OutputFolder::OutputFolder(fs::path folder, OutputFolderOptions options, int lock_fd, bool created,
                           TemporaryFolder staging)
    : folder_(std::move(folder)), options_(std::move(options)), lock_fd_(lock_fd), created_(created) {
  staging_.emplace(std::move(staging));
  if (created_) created_registration_ = RegisteredTemporary(folder_);
}

OutputFolder::OutputFolder(OutputFolder&& other) noexcept
    : folder_(std::move(other.folder_)),
      options_(std::move(other.options_)),
      lock_fd_(std::exchange(other.lock_fd_, -1)),
      created_(other.created_),
      published_(other.published_),
      staging_(std::move(other.staging_)),
      created_registration_(std::move(other.created_registration_)) {
  other.staging_.reset();
}

OutputFolder::~OutputFolder() {
  staging_.reset();  // removes the staging folder
  if (lock_fd_ < 0) return;
  std::error_code ec;
  // A folder this command created and never filled goes again.
  if (created_ && !published_) {
    fs::remove(folder_ / kLockName, ec);
    fs::remove(folder_, ec);  // only when empty
  }
  ::close(lock_fd_);
}

Status OutputFolder::Publish() {
  std::error_code ec;
  std::vector<fs::path> files;  // relative to staging
  for (auto it = fs::recursive_directory_iterator(staging(), ec); !ec && it != fs::recursive_directory_iterator();
       it.increment(ec)) {
    if (it->is_regular_file(ec)) files.push_back(fs::relative(it->path(), staging(), ec));
  }
  if (ec) return InputError(staging().string() + ": cannot list the finished files: " + ec.message());
  std::stable_partition(files.begin(), files.end(),
                        [&](const fs::path& f) { return f.string() != options_.completion_name; });
  const std::set<std::string> ours = InterruptedPublication(folder_);
  for (const fs::path& f : files)
    if (auto ok = CheckReplaceable(folder_, f.string(), options_, ours); !ok) return ok;
  std::string list;
  for (const fs::path& f : files) list += f.string() + "\n";
  if (auto marked = WriteFileAtomically(folder_ / kPublishingName, list); !marked) return marked;
  for (const fs::path& f : files) {
    const fs::path target = folder_ / f;
    if (f.has_parent_path()) fs::create_directories(target.parent_path(), ec);
    if (auto moved = MoveFileAtomically(staging() / f, target); !moved) return moved;
  }
  fs::remove(folder_ / kPublishingName, ec);
  published_ = true;
  created_registration_.Release();
  return {};
}

}  // namespace sn
