// A ROS 1 bag's record structure checked before librosbag sees the file.
// librosbag trusts the lengths and offsets it reads (a header field longer than
// its header, a record longer than the file, an index offset past its chunk):
// on a corrupt bag it reads out of bounds or asks for gigabytes. This check
// walks every top-level record of the file (ROS bag format 2.0: the version
// line, then records of <header_len><header><data_len><data>, each header a
// list of <field_len><name>=<value> fields) and every record inside every
// chunk (bz2 and lz4 chunks decompressed for it, so a compressed bag costs
// its decompression twice), and refuses what librosbag would trip on, so that
// it is only handed a file whose structure holds.
#pragma once

#include <string>

#include "lib/error.h"

namespace sn {

/// Input error, naming the file, the offset and what is wrong, for: a record
/// or header field that runs past its container, a header without its `op`
/// field, a chunk of unknown compression or of an uncompressed size over 1
/// GiB, a compressed chunk that does not decompress to its declared size, an
/// index entry that does not point at one of its chunk's records, a chunk
/// info or bag header that points at no record, fixed-size fields of the
/// wrong size.
Status CheckRos1BagStructure(const std::string& path);

}  // namespace sn
