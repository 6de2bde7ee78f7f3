// Reading the samples of a chunked HDF5 dataset a chunk at a time, straight
// from the file into the caller's memory, with its Fletcher-32 checksum
// verified here instead of by the library's filter pipeline.
//
// Why: through H5Dread every chunk is read into the library's chunk cache,
// checked by a scalar Fletcher-32 (about 2 GB/s) and copied again into the
// destination; for 1e8 samples that is most of a second before any analysis.
// Here a chunk is read once into its place and checked at memory speed.
//
// What it reads: float64 little-endian data (H5T_IEEE_F64LE) of rank 1, or of
// rank 2 (rows, columns) chunked by whole rows (columns per chunk = all),
// under Fletcher-32 alone, in a file opened with the default (sec2) driver.
// The library gives each chunk's place and size (H5Dget_chunk_info_by_coord);
// the bytes are read here with pread into a buffer of exactly the size the
// layout implies, so a chunk index that disagrees with the file (damage, or a
// file changed while open) can never write past it. A chunk whose size,
// filter mask or checksum does not match is left to H5Dread, whose filter
// then gives its verdict: a file is never accepted on this code's word alone
// and never refused without the library's. Unchecksummed data always go
// through H5Dread (without a checksum a misplaced read could not be told).
#pragma once

#include <hdf5.h>

#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

namespace sn::hdf5 {

/// HDF5's Fletcher-32 (the library's H5_checksum_fletcher32; the HDF5
/// specification, "Fletcher32 Checksum" filter): 16-bit big-endian words,
/// sums folded modulo 65535 where a nonzero sum is kept as 65535 rather than
/// 0; sum2 in the high 16 bits. `bytes` must be even.
std::uint32_t Fletcher32(const unsigned char* data, std::size_t bytes);

/// The layout of a dataset this reader takes, from its creation properties.
struct DirectChunkLayout {
  hsize_t rows = 0;        ///< rows of the dataset
  hsize_t chunk_rows = 0;  ///< rows per chunk
  hsize_t columns = 1;     ///< values per row (1 for rank 1)
  int fd = -1;             ///< the library's own descriptor of the file (sec2 driver)
  hsize_t base = 0;        ///< file offset of HDF5 address 0 (the user block's size)
};

/// The layout when the dataset is one this reader takes (see the file comment);
/// nullopt otherwise.
std::optional<DirectChunkLayout> DirectChunkLayoutOf(hid_t dataset);

/// A stretch of rows the direct read left to H5Dread.
struct RowSpan {
  hsize_t first = 0;
  hsize_t count = 0;
};

/// ReadColumnDirect's column for every column of a row, interleaved as stored.
inline constexpr hsize_t kAllColumns = ~hsize_t{0};

/// Reads column `column` (or kAllColumns) of rows [first_row, first_row +
/// rows) into `out`, whose first value is row first_row's. A whole chunk that
/// `out` holds as stored (one column, or all) is read in place: its checksum
/// lands on the first bytes of the next chunk's place before those are
/// written, and after the last value when `out_has_room_after` (4 bytes);
/// other chunks pass through a buffer of the chunk's size. Returns the rows it left to
/// the caller (a checksum that does not match here, a chunk stored without
/// its filter or of another size, a failed read): those are not written and
/// must be read with H5Dread.
std::vector<RowSpan> ReadColumnDirect(hid_t dataset, const DirectChunkLayout& layout, hsize_t column, hsize_t first_row,
                                      hsize_t rows, double* out, bool out_has_room_after);

}  // namespace sn::hdf5
