#include "lib/hdf5_direct_chunks.h"

#include <algorithm>
#include <bit>
#include <cerrno>
#include <cstring>

#include <unistd.h>

#include "lib/hdf5_handle.h"

namespace sn::hdf5 {

std::uint32_t Fletcher32(const unsigned char* data, std::size_t bytes) {
  // HDF5 adds the words one by one (sum1 += w; sum2 += sum1), folding both
  // sums as (s & 0xffff) + (s >> 16) every 360 words and twice at the end. A
  // fold keeps the sum modulo 65535 and keeps a nonzero sum nonzero, so each
  // result is 0 when every word is 0 and otherwise the sum modulo 65535 with
  // 65535 in place of 0. Over L words sum2 = sum_i (L - i) w_i, taken here in
  // blocks of 64 words as (L - i0) A - B with A = sum w_j, B = sum j w_j
  // (at most 2^22 and 2^28: exact in 32 bits, and a loop the compiler
  // vectorises).
  constexpr std::uint64_t kMod = 65535;
  constexpr std::size_t kBlock = 64;
  const std::size_t words = bytes / 2;
  std::uint64_t s1 = 0, s2 = 0;
  bool any = false;
  for (std::size_t i0 = 0; i0 < words; i0 += kBlock) {
    const std::size_t len = std::min(kBlock, words - i0);
    const unsigned char* p = data + 2 * i0;
    std::uint32_t a = 0, b = 0;
    for (std::size_t j = 0; j < len; ++j) {
      const std::uint32_t w = (std::uint32_t{p[2 * j]} << 8) | std::uint32_t{p[2 * j + 1]};
      a += w;
      b += static_cast<std::uint32_t>(j) * w;
    }
    any = any || a != 0;
    s1 = (s1 + a) % kMod;
    const std::uint64_t weight = (words - i0) % kMod;
    s2 = (s2 + (weight * a) % kMod + kMod - b % kMod) % kMod;
  }
  const auto folded = [any](std::uint64_t s) { return static_cast<std::uint32_t>(any ? (s == 0 ? kMod : s) : 0); };
  return (folded(s2) << 16) | folded(s1);
}

std::optional<DirectChunkLayout> DirectChunkLayoutOf(hid_t dataset) {
  if constexpr (std::endian::native != std::endian::little) return std::nullopt;
  Handle dcpl = Plist(H5Dget_create_plist(dataset));
  if (!dcpl.valid() || H5Pget_layout(dcpl.get()) != H5D_CHUNKED || H5Pget_nfilters(dcpl.get()) != 1)
    return std::nullopt;
  unsigned flags = 0, config = 0;
  std::size_t values = 0;
  char name[64];
  if (H5Pget_filter2(dcpl.get(), 0, &flags, &values, nullptr, sizeof name, name, &config) != H5Z_FILTER_FLETCHER32)
    return std::nullopt;
  DirectChunkLayout layout;
  Handle type = Datatype(H5Dget_type(dataset));
  if (!type.valid() || H5Tequal(type.get(), H5T_IEEE_F64LE) <= 0) return std::nullopt;
  Handle space = Dataspace(H5Dget_space(dataset));
  const int rank = H5Sget_simple_extent_ndims(space.get());
  if (rank != 1 && rank != 2) return std::nullopt;
  hsize_t dims[2] = {0, 1}, chunk[2] = {0, 1};
  if (H5Sget_simple_extent_dims(space.get(), dims, nullptr) != rank || H5Pget_chunk(dcpl.get(), rank, chunk) != rank)
    return std::nullopt;
  // Whole rows per chunk, and chunks a read can hold (at most 1 GiB).
  if (chunk[0] == 0 || chunk[1] != dims[1] || dims[1] == 0 || chunk[0] > (hsize_t{1} << 27) / dims[1])
    return std::nullopt;
  layout.rows = dims[0];
  layout.chunk_rows = chunk[0];
  layout.columns = dims[1];
  // The file's own descriptor and the offset of address 0, for the default
  // driver only (another driver's addresses need not be file offsets).
  Handle file = File(H5Iget_file_id(dataset));
  Handle fapl = Plist(H5Fget_access_plist(file.get()));
  Handle fcpl = Plist(H5Fget_create_plist(file.get()));
  if (!fapl.valid() || !fcpl.valid() || H5Pget_driver(fapl.get()) != H5FD_SEC2) return std::nullopt;
  void* handle = nullptr;
  if (H5Fget_vfd_handle(file.get(), fapl.get(), &handle) < 0 || handle == nullptr) return std::nullopt;
  layout.fd = *static_cast<int*>(handle);
  if (H5Pget_userblock(fcpl.get(), &layout.base) < 0) return std::nullopt;
  return layout;
}

namespace {

// `bytes` from `offset` of the file, whole (pread may return less).
bool ReadAll(int fd, unsigned char* out, std::size_t bytes, hsize_t offset) {
  while (bytes > 0) {
    const ssize_t got = ::pread(fd, out, bytes, static_cast<off_t>(offset));
    if (got < 0 && errno == EINTR) continue;
    if (got <= 0) return false;
    out += got;
    bytes -= static_cast<std::size_t>(got);
    offset += static_cast<hsize_t>(got);
  }
  return true;
}

}  // namespace

std::vector<RowSpan> ReadColumnDirect(hid_t dataset, const DirectChunkLayout& layout, hsize_t column, hsize_t first_row,
                                      hsize_t rows, double* out, bool out_has_room_after) {
  std::vector<RowSpan> left;
  const bool all = column == kAllColumns;
  const hsize_t width = all ? layout.columns : 1;  // values per row in out
  const hsize_t chunk_values = layout.chunk_rows * layout.columns;
  const hsize_t data_bytes = chunk_values * sizeof(double);
  const hsize_t stored_bytes = data_bytes + 4;  // the Fletcher-32 after the data
  std::vector<unsigned char> scratch;
  const hsize_t end = std::min(first_row + rows, layout.rows);
  for (hsize_t chunk = first_row - first_row % layout.chunk_rows; chunk < end; chunk += layout.chunk_rows) {
    // The rows of this chunk that are wanted: [from, to).
    const hsize_t from = std::max(chunk, first_row), to = std::min(chunk + layout.chunk_rows, end);
    double* target = out + (from - first_row) * width;
    const hsize_t offset[2] = {chunk, 0};
    // Where the chunk is and its stored size: read only when it is the size
    // the layout implies and was written through its filter.
    unsigned filter_mask = 0;
    haddr_t address = HADDR_UNDEF;
    hsize_t size = 0;
    if (H5Dget_chunk_info_by_coord(dataset, offset, &filter_mask, &address, &size) < 0 || size != stored_bytes ||
        filter_mask != 0 || address == HADDR_UNDEF || address > ~hsize_t{0} - layout.base - size) {
      left.push_back({from, to - from});
      continue;
    }
    // In place: a whole chunk stored as out holds it (one column, or all of
    // them), with room for its checksum after it (the next chunk's place, or
    // the caller's spare bytes).
    const bool in_place = (all || layout.columns == 1) && from == chunk && to == chunk + layout.chunk_rows &&
                          (to < end || out_has_room_after);
    unsigned char* buffer = reinterpret_cast<unsigned char*>(target);
    if (!in_place) {
      scratch.resize(static_cast<std::size_t>(stored_bytes));
      buffer = scratch.data();
    }
    if (!ReadAll(layout.fd, buffer, static_cast<std::size_t>(stored_bytes), layout.base + address)) {
      left.push_back({from, to - from});
      continue;
    }
    // The HDF5 specification: the checksum follows the data, little-endian.
    std::uint32_t stored = 0;
    std::memcpy(&stored, buffer + data_bytes, sizeof stored);
    if (Fletcher32(buffer, static_cast<std::size_t>(data_bytes)) != stored) {
      left.push_back({from, to - from});  // the library's filter decides
      continue;
    }
    if (in_place) continue;
    const unsigned char* first_value = buffer + (from - chunk) * layout.columns * sizeof(double);
    if (all || layout.columns == 1) {
      std::memcpy(target, first_value, (to - from) * width * sizeof(double));
    } else {
      for (hsize_t r = 0; r < to - from; ++r)
        std::memcpy(target + r, first_value + (r * layout.columns + column) * sizeof(double), sizeof(double));
    }
  }
  return left;
}

}  // namespace sn::hdf5
