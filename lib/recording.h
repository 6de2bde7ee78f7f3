// What a recording holds (docs/formats.md, Recordings), as found by the reader, and
// how to read one channel of it.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "lib/error.h"
#include "lib/sample_buffer.h"

namespace sn {

/// What a recording may hold (docs/formats.md, Recordings): the reader refuses
/// anything else, and the writer (simulate, import, Python's write) never
/// writes what the reader would refuse.
inline constexpr std::size_t kMaxAxes = 16;
/// Text attributes (units, axes, layout) are short names; a longer one is a
/// damaged or hostile file, refused before it reaches labels and messages.
inline constexpr std::size_t kMaxTextAttributeBytes = 4096;

/// Quality of a `time` dataset beside a signal. Positions are sample indices of
/// the later sample of the offending pair.
struct TimestampQuality {
  bool present = false;
  std::string path;               ///< e.g. "/time"
  double nominal_period_s = 0.0;  ///< median spacing
  double mean_period_s = 0.0;     ///< mean of the regular steps (gaps left out): the record's average rate
  double jitter_rms_s = 0.0;      ///< rms of (dt - nominal) over the regular steps
  double max_step_s = 0.0;
  long long gaps = 0;  ///< dt > 1.5 nominal
  long long first_gap = -1;
  long long duplicates = 0;  ///< dt == 0
  long long first_duplicate = -1;
  long long out_of_order = 0;  ///< dt < 0
  long long first_out_of_order = -1;
  [[nodiscard]] bool StrictlyIncreasing() const { return duplicates == 0 && out_of_order == 0; }
};

/// Non-finite samples found in one channel.
struct SampleScan {
  long long nan_count = 0;
  long long first_nan = -1;
  long long inf_count = 0;
  long long first_inf = -1;
  [[nodiscard]] bool AllFinite() const { return nan_count == 0 && inf_count == 0; }
};

/// One signal: a numeric dataset of shape (N), (N,k) or (k,N).
struct SignalInfo {
  std::string path;                  ///< "/gyro", "/imu/accel"
  std::string name;                  ///< last path component: "gyro"
  std::vector<std::uint64_t> shape;  ///< as stored
  std::string element_type;          ///< "float64", "float32", "int16", "uint16", ...
  bool is_integer = false;
  double scale_factor = 1.0;  ///< value = offset + scale_factor * count (integers only)
  double offset = 0.0;
  bool axes_first = false;        ///< stored as (k, N)
  long long samples = 0;          ///< N
  std::vector<std::string> axes;  ///< k names
  std::string units;              ///< "" when absent
  double sample_rate_hz = 0.0;    ///< the rate every analysis and export uses (the nominal one; lib/sample_rate.h)
  std::string rate_source;        ///< where the rate came from, in words
  double measured_rate_hz = 0.0;  ///< 1 / the time stamps' mean step; 0 without a time dataset
  std::string rate_note;          ///< a rate error the time stamps show (empty: none)
  TimestampQuality time;
  std::string storage;  ///< "contiguous", "chunked", "chunked, deflate level 9, shuffle"
  bool compressed = false;
  bool checksummed = false;  ///< Fletcher-32 per chunk, verified on every read

  [[nodiscard]] int axis_count() const { return static_cast<int>(axes.size()); }
  [[nodiscard]] std::string ChannelName(int axis) const { return name + "/" + axes[axis]; }
  [[nodiscard]] double duration_s() const { return static_cast<double>(samples) / sample_rate_hz; }
};

struct RecordingInfo {
  std::string path;
  std::uint64_t file_size_bytes = 0;
  bool metadata_checksummed = false;  ///< superblock v2+: superblock and object headers carry checksums
  std::vector<SignalInfo> signals;
};

struct RecordingOptions {
  std::vector<std::string> datasets;  ///< explicit --dataset selection; empty = default
  std::optional<double> rate_hz;      ///< --rate, used when the file has none
  bool allow_gaps = false;            ///< --allow-gaps
  /// false: report timestamp problems in SignalInfo::time without failing
  /// (`info` shows the facts first, then calls CheckTimestamps).
  bool check_timestamps = true;
};

/// Opens the file, finds the signals (default selection: /gyro and /accel where
/// present, else every numeric dataset with a `units` attribute), and resolves
/// shape, type, scale, rate, units, axes and timestamp quality for each.
/// Input errors name the file, the dataset and the problem: missing file, not
/// HDF5, corrupted, missing dataset, strings, rank 3, zero samples, integers
/// without scale_factor, non-numeric scale_factor/offset/sample_rate_hz, no
/// sample rate or one outside 1e-6 .. 1e9 Hz, non-increasing time, gaps (unless
/// allowed), text attributes over 4 KiB, a declared size the file does not store.
Expected<RecordingInfo> InspectRecording(const std::string& path, const RecordingOptions& options = {});

/// A string attribute of an object in the file (e.g. the /truth `model` JSON of a
/// simulated recording); nullopt when absent or not a string.
std::optional<std::string> ReadStringAttribute(const std::string& file_path, const std::string& object_path,
                                               const std::string& name);

/// Input error for a non-increasing `time` dataset, or gaps unless allowed.
Status CheckTimestamps(const RecordingInfo& recording, bool allow_gaps);

/// Reads one axis of a signal into `out` (resized to N, reused when large
/// enough), converting to float64 with offset + scale_factor * count, by
/// hyperslab blocks: no per-sample HDF5 call and no second full-length copy.
/// Returns the count and first position of NaN and Inf samples.
Expected<SampleScan> ReadChannel(const RecordingInfo& recording, const SignalInfo& signal, int axis, SampleBuffer& out);

/// Like ReadChannel, but an input error when a sample is NaN or Inf (what every
/// analysing command needs): "FILE: /gyro axis x: 3 NaN samples, first at index 17".
Status ReadFiniteChannel(const RecordingInfo& recording, const SignalInfo& signal, int axis, SampleBuffer& out);

}  // namespace sn
