// libFuzzer target: the recording reader (lib/recording.h) on arbitrary bytes.
// HDF5 reads files, so each input is written to one temporary file per
// process; then InspectRecording and ReadChannel on every signal and axis, as
// `analyze` does.
#include <hdf5.h>
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <string>

#include "lib/recording.h"
#include "lib/sample_buffer.h"
#include "tests/fuzz/fuzz_check.h"

namespace {

// A dataset may legitimately declare more samples than the file holds (chunks
// that were never written read as the fill value); reading those is not a
// parser bug but would only hit -rss_limit_mb, so such channels are skipped.
constexpr long long kMaxReadSamples = 1 << 22;

std::string& TempPath() {
  static std::string path =
      (std::filesystem::temp_directory_path() / ("sn-fuzz-recording-" + std::to_string(::getpid()) + ".h5")).string();
  return path;
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  std::atexit([] { std::remove(TempPath().c_str()); });
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string& path = TempPath();
  {
    std::FILE* f = std::fopen(path.c_str(), "wb");
    if (f == nullptr) return 0;
    const bool written = size == 0 || std::fwrite(data, 1, size, f) == size;
    std::fclose(f);
    if (!written) return 0;
  }
  sn::RecordingOptions options;
  options.rate_hz = 100.0;  // so files without a rate still reach ReadChannel
  options.allow_gaps = true;
  auto info = sn::InspectRecording(path, options);
  if (!info) {
    sn::fuzz::CheckOneLine(info.error().message);
    return 0;
  }
  sn::SampleBuffer buffer;
  for (const sn::SignalInfo& signal : info->signals) {
    sn::fuzz::Check(signal.samples > 0 && signal.axis_count() > 0, "a signal without samples or axes", signal.path);
    sn::fuzz::Check(signal.sample_rate_hz > 0.0, "a signal without a positive rate", signal.path);
    if (signal.samples > kMaxReadSamples) continue;
    for (int axis = 0; axis < signal.axis_count(); ++axis) {
      auto scan = sn::ReadChannel(*info, signal, axis, buffer);
      if (!scan) {
        sn::fuzz::CheckOneLine(scan.error().message);
        continue;
      }
      sn::fuzz::Check(buffer.size() == static_cast<std::size_t>(signal.samples), "ReadChannel size", signal.path);
    }
  }
  return 0;
}
