// Reading recordings (docs/formats.md, Recordings) with the HDF5 C API.
#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <mutex>
#include <string>
#include <vector>

#include "lib/hdf5_direct_chunks.h"
#include "lib/hdf5_handle.h"
#include "lib/message_text.h"
#include "lib/recording.h"
#include "lib/sample_rate.h"
#include "lib/upstream_parse_guard.h"

namespace sn {
namespace hdf5 {
void PrepareThread() {
  // HDF5's exit handler closes what is still open, and crashes on a file whose
  // flush failed (a full disk): every identifier is closed by its Handle, so
  // the handler is not needed. Effective only before the library starts.
  static std::once_flag once;
  std::call_once(once, [] { H5dont_atexit(); });
  // The error stack and its printing are per thread in thread-safe HDF5: every
  // thread that calls the library silences it for itself.
  thread_local bool silenced = false;
  if (!silenced) {
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
    silenced = true;
  }
}
}  // namespace hdf5

namespace {

using hdf5::Handle;

constexpr hsize_t kBlockElements = 1u << 20;  // read block: 8 MiB of float64

std::string Fmt(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.10g", v);
  return buf;
}

// --- attributes --------------------------------------------------------------

bool HasAttribute(hid_t object, const char* name) { return H5Aexists(object, name) > 0; }

std::optional<double> ReadNumericAttribute(hid_t object, const char* name) {
  if (!HasAttribute(object, name)) return std::nullopt;
  Handle attr = hdf5::Attribute(H5Aopen(object, name, H5P_DEFAULT));
  if (!attr.valid()) return std::nullopt;
  Handle type = hdf5::Datatype(H5Aget_type(attr.get()));
  const H5T_class_t cls = H5Tget_class(type.get());
  if (cls != H5T_FLOAT && cls != H5T_INTEGER) return std::nullopt;
  // One number: an array is not a rate or a scale, whatever its first element.
  Handle space = hdf5::Dataspace(H5Aget_space(attr.get()));
  if (H5Sget_simple_extent_npoints(space.get()) != 1) return std::nullopt;
  double value = 0.0;
  if (H5Aread(attr.get(), H5T_NATIVE_DOUBLE, &value) < 0) return std::nullopt;
  return value;
}

std::optional<std::string> ReadStringAttribute(hid_t object, const char* name) {
  if (!HasAttribute(object, name)) return std::nullopt;
  Handle attr = hdf5::Attribute(H5Aopen(object, name, H5P_DEFAULT));
  if (!attr.valid()) return std::nullopt;
  Handle type = hdf5::Datatype(H5Aget_type(attr.get()));
  if (H5Tget_class(type.get()) != H5T_STRING) return std::nullopt;
  Handle space = hdf5::Dataspace(H5Aget_space(attr.get()));
  if (H5Sget_simple_extent_npoints(space.get()) != 1) return std::nullopt;
  if (H5Tis_variable_str(type.get()) > 0) {
    Handle mem = hdf5::Datatype(H5Tcopy(H5T_C_S1));
    H5Tset_size(mem.get(), H5T_VARIABLE);
    H5Tset_cset(mem.get(), H5Tget_cset(type.get()));
    char* value = nullptr;
    if (H5Aread(attr.get(), mem.get(), &value) < 0 || value == nullptr) return std::nullopt;
    std::string out(value);
    H5free_memory(value);
    return out;
  }
  const std::size_t size = H5Tget_size(type.get());
  std::string out(size, '\0');
  // The memory type has the file's character set: HDF5 does not convert
  // between ASCII and UTF-8 strings.
  Handle mem = hdf5::Datatype(H5Tcopy(H5T_C_S1));
  H5Tset_size(mem.get(), size);
  H5Tset_cset(mem.get(), H5Tget_cset(type.get()));
  if (H5Aread(attr.get(), mem.get(), out.data()) < 0) return std::nullopt;
  out.resize(std::strlen(out.c_str()));  // fixed-length strings may be NUL padded
  while (!out.empty() && out.back() == ' ') out.pop_back();
  return out;
}

// A text attribute of a signal (units, axes, layout), refused when implausibly long.
Expected<std::optional<std::string>> ReadTextAttribute(hid_t object, const char* name, const std::string& where) {
  if (!HasAttribute(object, name)) return std::optional<std::string>();
  Handle attr = hdf5::Attribute(H5Aopen(object, name, H5P_DEFAULT));
  if (!attr.valid()) return InputError(where + ": cannot read attribute " + name + " (corrupted file?)");
  Handle type = hdf5::Datatype(H5Aget_type(attr.get()));
  // A fixed-length string is refused before it is read; a variable-length one
  // (whose size only reading tells) right after.
  const bool fixed = H5Tget_class(type.get()) == H5T_STRING && H5Tis_variable_str(type.get()) <= 0;
  const std::size_t bytes = fixed ? H5Tget_size(type.get()) : 0;
  if (bytes > kMaxTextAttributeBytes)
    return InputError(where + ": attribute " + name + " holds " + std::to_string(bytes) + " bytes; at most " +
                      std::to_string(kMaxTextAttributeBytes) + " are accepted");
  auto text = ReadStringAttribute(object, name);
  if (text && text->size() > kMaxTextAttributeBytes)
    return InputError(where + ": attribute " + name + " holds " + std::to_string(text->size()) + " bytes; at most " +
                      std::to_string(kMaxTextAttributeBytes) + " are accepted");
  // Names and units go into JSON, YAML and the report, which take UTF-8 only.
  if (text && !IsValidUtf8(*text)) return InputError(where + ": attribute " + name + " is not UTF-8 text");
  return text;
}

std::vector<std::string> SplitAxes(const std::string& text) {
  std::vector<std::string> out;
  std::string current;
  for (char c : text) {
    if (c == ',') {
      out.push_back(current);
      current.clear();
    } else if (c != ' ') {
      current += c;
    }
  }
  out.push_back(current);
  return out;
}

std::string ParentPath(const std::string& path) {
  const auto slash = path.rfind('/');
  return slash == 0 || slash == std::string::npos ? "/" : path.substr(0, slash);
}

std::string TypeName(hid_t type) {
  const H5T_class_t cls = H5Tget_class(type);
  const std::size_t size = H5Tget_size(type);
  if (cls == H5T_FLOAT) return size == 4 ? "float32" : size == 8 ? "float64" : "float" + std::to_string(8 * size);
  if (cls == H5T_INTEGER) {
    const bool is_signed = H5Tget_sign(type) == H5T_SGN_2;
    return std::string(is_signed ? "int" : "uint") + std::to_string(8 * size);
  }
  if (cls == H5T_STRING) return "string";
  if (cls == H5T_COMPOUND) return "compound";
  return "non-numeric";
}

// --- discovery ----------------------------------------------------------------

struct Visit {
  std::vector<std::string> datasets;
};

herr_t CollectDataset(hid_t, const char* name, const H5O_info_t* info, void* data) {
  if (info->type == H5O_TYPE_DATASET) static_cast<Visit*>(data)->datasets.push_back(std::string("/") + name);
  return 0;
}

bool Exists(hid_t file, const std::string& path) {
  // H5Lexists needs every intermediate link to exist; walk the components.
  std::string partial;
  std::size_t start = 1;
  while (start <= path.size()) {
    const std::size_t end = std::min(path.find('/', start), path.size());
    partial.push_back('/');
    partial.append(path, start, end - start);
    if (H5Lexists(file, partial.c_str(), H5P_DEFAULT) <= 0) return false;
    start = end + 1;
  }
  return !partial.empty();
}

// --- time dataset -------------------------------------------------------------

Status CheckStoredSize(hid_t ds, const std::string& where, const std::string& shape, double declared_bytes,
                       bool compressed, std::uint64_t file_size_bytes);

// A dataset's layout and filters: "chunked, deflate level 9, shuffle"; whether a
// filter shrinks the data (anything but shuffle and Fletcher-32) and whether
// each chunk carries a Fletcher-32 checksum.
struct StorageFilters {
  std::string text;
  bool compressed = false;
  bool checksummed = false;
};

StorageFilters DescribeStorage(hid_t ds) {
  StorageFilters out;
  Handle plist = hdf5::Plist(H5Dget_create_plist(ds));
  const H5D_layout_t layout = H5Pget_layout(plist.get());
  out.text = layout == H5D_CHUNKED ? "chunked" : layout == H5D_COMPACT ? "compact" : "contiguous";
  const int filters = H5Pget_nfilters(plist.get());
  for (int i = 0; i < filters; ++i) {
    unsigned flags = 0, cd[8];
    std::size_t ncd = 8;
    char name[64] = {0};
    const H5Z_filter_t f =
        H5Pget_filter2(plist.get(), static_cast<unsigned>(i), &flags, &ncd, cd, sizeof name, name, nullptr);
    if (f == H5Z_FILTER_DEFLATE) {
      out.text += ", deflate level " + std::to_string(ncd > 0 ? cd[0] : 0);
      out.compressed = true;
    } else if (f == H5Z_FILTER_SHUFFLE) {
      out.text += ", shuffle";
    } else if (f == H5Z_FILTER_FLETCHER32) {
      out.text += ", fletcher32";
      out.checksummed = true;
    } else {
      out.text += std::string(", filter ") + name;
      out.compressed = true;
    }
  }
  return out;
}

Expected<TimestampQuality> AnalyseTime(hid_t file, const std::string& time_path, long long samples,
                                       const std::string& where, std::uint64_t file_size_bytes) {
  TimestampQuality q;
  q.present = true;
  q.path = time_path;
  Handle ds = hdf5::Dataset(H5Dopen2(file, time_path.c_str(), H5P_DEFAULT));
  if (!ds.valid()) return InputError(where + ": cannot open time dataset " + time_path);
  Handle space = hdf5::Dataspace(H5Dget_space(ds.get()));
  const int rank = H5Sget_simple_extent_ndims(space.get());
  hsize_t dims[2] = {0, 0};
  H5Sget_simple_extent_dims(space.get(), dims, nullptr);
  const long long n = rank == 1                                     ? static_cast<long long>(dims[0])
                      : rank == 2 && (dims[0] == 1 || dims[1] == 1) ? static_cast<long long>(dims[0] * dims[1])
                                                                    : -1;
  Handle type = hdf5::Datatype(H5Dget_type(ds.get()));
  const H5T_class_t cls = H5Tget_class(type.get());
  if (n < 0 || (cls != H5T_FLOAT && cls != H5T_INTEGER))
    return InputError(where + ": time dataset " + time_path + " must be a numeric vector");
  if (n != samples)
    return InputError(where + ": time dataset " + time_path + " has " + std::to_string(n) + " samples, the signal " +
                      std::to_string(samples));
  if (n < 2) return q;
  {
    const StorageFilters filters = DescribeStorage(ds.get());
    const double declared = static_cast<double>(n) * static_cast<double>(H5Tget_size(type.get()));
    if (auto ok = CheckStoredSize(ds.get(), where + ": " + time_path, "(" + std::to_string(n) + ")", declared,
                                  filters.compressed, file_size_bytes);
        !ok)
      return std::unexpected(ok.error());
  }
  // Stream the time stamps block by block; keep a thinned copy of the steps for the median.
  std::vector<double> block;
  std::vector<double> thinned;
  const long long thin = std::max<long long>(1, n / 1000000);
  double previous = 0.0;
  bool have_previous = false;
  double max_step = -INFINITY;
  for (long long start = 0; start < n; start += static_cast<long long>(kBlockElements)) {
    const hsize_t count = std::min<hsize_t>(kBlockElements, static_cast<hsize_t>(n - start));
    block.resize(count);
    Handle file_space = hdf5::Dataspace(H5Dget_space(ds.get()));
    hsize_t offs[2] = {0, 0}, cnt[2] = {1, 1};
    if (rank == 1) {
      offs[0] = static_cast<hsize_t>(start);
      cnt[0] = count;
    } else if (dims[0] == 1) {
      offs[1] = static_cast<hsize_t>(start);
      cnt[1] = count;
    } else {
      offs[0] = static_cast<hsize_t>(start);
      cnt[0] = count;
    }
    H5Sselect_hyperslab(file_space.get(), H5S_SELECT_SET, offs, nullptr, cnt, nullptr);
    Handle mem_space = hdf5::Dataspace(H5Screate_simple(1, &count, nullptr));
    if (H5Dread(ds.get(), H5T_NATIVE_DOUBLE, mem_space.get(), file_space.get(), H5P_DEFAULT, block.data()) < 0)
      return InputError(where + ": cannot read time dataset " + time_path + " (corrupted file?)");
    for (hsize_t i = 0; i < count; ++i) {
      const double t = block[i];
      const long long index = start + static_cast<long long>(i);
      if (!std::isfinite(t))
        return InputError(where + ": time dataset " + time_path + " has a non-finite value at index " +
                          std::to_string(index));
      if (have_previous) {
        const double dt = t - previous;
        if (dt == 0.0) {
          if (q.duplicates++ == 0) q.first_duplicate = index;
        } else if (dt < 0.0) {
          if (q.out_of_order++ == 0) q.first_out_of_order = index;
        } else if (index % thin == 0) {
          thinned.push_back(dt);
        }
        max_step = std::max(max_step, dt);
      }
      previous = t;
      have_previous = true;
    }
  }
  if (thinned.empty()) return q;
  std::nth_element(thinned.begin(), thinned.begin() + thinned.size() / 2, thinned.end());
  q.nominal_period_s = thinned[thinned.size() / 2];
  q.max_step_s = max_step;
  // Gaps and jitter are relative to the median step, known only now: a second
  // streaming pass counts them exactly.
  have_previous = false;
  double jitter_sum = 0.0;
  long double step_sum = 0.0L;
  long long jitter_count = 0;
  for (long long start = 0; start < n; start += static_cast<long long>(kBlockElements)) {
    const hsize_t count = std::min<hsize_t>(kBlockElements, static_cast<hsize_t>(n - start));
    block.resize(count);
    Handle file_space = hdf5::Dataspace(H5Dget_space(ds.get()));
    hsize_t offs[2] = {0, 0}, cnt[2] = {1, 1};
    if (rank == 1 || dims[0] != 1) {
      offs[0] = static_cast<hsize_t>(start);
      cnt[0] = count;
    } else {
      offs[1] = static_cast<hsize_t>(start);
      cnt[1] = count;
    }
    H5Sselect_hyperslab(file_space.get(), H5S_SELECT_SET, offs, nullptr, cnt, nullptr);
    Handle mem_space = hdf5::Dataspace(H5Screate_simple(1, &count, nullptr));
    if (H5Dread(ds.get(), H5T_NATIVE_DOUBLE, mem_space.get(), file_space.get(), H5P_DEFAULT, block.data()) < 0)
      return InputError(where + ": cannot read time dataset " + time_path);
    for (hsize_t i = 0; i < count; ++i) {
      const long long index = start + static_cast<long long>(i);
      if (have_previous) {
        const double dt = block[i] - previous;
        if (dt > 1.5 * q.nominal_period_s) {
          if (q.gaps++ == 0) q.first_gap = index;
        } else if (dt > 0.0) {
          const double d = dt - q.nominal_period_s;
          jitter_sum += d * d;
          step_sum += dt;
          ++jitter_count;
        }
      }
      previous = block[i];
      have_previous = true;
    }
  }
  q.jitter_rms_s = jitter_count > 0 ? std::sqrt(jitter_sum / static_cast<double>(jitter_count)) : 0.0;
  q.mean_period_s = jitter_count > 0 ? static_cast<double>(step_sum / static_cast<long double>(jitter_count)) : 0.0;
  return q;
}

// --- one signal ------------------------------------------------------------------

Status CheckTimeQuality(const SignalInfo& s, const std::string& file_path, bool allow_gaps);

std::string ShapeText(const hsize_t* dims, int rank) {
  std::string s = "(";
  for (int i = 0; i < rank; ++i) s += (i ? ", " : "") + std::to_string(dims[i]);
  return s + ")";
}

// A dataset's declared size must be stored in the file, unless a filter may
// legitimately shrink it (compression), in which case it must at least be
// within what deflate can reach (about 1000:1).
Status CheckStoredSize(hid_t ds, const std::string& where, const std::string& shape, double declared_bytes,
                       bool compressed, std::uint64_t file_size_bytes) {
  const double stored = static_cast<double>(H5Dget_storage_size(ds));
  const std::string declared = shape + " of " + Fmt(declared_bytes) + " bytes";
  if (stored <= 0.0)
    return InputError(where + ": dataset declares " + declared + " but stores no data (never written)");
  if (!compressed && stored < declared_bytes)
    return InputError(where + ": dataset declares " + declared + " but the file stores " + Fmt(stored) +
                      " bytes of it (sparse or truncated)");
  if (compressed && stored * 1100.0 < declared_bytes)
    return InputError(where + ": dataset declares " + declared + " but stores only " + Fmt(stored) +
                      " compressed bytes, more than deflate can reach (sparse or corrupted)");
  const haddr_t offset = H5Dget_offset(ds);  // contiguous layout only
  if (offset != HADDR_UNDEF && static_cast<double>(offset) + stored > static_cast<double>(file_size_bytes))
    return InputError(where + ": the file ends before the dataset's data (truncated file)");
  return {};
}

Expected<SignalInfo> InspectSignal(hid_t file, const std::string& file_path, const std::string& path,
                                   const RecordingOptions& options, std::uint64_t file_size_bytes) {
  const std::string where = file_path + ": " + path;
  if (!IsValidUtf8(path)) return InputError(where + ": the dataset's name is not UTF-8 text");
  SignalInfo info;
  info.path = path;
  info.name = path.substr(path.rfind('/') + 1);
  Handle ds = hdf5::Dataset(H5Dopen2(file, path.c_str(), H5P_DEFAULT));
  if (!ds.valid()) return InputError(where + ": cannot open dataset (corrupted file?)");
  Handle type = hdf5::Datatype(H5Dget_type(ds.get()));
  info.element_type = TypeName(type.get());
  const H5T_class_t cls = H5Tget_class(type.get());
  if (cls != H5T_FLOAT && cls != H5T_INTEGER)
    return InputError(where + ": dataset of " + info.element_type + " values; expected float or integer samples");
  info.is_integer = cls == H5T_INTEGER;
  Handle space = hdf5::Dataspace(H5Dget_space(ds.get()));
  const int rank = H5Sget_simple_extent_ndims(space.get());
  if (rank < 1 || rank > 2)
    return InputError(where + ": dataset has rank " + std::to_string(rank) + ", expected (N), (N,k) or (k,N)");
  hsize_t dims[2] = {0, 0};
  H5Sget_simple_extent_dims(space.get(), dims, nullptr);
  info.shape.assign(dims, dims + rank);
  const std::string shape = ShapeText(dims, rank);
  std::size_t k = 1;
  if (rank == 1) {
    info.samples = static_cast<long long>(dims[0]);
  } else {
    auto layout = ReadTextAttribute(ds.get(), "layout", where);
    if (!layout) return std::unexpected(layout.error());
    info.axes_first = (*layout && **layout == "axes_first") || (dims[0] <= kMaxAxes && dims[1] > dims[0]);
    k = info.axes_first ? dims[0] : dims[1];
    info.samples = static_cast<long long>(info.axes_first ? dims[1] : dims[0]);
    if (k > kMaxAxes)
      return InputError(where + ": dataset of shape " + shape + " has no dimension of at most " +
                        std::to_string(kMaxAxes) + " axes; expected (N), (N,k) or (k,N) with k <= 16");
  }
  if (info.samples == 0 || k == 0) return InputError(where + ": dataset of shape " + shape + " has zero samples");
  if (info.samples < 0 || dims[0] > (hsize_t{1} << 62) / std::max<hsize_t>(1, rank == 2 ? dims[1] : 1))
    return InputError(where + ": dataset of shape " + shape + " is beyond any file (corrupted?)");

  // Integer counts need their scale (docs/formats.md, Recordings).
  for (const char* numeric : {"scale_factor", "offset", "sample_rate_hz"}) {
    if (HasAttribute(ds.get(), numeric) && !ReadNumericAttribute(ds.get(), numeric))
      return InputError(where + ": attribute " + numeric + " is not a single number");
  }
  if (info.is_integer) {
    const auto scale = ReadNumericAttribute(ds.get(), "scale_factor");
    if (!scale) return InputError(where + ": integer dataset without a scale_factor attribute");
    if (!std::isfinite(*scale) || *scale == 0.0)
      return InputError(where + ": scale_factor = " + Fmt(*scale) + "; required finite and non-zero");
    info.scale_factor = *scale;
    info.offset = ReadNumericAttribute(ds.get(), "offset").value_or(0.0);
    if (!std::isfinite(info.offset)) return InputError(where + ": offset = " + Fmt(info.offset) + "; required finite");
  } else {
    // Floats may carry them too; apply when present.
    info.scale_factor = ReadNumericAttribute(ds.get(), "scale_factor").value_or(1.0);
    info.offset = ReadNumericAttribute(ds.get(), "offset").value_or(0.0);
  }

  // Axis names.
  auto axes_text = ReadTextAttribute(ds.get(), "axes", where);
  if (!axes_text) return std::unexpected(axes_text.error());
  if (const auto& axes = *axes_text) {
    info.axes = SplitAxes(*axes);
    if (info.axes.size() != k)
      return InputError(where + ": attribute axes = \"" + axes->substr(0, 60) + "\" names " +
                        std::to_string(info.axes.size()) + " axes, the dataset has " + std::to_string(k));
  } else {
    static const char* kDefault[] = {"x", "y", "z"};
    for (std::size_t i = 0; i < k; ++i) info.axes.push_back(i < 3 ? kDefault[i] : "a" + std::to_string(i));
    if (rank == 1) info.axes = {"x"};
  }
  auto units = ReadTextAttribute(ds.get(), "units", where);
  if (!units) return std::unexpected(units.error());
  info.units = units->value_or("");

  // Storage.
  const StorageFilters storage = DescribeStorage(ds.get());
  info.storage = storage.text;
  info.compressed = storage.compressed;
  info.checksummed = storage.checksummed;
  const double declared_bytes =
      static_cast<double>(info.samples) * static_cast<double>(k) * static_cast<double>(H5Tget_size(type.get()));
  if (auto stored = CheckStoredSize(ds.get(), where, shape, declared_bytes, info.compressed, file_size_bytes); !stored)
    return std::unexpected(stored.error());

  // Sample rate: dataset, parent group, root attribute; then a sibling `time`; then --rate.
  const std::string parent = ParentPath(path);
  std::optional<double> rate = ReadNumericAttribute(ds.get(), "sample_rate_hz");
  if (rate) info.rate_source = "attribute sample_rate_hz of " + path;
  const std::vector<std::string> holders =
      parent == "/" ? std::vector<std::string>{"/"} : std::vector<std::string>{parent, "/"};
  for (const std::string& holder : holders) {
    if (rate) break;
    Handle group = hdf5::Object(H5Oopen(file, holder.c_str(), H5P_DEFAULT));
    if (!group.valid() || !HasAttribute(group.get(), "sample_rate_hz")) continue;
    rate = ReadNumericAttribute(group.get(), "sample_rate_hz");
    if (!rate) return InputError(file_path + ": attribute sample_rate_hz of " + holder + " is not a single number");
    info.rate_source = "attribute sample_rate_hz of " + holder;
  }
  const std::string time_path = (parent == "/" ? "" : parent) + "/time";
  if (time_path != path && Exists(file, time_path)) {
    auto quality = AnalyseTime(file, time_path, info.samples, file_path, file_size_bytes);
    if (!quality) return std::unexpected(quality.error());
    info.time = *quality;
    if (info.time.mean_period_s > 0.0) info.measured_rate_hz = 1.0 / info.time.mean_period_s;
    if (rate && info.measured_rate_hz > 0.0 &&
        std::abs(info.measured_rate_hz - *rate) > kNominalRateTolerance * *rate) {
      // The stated rate is used; the stamps' disagreement is a clock error to report.
      const double relative = (info.measured_rate_hz - *rate) / *rate;
      info.rate_note = "the time stamps of " + time_path + " give " + FormatNumber(info.measured_rate_hz) + " Hz, " +
                       FormatNumber(100.0 * std::abs(relative)) + " % " + (relative < 0.0 ? "below" : "above") +
                       " the " + info.rate_source + " (" + FormatNumber(*rate) + " Hz): beyond the " +
                       FormatNumber(100.0 * kNominalRateTolerance) + " % a device clock explains";
    }
    if (!rate && info.measured_rate_hz > 0.0) {
      // The device's nominal rate when the mean step is within the tolerance of
      // a round value (lib/sample_rate.h), else the measured one, said so.
      if (const auto nominal = NominalRate(info.measured_rate_hz)) {
        rate = *nominal;
        info.rate_source = "time stamps of " + time_path + ": mean step " + FormatNumber(info.measured_rate_hz) +
                           " Hz, nominal " + FormatNumber(*nominal) + " Hz (within " +
                           FormatNumber(100.0 * kNominalRateTolerance) + " %)";
      } else {
        rate = info.measured_rate_hz;
        info.rate_source = "mean step of " + time_path;
        info.rate_note = RateErrorNote(info.measured_rate_hz);
      }
    }
  }
  if (!rate && options.rate_hz) {
    rate = *options.rate_hz;
    info.rate_source = "--rate";
  }
  if (!rate && info.time.present) {
    // A time dataset that gives no rate is not increasing: say so, not "no time".
    if (auto ok = CheckTimeQuality(info, file_path, true); !ok) return std::unexpected(ok.error());
    return InputError(where + ": time dataset " + time_path + " has no positive step, so no sample rate");
  }
  if (!rate) return InputError(where + ": no sample rate (no sample_rate_hz attribute, no time dataset, no --rate)");
  if (auto ok = CheckSampleRate(*rate, where + " (rate from " + info.rate_source + ")"); !ok)
    return std::unexpected(ok.error());
  info.sample_rate_hz = *rate;
  return info;
}

// Checks that depend on the options (so that `info` can still show the facts).
Status CheckTimeQuality(const SignalInfo& s, const std::string& file_path, bool allow_gaps) {
  const TimestampQuality& q = s.time;
  if (!q.present) return {};
  const std::string where = file_path + ": " + q.path;
  if (q.out_of_order > 0)
    return InputError(where + " is not increasing: " + std::to_string(q.out_of_order) +
                      " out-of-order samples, first at index " + std::to_string(q.first_out_of_order));
  if (q.duplicates > 0)
    return InputError(where + " is not strictly increasing: " + std::to_string(q.duplicates) +
                      " duplicate time stamps, first at index " + std::to_string(q.first_duplicate));
  if (q.gaps > 0 && !allow_gaps)
    return InputError(where + " has " + std::to_string(q.gaps) +
                      " gaps longer than 1.5 sample periods, first at index " + std::to_string(q.first_gap) +
                      " (use --allow-gaps to analyse anyway)");
  return {};
}

}  // namespace

std::optional<std::string> ReadStringAttribute(const std::string& file_path, const std::string& object_path,
                                               const std::string& name) {
  hdf5::PrepareThread();
  UpstreamParseScope parsing("libhdf5", file_path.c_str());
  Handle file = hdf5::File(H5Fopen(file_path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT));
  if (!file.valid() || !Exists(file.get(), object_path)) return std::nullopt;
  Handle object = hdf5::Object(H5Oopen(file.get(), object_path.c_str(), H5P_DEFAULT));
  if (!object.valid()) return std::nullopt;
  return ReadStringAttribute(object.get(), name.c_str());
}

Status CheckTimestamps(const RecordingInfo& recording, bool allow_gaps) {
  for (const SignalInfo& s : recording.signals)
    if (auto ok = CheckTimeQuality(s, recording.path, allow_gaps); !ok) return ok;
  return {};
}

Expected<RecordingInfo> InspectRecording(const std::string& path, const RecordingOptions& options) {
  hdf5::PrepareThread();
  UpstreamParseScope parsing("libhdf5", path.c_str());
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) return InputError(path + ": no such file");
  if (std::filesystem::is_directory(path, ec)) return InputError(path + ": is a directory, not an HDF5 file");
  RecordingInfo rec;
  rec.path = path;
  rec.file_size_bytes = std::filesystem::file_size(path, ec);
  if (H5Fis_hdf5(path.c_str()) <= 0) return InputError(path + ": not an HDF5 file");
  Handle file = hdf5::File(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT));
  if (!file.valid())
    return InputError(path + ": cannot open as HDF5 (truncated or corrupted file, or a metadata checksum mismatch)");
  {
    // Superblock version 2 and later checksum the superblock and the object headers.
    H5F_info2_t finfo;
    if (H5Fget_info2(file.get(), &finfo) >= 0) rec.metadata_checksummed = finfo.super.version >= 2;
  }

  std::vector<std::string> selected;
  if (!options.datasets.empty()) {
    for (std::string d : options.datasets) {
      if (d.empty() || d[0] != '/') d = "/" + d;
      if (!Exists(file.get(), d)) return InputError(path + ": no dataset " + d);
      H5O_info_t oinfo;
      if (H5Oget_info_by_name2(file.get(), d.c_str(), &oinfo, H5O_INFO_BASIC, H5P_DEFAULT) < 0 ||
          oinfo.type != H5O_TYPE_DATASET)
        return InputError(path + ": " + d + " is not a dataset");
      selected.push_back(d);
    }
  } else {
    for (const char* d : {"/gyro", "/accel"})
      if (Exists(file.get(), d)) selected.emplace_back(d);
    if (selected.empty()) {
      Visit visit;
      if (H5Ovisit2(file.get(), H5_INDEX_NAME, H5_ITER_INC, CollectDataset, &visit, H5O_INFO_BASIC) < 0)
        return InputError(path + ": cannot list the datasets (corrupted file?)");
      for (const std::string& d : visit.datasets) {
        if (d.rfind("/truth/", 0) == 0) continue;  // simulator truth is not a signal
        Handle ds = hdf5::Dataset(H5Dopen2(file.get(), d.c_str(), H5P_DEFAULT));
        if (!ds.valid() || !HasAttribute(ds.get(), "units")) continue;
        Handle type = hdf5::Datatype(H5Dget_type(ds.get()));
        const H5T_class_t cls = H5Tget_class(type.get());
        if (cls == H5T_FLOAT || cls == H5T_INTEGER) selected.push_back(d);
      }
    }
    if (selected.empty())
      return InputError(path +
                        ": no signal found (no /gyro or /accel, and no numeric dataset with a units attribute); "
                        "use --dataset PATH");
  }
  for (const std::string& d : selected) {
    auto signal = InspectSignal(file.get(), path, d, options, rec.file_size_bytes);
    if (!signal) return std::unexpected(signal.error());
    rec.signals.push_back(std::move(*signal));
  }
  if (options.check_timestamps)
    if (auto ok = CheckTimestamps(rec, options.allow_gaps); !ok) return std::unexpected(ok.error());
  return rec;
}

Expected<SampleScan> ReadChannel(const RecordingInfo& recording, const SignalInfo& signal, int axis,
                                 SampleBuffer& out) {
  hdf5::PrepareThread();
  UpstreamParseScope parsing("libhdf5", recording.path.c_str());
  const std::string where = recording.path + ": " + signal.path + " axis " +
                            (axis >= 0 && axis < signal.axis_count() ? signal.axes[axis] : std::to_string(axis));
  if (axis < 0 || axis >= signal.axis_count()) return InputError(where + ": no such axis");
  Handle file = hdf5::File(H5Fopen(recording.path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT));
  if (!file.valid()) return InputError(recording.path + ": cannot open as HDF5 (truncated or corrupted file)");
  // A chunk cache that holds a whole read block, so blocks that straddle chunk
  // boundaries do not decode (or fetch) a chunk twice.
  Handle dapl = hdf5::Plist(H5Pcreate(H5P_DATASET_ACCESS));
  H5Pset_chunk_cache(dapl.get(), 521, std::size_t{64} << 20, 1.0);
  Handle ds = hdf5::Dataset(H5Dopen2(file.get(), signal.path.c_str(), dapl.get()));
  if (!ds.valid()) return InputError(where + ": cannot open dataset");
  const auto n = static_cast<hsize_t>(signal.samples);
  hsize_t chunk_rows = 0;  // rows per stored chunk along the sample axis (0: contiguous)
  {
    Handle dcpl = hdf5::Plist(H5Dget_create_plist(ds.get()));
    hsize_t chunk[2] = {0, 0};
    if (H5Pget_layout(dcpl.get()) == H5D_CHUNKED && H5Pget_chunk(dcpl.get(), 2, chunk) > 0)
      chunk_rows = signal.shape.size() == 2 && signal.axes_first ? chunk[1] : chunk[0];
  }
  out.Resize(static_cast<std::size_t>(n));
  const std::size_t k = static_cast<std::size_t>(signal.axis_count());
  const int rank = static_cast<int>(signal.shape.size());
  std::vector<double> interleaved;
  Handle file_space = hdf5::Dataspace(H5Dget_space(ds.get()));
  // Rows per block: whole rows of (N,k) data so that reads are contiguous; the
  // wanted column is then gathered from the small block buffer.
  hsize_t rows_per_block =
      (rank == 2 && !signal.axes_first) ? std::max<hsize_t>(1, kBlockElements / k) : kBlockElements;
  if (chunk_rows > 0 && chunk_rows <= rows_per_block) rows_per_block -= rows_per_block % chunk_rows;  // whole chunks
  // Rows [first, first + rows) of the axis into out, through the library's
  // filter pipeline (H5Dread).
  const auto read_rows = [&](hsize_t first, hsize_t rows) -> Status {
    for (hsize_t start = first; start < first + rows; start += rows_per_block) {
      const hsize_t count = std::min(rows_per_block, first + rows - start);
      hsize_t offs[2] = {0, 0}, cnt[2] = {0, 0};
      double* target = out.data() + start;
      hsize_t mem_count = count;
      if (rank == 1) {
        offs[0] = start;
        cnt[0] = count;
      } else if (signal.axes_first) {
        offs[0] = static_cast<hsize_t>(axis);
        offs[1] = start;
        cnt[0] = 1;
        cnt[1] = count;
      } else {
        offs[0] = start;
        cnt[0] = count;
        cnt[1] = k;
        mem_count = count * k;
        if (k > 1) {
          interleaved.resize(static_cast<std::size_t>(mem_count));
          target = interleaved.data();
        }
      }
      if (H5Sselect_hyperslab(file_space.get(), H5S_SELECT_SET, offs, nullptr, cnt, nullptr) < 0)
        return InputError(where + ": bad selection");
      // The memory space has the selection's own shape, so HDF5 copies whole
      // contiguous runs instead of iterating a shape-changing selection.
      Handle mem_space = rank == 1 ? hdf5::Dataspace(H5Screate_simple(1, &mem_count, nullptr))
                                   : hdf5::Dataspace(H5Screate_simple(2, cnt, nullptr));
      if (H5Dread(ds.get(), H5T_NATIVE_DOUBLE, mem_space.get(), file_space.get(), H5P_DEFAULT, target) < 0)
        return InputError(where + ": read failed at sample " + std::to_string(start) +
                          (signal.checksummed
                               ? " (Fletcher-32 checksum mismatch or corrupted file: the data are damaged)"
                               : " (truncated or corrupted file)"));
      if (target != out.data() + start) {
        double* dst = out.data() + start;
        for (hsize_t i = 0; i < count; ++i) dst[i] = interleaved[i * k + static_cast<std::size_t>(axis)];
      }
    }
    return {};
  };
  // Chunks of float64 under a Fletcher-32 checksum are read straight
  // into place (lib/hdf5_direct_chunks.h); what that leaves, and every other
  // layout, goes through H5Dread.
  const auto direct = hdf5::DirectChunkLayoutOf(ds.get());
  if (direct && direct->rows == n && (rank == 1 || !signal.axes_first)) {
    out.Resize(static_cast<std::size_t>(n) + 1);  // room for the last chunk's checksum
    out.Resize(static_cast<std::size_t>(n));
    for (const hdf5::RowSpan& rows :
         hdf5::ReadColumnDirect(ds.get(), *direct, rank == 1 ? 0 : static_cast<hsize_t>(axis), 0, n, out.data(), true))
      if (auto ok = read_rows(rows.first, rows.count); !ok) return std::unexpected(ok.error());
  } else if (auto ok = read_rows(0, n); !ok) {
    return std::unexpected(ok.error());
  }
  SampleScan scan;
  double* v = out.data();
  const double scale = signal.scale_factor, offset = signal.offset;
  const bool convert = scale != 1.0 || offset != 0.0;
  long long nonfinite = 0;
  for (hsize_t i = 0; i < n; ++i) {
    if (convert) v[i] = offset + scale * v[i];
    nonfinite += !std::isfinite(v[i]);
  }
  if (nonfinite > 0) {
    for (hsize_t i = 0; i < n; ++i) {
      if (std::isnan(v[i])) {
        if (scan.nan_count++ == 0) scan.first_nan = static_cast<long long>(i);
      } else if (std::isinf(v[i])) {
        if (scan.inf_count++ == 0) scan.first_inf = static_cast<long long>(i);
      }
    }
  }
  return scan;
}

Status ReadFiniteChannel(const RecordingInfo& recording, const SignalInfo& signal, int axis, SampleBuffer& out) {
  auto scan = ReadChannel(recording, signal, axis, out);
  if (!scan) return std::unexpected(scan.error());
  if (scan->AllFinite()) return {};
  std::string what;
  if (scan->nan_count > 0)
    what = std::to_string(scan->nan_count) + " NaN samples, first at index " + std::to_string(scan->first_nan);
  if (scan->inf_count > 0)
    what += (what.empty() ? "" : "; ") + std::to_string(scan->inf_count) + " Inf samples, first at index " +
            std::to_string(scan->first_inf);
  return InputError(recording.path + ": " + signal.path + " axis " + signal.axes[axis] + ": " + what);
}

}  // namespace sn
