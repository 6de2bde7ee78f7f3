#include "lib/recording_blocks.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>

#include <hdf5.h>

#include "lib/hdf5_direct_chunks.h"
#include "lib/hdf5_handle.h"
#include "lib/upstream_parse_guard.h"

namespace sn {

struct RecordingBlockReader::State {
  const RecordingInfo* recording = nullptr;
  hdf5::Handle file;
  std::vector<hdf5::Handle> datasets;                          ///< one per signal
  std::vector<double> rows;                                    ///< one signal's block as stored
  std::vector<std::optional<hdf5::DirectChunkLayout>> direct;  ///< per signal: chunks read straight
};

RecordingBlockReader::RecordingBlockReader() = default;
RecordingBlockReader::~RecordingBlockReader() = default;
RecordingBlockReader::RecordingBlockReader(RecordingBlockReader&&) noexcept = default;
RecordingBlockReader& RecordingBlockReader::operator=(RecordingBlockReader&&) noexcept = default;

Expected<RecordingBlockReader> RecordingBlockReader::Open(const RecordingInfo& recording) {
  hdf5::PrepareThread();
  UpstreamParseScope parsing("libhdf5", recording.path.c_str());
  RecordingBlockReader out;
  out.state_ = std::make_unique<State>();
  State& st = *out.state_;
  st.recording = &recording;
  st.file = hdf5::File(H5Fopen(recording.path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT));
  if (!st.file.valid()) return InputError(recording.path + ": cannot open as HDF5 (truncated or corrupted file)");
  for (const SignalInfo& s : recording.signals) {
    // A chunk cache that holds a whole read block (as ReadChannel).
    hdf5::Handle dapl = hdf5::Plist(H5Pcreate(H5P_DATASET_ACCESS));
    H5Pset_chunk_cache(dapl.get(), 521, std::size_t{64} << 20, 1.0);
    hdf5::Handle ds = hdf5::Dataset(H5Dopen2(st.file.get(), s.path.c_str(), dapl.get()));
    if (!ds.valid()) return InputError(recording.path + ": " + s.path + ": cannot open dataset");
    st.direct.push_back(hdf5::DirectChunkLayoutOf(ds.get()));
    if (st.direct.back() && st.direct.back()->rows != static_cast<hsize_t>(s.samples)) st.direct.back().reset();
    st.datasets.push_back(std::move(ds));
  }
  return out;
}

int RecordingBlockReader::channels() const {
  int n = 0;
  for (const SignalInfo& s : state_->recording->signals) n += s.axis_count();
  return n;
}

Status RecordingBlockReader::Read(long long first, long long count, std::vector<std::vector<double>>& out) {
  State& st = *state_;
  const RecordingInfo& rec = *st.recording;
  hdf5::PrepareThread();  // the reads may come from another thread than the opening
  UpstreamParseScope parsing("libhdf5", rec.path.c_str());
  out.resize(static_cast<std::size_t>(channels()));
  std::size_t channel = 0;
  for (std::size_t si = 0; si < rec.signals.size(); ++si) {
    const SignalInfo& s = rec.signals[si];
    const auto k = static_cast<std::size_t>(s.axis_count());
    const long long rows = std::clamp<long long>(s.samples - first, 0, count);
    for (std::size_t a = 0; a < k; ++a) out[channel + a].resize(static_cast<std::size_t>(rows));
    if (rows > 0) {
      const int rank = static_cast<int>(s.shape.size());
      // Rows [r0, r0 + n) as stored, through the library's filter pipeline,
      // into the block's place for them.
      const auto read_rows = [&](hsize_t r0, hsize_t n) -> Status {
        hsize_t offs[2] = {0, 0}, cnt[2] = {0, 0};
        double* dst = st.rows.data() + (r0 - static_cast<hsize_t>(first)) * (rank == 2 && !s.axes_first ? k : 1);
        if (rank == 1) {
          offs[0] = r0;
          cnt[0] = n;
        } else if (s.axes_first) {
          offs[1] = r0;
          cnt[0] = k;
          cnt[1] = n;
        } else {
          offs[0] = r0;
          cnt[0] = n;
          cnt[1] = k;
        }
        hdf5::Handle file_space = hdf5::Dataspace(H5Dget_space(st.datasets[si].get()));
        if (H5Sselect_hyperslab(file_space.get(), H5S_SELECT_SET, offs, nullptr, cnt, nullptr) < 0)
          return InputError(rec.path + ": " + s.path + ": bad selection");
        hdf5::Handle mem_space = hdf5::Dataspace(H5Screate_simple(rank, cnt, nullptr));
        if (H5Dread(st.datasets[si].get(), H5T_NATIVE_DOUBLE, mem_space.get(), file_space.get(), H5P_DEFAULT, dst) < 0)
          return InputError(rec.path + ": " + s.path + ": read failed at sample " + std::to_string(r0) +
                            (s.checksummed ? " (Fletcher-32 checksum mismatch or corrupted file: the data are damaged)"
                                           : " (truncated or corrupted file)"));
        return {};
      };
      // One spare value: room for the last chunk's checksum (hdf5_direct_chunks.h).
      st.rows.resize(static_cast<std::size_t>(rows) * k + 1);
      const auto r0 = static_cast<hsize_t>(first), n = static_cast<hsize_t>(rows);
      if (st.direct[si] && (rank == 1 || !s.axes_first)) {
        for (const hdf5::RowSpan& span : hdf5::ReadColumnDirect(st.datasets[si].get(), *st.direct[si],
                                                                hdf5::kAllColumns, r0, n, st.rows.data(), true))
          if (auto ok = read_rows(span.first, span.count); !ok) return ok;
      } else if (auto ok = read_rows(r0, n); !ok) {
        return ok;
      }
      const bool convert = s.scale_factor != 1.0 || s.offset != 0.0;
      // (N,k) rows are interleaved; (k,N) and (N) are one run per axis.
      const bool interleaved = rank == 2 && !s.axes_first;
      const auto n_rows = static_cast<std::size_t>(rows);
      for (std::size_t a = 0; a < k; ++a) {
        double* dst = out[channel + a].data();
        const double* src = interleaved ? st.rows.data() + a : st.rows.data() + a * n_rows;
        const std::size_t step = interleaved ? k : 1;
        bool finite = true;
        for (std::size_t i = 0; i < n_rows; ++i) {
          const double v = convert ? s.offset + s.scale_factor * src[i * step] : src[i * step];
          dst[i] = v;
          finite &= std::isfinite(v);
        }
        if (finite) continue;
        for (std::size_t i = 0; i < n_rows; ++i)
          if (!std::isfinite(dst[i]))
            return InputError(rec.path + ": " + s.path + " axis " + s.axes[a] + ": " +
                              (std::isnan(dst[i]) ? "a NaN" : "an Inf") + " sample at index " +
                              std::to_string(first + static_cast<long long>(i)));
      }
    }
    channel += k;
  }
  return {};
}

}  // namespace sn
