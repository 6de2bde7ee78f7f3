// Reading the samples of a chunked HDF5 dataset a chunk at a time, straight
// from the file into the caller's memory (H5Dread_chunk), with its Fletcher-32
// checksum verified here instead of by the library's filter pipeline.
//
// Why: through H5Dread every chunk is read into the library's chunk cache,
// checked by a scalar Fletcher-32 (about 2 GB/s) and copied again into the
// destination; for 1e8 samples that is most of a second before any analysis.
// Here a chunk is read once into its place and checked at memory speed.
//
// What it reads: float64 little-endian data (H5T_IEEE_F64LE) of rank 1, or of
// rank 2 (rows, columns) chunked by whole rows (columns per chunk = all),
// with no filter or with Fletcher-32 alone. Anything else (other types,
// compression, shuffle, a chunk stored unfiltered) is left to H5Dread, and so
// is any chunk whose checksum does not match here: the library's own filter
// then gives its verdict, so a file is never accepted on this code's word
// alone and never refused without the library's.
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
  hsize_t rows = 0;          ///< rows of the dataset
  hsize_t chunk_rows = 0;    ///< rows per chunk
  hsize_t columns = 1;       ///< values per row (1 for rank 1)
  bool checksummed = false;  ///< Fletcher-32 is the dataset's one filter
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
/// other chunks pass through a chunk-sized buffer. Returns the rows it left to
/// the caller (a checksum that does not match here, a chunk stored without
/// its filter or of another size, a failed read): those are not written and
/// must be read with H5Dread.
std::vector<RowSpan> ReadColumnDirect(hid_t dataset, const DirectChunkLayout& layout, hsize_t column, hsize_t first_row,
                                      hsize_t rows, double* out, bool out_has_room_after);

}  // namespace sn::hdf5
