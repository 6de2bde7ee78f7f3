#include "lib/recording_writer.h"

#include "lib/message_text.h"
#include "lib/recording.h"

#include <unistd.h>

#include <array>
#include <filesystem>

#include "lib/atomic_file.h"
#include "lib/cleanup_registry.h"
#include "lib/hdf5_handle.h"

namespace sn {

namespace {
constexpr hsize_t kChunkRows = 1u << 16;  // 64 Ki rows per chunk: large sequential I/O

}  // namespace

struct RecordingWriter::State {
  std::string target;
  std::string temp;
  RegisteredTemporary registered;
  bool overwrite = false;
  hdf5::Handle file;
  struct Signal {
    hdf5::Handle dataset;
    std::size_t axes = 1;
    long long rows = 0;
    bool as_vector = false;
    std::string path;
  };
  std::vector<Signal> signals;
  bool committed = false;
  ~State() {
    signals.clear();
    file.Reset();
    if (!committed && !temp.empty()) {
      std::error_code ec;
      std::filesystem::remove(temp, ec);
    }
  }
};

RecordingWriter::RecordingWriter(std::unique_ptr<State> state) : state_(std::move(state)) {}
RecordingWriter::RecordingWriter(RecordingWriter&&) noexcept = default;
RecordingWriter& RecordingWriter::operator=(RecordingWriter&&) noexcept = default;
RecordingWriter::~RecordingWriter() = default;

Expected<RecordingWriter> RecordingWriter::Create(const std::string& path, bool overwrite,
                                                  std::initializer_list<std::filesystem::path> inputs) {
  hdf5::PrepareThread();
  std::error_code ec;
  const std::filesystem::path target(path);
  if (auto ok = CheckOutputPath(target, overwrite, inputs); !ok) return std::unexpected(ok.error());
  const auto folder = target.parent_path().empty() ? std::filesystem::path(".") : target.parent_path();
  if (!std::filesystem::is_directory(folder, ec))
    return InputError(path + ": folder " + folder.string() + " does not exist");
  auto state = std::make_unique<State>();
  state->target = path;
  state->overwrite = overwrite;
  state->temp = TemporarySibling(target).string();
  state->registered = RegisteredTemporary(state->temp);
  // The newest format this HDF5 can write from 1.8 on: superblock v2 and
  // version-2 object headers carry checksums of all metadata (HDF5 File Format
  // Specification, "Disk Format: Level 0A/2A"); readers built on 1.8+ read it.
  hdf5::Handle fapl = hdf5::Plist(H5Pcreate(H5P_FILE_ACCESS));
  H5Pset_libver_bounds(fapl.get(), H5F_LIBVER_V18, H5F_LIBVER_LATEST);
  state->file = hdf5::File(H5Fcreate(state->temp.c_str(), H5F_ACC_EXCL, H5P_DEFAULT, fapl.get()));
  if (!state->file.valid()) return InputError(path + ": cannot create a file in " + folder.string());
  return RecordingWriter(std::move(state));
}

namespace {
Expected<hdf5::Handle> OpenObject(hid_t file, const std::string& path) {
  hdf5::Handle obj = hdf5::Object(H5Oopen(file, path.c_str(), H5P_DEFAULT));
  if (!obj.valid()) return InputError("cannot open " + path + " to set an attribute");
  return obj;
}
}  // namespace

Status RecordingWriter::SetAttribute(const std::string& object_path, const std::string& name, double value) {
  auto obj = OpenObject(state_->file.get(), object_path);
  if (!obj) return std::unexpected(obj.error());
  hdf5::Handle space = hdf5::Dataspace(H5Screate(H5S_SCALAR));
  hdf5::Handle attr =
      hdf5::Attribute(H5Acreate2(obj->get(), name.c_str(), H5T_IEEE_F64LE, space.get(), H5P_DEFAULT, H5P_DEFAULT));
  if (!attr.valid() || H5Awrite(attr.get(), H5T_NATIVE_DOUBLE, &value) < 0)
    return InputError(state_->target + ": cannot write attribute " + name + " of " + object_path);
  return {};
}

Status RecordingWriter::SetAttribute(const std::string& object_path, const std::string& name,
                                     const std::string& value) {
  auto obj = OpenObject(state_->file.get(), object_path);
  if (!obj) return std::unexpected(obj.error());
  // Fixed-length strings live in the (checksummed) object header; variable-length
  // ones would live in the global heap, which carries no checksum.
  hdf5::Handle type = hdf5::Datatype(H5Tcopy(H5T_C_S1));
  H5Tset_size(type.get(), value.size() + 1);
  H5Tset_strpad(type.get(), H5T_STR_NULLTERM);
  H5Tset_cset(type.get(), H5T_CSET_UTF8);
  hdf5::Handle space = hdf5::Dataspace(H5Screate(H5S_SCALAR));
  hdf5::Handle attr =
      hdf5::Attribute(H5Acreate2(obj->get(), name.c_str(), type.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT));
  if (!attr.valid() || H5Awrite(attr.get(), type.get(), value.c_str()) < 0)
    return InputError(state_->target + ": cannot write attribute " + name + " of " + object_path);
  return {};
}

Expected<int> RecordingWriter::AddSignal(const std::string& dataset_path, long long rows,
                                         const std::vector<std::string>& axes, const std::string& units,
                                         bool as_vector) {
  if (axes.empty()) return InputError(dataset_path + ": a signal needs axes");
  // Never a file the reader refuses (lib/recording.h).
  if (axes.size() > kMaxAxes)
    return InputError(dataset_path + ": " + std::to_string(axes.size()) + " axes; a recording holds at most " +
                      std::to_string(kMaxAxes));
  for (const std::string* text : {&units, &dataset_path})
    if (text->size() > kMaxTextAttributeBytes || !IsValidUtf8(*text))
      return InputError(dataset_path.substr(0, 64) + ": a name or units of " + std::to_string(text->size()) + " bytes" +
                        (IsValidUtf8(*text) ? "" : " (not UTF-8)") + "; at most " +
                        std::to_string(kMaxTextAttributeBytes) + " bytes of UTF-8");
  std::size_t axes_bytes = 0;
  for (const std::string& axis : axes) {
    axes_bytes += axis.size() + 1;
    if (!IsValidUtf8(axis)) return InputError(dataset_path + ": an axis name that is not UTF-8");
  }
  if (axes_bytes > kMaxTextAttributeBytes)
    return InputError(dataset_path + ": axis names of " + std::to_string(axes_bytes) + " bytes; at most " +
                      std::to_string(kMaxTextAttributeBytes) + " together");
  State::Signal signal;
  signal.axes = axes.size();
  signal.rows = rows;
  signal.as_vector = as_vector && axes.size() == 1;
  signal.path = dataset_path;
  const int rank = signal.as_vector ? 1 : 2;
  // rows <= 0: length unknown (streamed import); the dataset grows with each write.
  const bool extendible = rows <= 0;
  signal.rows = extendible ? -1 : rows;
  const std::array<hsize_t, 2> dims{extendible ? 0 : static_cast<hsize_t>(rows), signal.axes};
  const std::array<hsize_t, 2> max_dims{extendible ? H5S_UNLIMITED : dims[0], signal.axes};
  const std::array<hsize_t, 2> chunk{extendible ? kChunkRows : std::min<hsize_t>(kChunkRows, dims[0]), signal.axes};
  hdf5::Handle space = hdf5::Dataspace(H5Screate_simple(rank, dims.data(), max_dims.data()));
  hdf5::Handle dcpl = hdf5::Plist(H5Pcreate(H5P_DATASET_CREATE));
  H5Pset_chunk(dcpl.get(), rank, chunk.data());
  // A Fletcher-32 checksum per chunk: HDF5 verifies it on every read, so a
  // flipped bit in the samples fails the read instead of changing a result.
  H5Pset_fletcher32(dcpl.get());
  hdf5::Handle lcpl = hdf5::Plist(H5Pcreate(H5P_LINK_CREATE));
  H5Pset_create_intermediate_group(lcpl.get(), 1);
  signal.dataset = hdf5::Dataset(H5Dcreate2(state_->file.get(), dataset_path.c_str(), H5T_IEEE_F64LE, space.get(),
                                            lcpl.get(), dcpl.get(), H5P_DEFAULT));
  if (!signal.dataset.valid()) return InputError(state_->target + ": cannot create dataset " + dataset_path);
  state_->signals.push_back(std::move(signal));
  if (!units.empty())
    if (auto ok = SetAttribute(dataset_path, "units", units); !ok) return std::unexpected(ok.error());
  std::string axes_text;
  for (const auto& a : axes) axes_text += (axes_text.empty() ? "" : ",") + a;
  if (auto ok = SetAttribute(dataset_path, "axes", axes_text); !ok) return std::unexpected(ok.error());
  return static_cast<int>(state_->signals.size() - 1);
}

Status RecordingWriter::WriteRows(int index, long long first_row, std::span<const double> values) {
  State::Signal& s = state_->signals.at(static_cast<std::size_t>(index));
  const hsize_t rows = values.size() / s.axes;
  if (rows == 0) return {};
  const long long end_row = first_row + static_cast<long long>(rows);
  if (first_row < 0 || (s.rows >= 0 && end_row > s.rows))
    return InputError(state_->target + ": write beyond the dataset");
  if (s.rows < 0) {
    const std::array<hsize_t, 2> extent{static_cast<hsize_t>(end_row), s.axes};
    hdf5::Handle current = hdf5::Dataspace(H5Dget_space(s.dataset.get()));
    hsize_t now[2] = {0, 0};
    H5Sget_simple_extent_dims(current.get(), now, nullptr);
    if (now[0] < extent[0] && H5Dset_extent(s.dataset.get(), extent.data()) < 0)
      return InputError(state_->target + ": cannot extend the dataset");
  }
  hdf5::Handle file_space = hdf5::Dataspace(H5Dget_space(s.dataset.get()));
  const std::array<hsize_t, 2> offs{static_cast<hsize_t>(first_row), 0};
  const std::array<hsize_t, 2> cnt{rows, s.axes};
  H5Sselect_hyperslab(file_space.get(), H5S_SELECT_SET, offs.data(), nullptr, cnt.data(), nullptr);
  hdf5::Handle mem_space = hdf5::Dataspace(H5Screate_simple(s.as_vector ? 1 : 2, cnt.data(), nullptr));
  if (H5Dwrite(s.dataset.get(), H5T_NATIVE_DOUBLE, mem_space.get(), file_space.get(), H5P_DEFAULT, values.data()) < 0)
    return InputError(state_->target + ": write failed (disk full?)");
  return {};
}

Status RecordingWriter::Commit() {
  // A signal of unknown length (rows <= 0 at AddSignal) that got no row would
  // be a dataset the reader refuses ("zero samples"): never published.
  for (const State::Signal& s : state_->signals) {
    hdf5::Handle space = hdf5::Dataspace(H5Dget_space(s.dataset.get()));
    hsize_t now[2] = {0, 0};
    H5Sget_simple_extent_dims(space.get(), now, nullptr);
    if (now[0] == 0)
      return InputError(state_->target + ": " + s.path + " has zero samples; a recording holds at least one");
  }
  state_->signals.clear();
  const bool flushed = H5Fflush(state_->file.get(), H5F_SCOPE_GLOBAL) >= 0;
  const bool closed = H5Fclose(state_->file.get()) >= 0;
  // The identifier is gone either way; never close it a second time.
  state_->file = hdf5::Handle();
  if (!flushed || !closed) return InputError(state_->target + ": flush failed (disk full?)");
  if (auto moved = MoveFileAtomically(state_->temp, state_->target, state_->overwrite ? Replace::kYes : Replace::kNo);
      !moved)
    return moved;
  state_->committed = true;
  state_->registered.Release();
  return {};
}

}  // namespace sn
