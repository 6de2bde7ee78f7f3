#include "lib/bag/ros1_bag_structure.h"

#include <cstdint>
#include <cstring>
#include <fstream>
#include <map>
#include <optional>
#include <set>
#include <string_view>
#include <vector>

#include <bzlib.h>
#include <roslz4/lz4s.h>

#include "lib/message_text.h"

namespace sn {
namespace {

// ROS bag format 2.0 (wiki.ros.org/Bags/Format/2.0): record op codes.
constexpr std::uint8_t kOpMessageData = 0x02;
constexpr std::uint8_t kOpBagHeader = 0x03;
constexpr std::uint8_t kOpIndexData = 0x04;
constexpr std::uint8_t kOpChunk = 0x05;
constexpr std::uint8_t kOpChunkInfo = 0x06;
constexpr std::uint8_t kOpConnection = 0x07;
constexpr std::string_view kVersionLine = "#ROSBAG V2.0\n";
// Limits far above what any recorder writes (rosbag's chunks are 768 KiB by
// default; a connection header holds a message definition of a few KiB).
constexpr std::uint64_t kMaxHeaderBytes = std::uint64_t{1} << 24;
constexpr std::uint64_t kMaxChunkBytes = std::uint64_t{1} << 30;

std::uint32_t Le32(const char* p) {
  std::uint32_t v = 0;
  for (int i = 3; i >= 0; --i) v = (v << 8) | static_cast<unsigned char>(p[i]);
  return v;
}
std::uint64_t Le64(const char* p) { return Le32(p) | (static_cast<std::uint64_t>(Le32(p + 4)) << 32); }

// A record's header fields by name (values are raw bytes).
using Fields = std::map<std::string, std::string, std::less<>>;

class Checker {
 public:
  Checker(std::string path, std::uint64_t file_size) : path_(std::move(path)), file_size_(file_size) {}

  // Inside a compressed chunk, `at` is an offset in its decompressed records.
  Status Fail(std::uint64_t at, const std::string& what) const {
    const std::string where =
        decompressed_chunk_at_ ? " of the decompressed chunk at byte " + std::to_string(*decompressed_chunk_at_) : "";
    return InputError(EscapeControl(path_) + ": a truncated or corrupt ROS 1 bag: " + what + " (byte " +
                      std::to_string(at) + where + ")");
  }

  // Parses a header (or a connection record's data: the same field list).
  Status ParseFields(std::string_view bytes, std::uint64_t at, Fields& out) const {
    out.clear();
    std::size_t pos = 0;
    while (pos < bytes.size()) {
      if (bytes.size() - pos < 4) return Fail(at + pos, "a header field length cut short");
      const std::uint32_t len = Le32(bytes.data() + pos);
      pos += 4;
      if (len > bytes.size() - pos) return Fail(at + pos, "a header field runs past its header");
      const std::string_view field = bytes.substr(pos, len);
      const std::size_t eq = field.find('=');
      if (eq == std::string_view::npos || eq == 0) return Fail(at + pos, "a header field without name=value");
      out.emplace(std::string(field.substr(0, eq)), std::string(field.substr(eq + 1)));
      pos += len;
    }
    return {};
  }

  Expected<std::uint32_t> U32(const Fields& f, std::string_view name, std::uint64_t at) const {
    auto it = f.find(name);
    if (it == f.end() || it->second.size() != 4)
      return std::unexpected(Fail(at, "a record without a 4-byte '" + std::string(name) + "' field").error());
    return Le32(it->second.data());
  }
  Expected<std::uint64_t> U64(const Fields& f, std::string_view name, std::uint64_t at) const {
    auto it = f.find(name);
    if (it == f.end() || it->second.size() != 8)
      return std::unexpected(Fail(at, "a record without an 8-byte '" + std::string(name) + "' field").error());
    return Le64(it->second.data());
  }

  // One record of `bytes` at `pos` (offsets reported relative to `base`):
  // its op, header fields and data. Advances pos past it.
  struct Record {
    std::uint8_t op = 0;
    Fields fields;
    std::uint64_t data_offset = 0;  ///< in the file for top-level records, else in the chunk
    std::uint32_t data_len = 0;
  };

  Status ParseInChunk(std::string_view chunk, std::uint64_t base, std::set<std::uint32_t>& record_starts) const {
    std::size_t pos = 0;
    while (pos < chunk.size()) {
      record_starts.insert(static_cast<std::uint32_t>(pos));
      if (chunk.size() - pos < 4) return Fail(base + pos, "a record cut short inside a chunk");
      const std::uint32_t header_len = Le32(chunk.data() + pos);
      pos += 4;
      if (header_len > chunk.size() - pos) return Fail(base + pos, "a record header runs past its chunk");
      Fields fields;
      if (auto ok = ParseFields(chunk.substr(pos, header_len), base + pos, fields); !ok) return ok;
      auto op = fields.find("op");
      if (op == fields.end() || op->second.size() != 1) return Fail(base + pos, "a record without its op field");
      const auto code = static_cast<std::uint8_t>(op->second[0]);
      if (code != kOpMessageData && code != kOpConnection)
        return Fail(base + pos, "a record of op " + std::to_string(code) + " inside a chunk");
      if (code == kOpMessageData) {
        if (auto c = U32(fields, "conn", base + pos); !c) return std::unexpected(c.error());
        if (auto t = U64(fields, "time", base + pos); !t) return std::unexpected(t.error());
      }
      pos += header_len;
      if (chunk.size() - pos < 4) return Fail(base + pos, "a record's data length cut short inside a chunk");
      const std::uint32_t data_len = Le32(chunk.data() + pos);
      pos += 4;
      if (data_len > chunk.size() - pos) return Fail(base + pos, "a record's data runs past its chunk");
      if (code == kOpConnection) {
        Fields connection;
        if (auto ok = ParseFields(chunk.substr(pos, data_len), base + pos, connection); !ok) return ok;
      }
      pos += data_len;
    }
    return {};
  }

  // The records of a bz2 or lz4 chunk (ROS bag format 2.0: "bz2" is a bzip2
  // stream, "lz4" the roslz4 framing that librosbag writes and reads), which
  // must fill exactly the chunk's declared `size`, as librosbag assumes.
  Expected<std::string> Decompress(const std::string& compression, std::string& compressed, std::uint32_t size,
                                   std::uint64_t at) const {
    // One byte of room beyond the size tells a chunk whose data is larger.
    std::string out(static_cast<std::size_t>(size) + 1, '\0');
    auto produced = static_cast<unsigned int>(out.size());
    const auto in_size = static_cast<unsigned int>(compressed.size());
    bool larger = false, ok = false;
    if (compression == "bz2") {
      const int rc = BZ2_bzBuffToBuffDecompress(out.data(), &produced, compressed.data(), in_size, 0, 0);
      ok = rc == BZ_OK;
      larger = rc == BZ_OUTBUFF_FULL;
    } else {
      const int rc = roslz4_buffToBuffDecompress(compressed.data(), in_size, out.data(), &produced);
      ok = rc == ROSLZ4_OK;
      larger = rc == ROSLZ4_OUTPUT_SMALL;
    }
    if (larger || (ok && produced != size))
      return std::unexpected(Fail(at, "a " + compression + " chunk of " +
                                          (larger ? "more than " + std::to_string(size) : std::to_string(produced)) +
                                          " bytes decompressed, its size says " + std::to_string(size))
                                 .error());
    if (!ok) return std::unexpected(Fail(at, "a " + compression + " chunk that does not decompress").error());
    out.resize(size);
    return out;
  }

  Status Run() {
    std::ifstream in(path_, std::ios::binary);
    if (!in) return InputError(EscapeControl(path_) + ": cannot open");
    std::string version(kVersionLine.size(), '\0');
    if (!in.read(version.data(), static_cast<std::streamsize>(version.size())) || version != kVersionLine)
      return Fail(0, "no '#ROSBAG V2.0' version line");
    std::uint64_t pos = kVersionLine.size();
    std::optional<std::uint64_t> index_pos;
    bool empty = false;  // no connection and no chunk
    std::set<std::uint64_t> record_offsets, chunk_offsets;
    // The chunk the index records that follow belong to: its uncompressed
    // size and, when uncompressed, its record offsets.
    std::uint64_t chunk_size = 0;
    bool chunk_checked = false;
    std::set<std::uint32_t> chunk_records;
    std::string header, data;
    std::vector<std::uint64_t> chunk_info_targets;
    bool first = true;
    while (pos < file_size_) {
      const std::uint64_t at = pos;
      record_offsets.insert(at);
      char len4[4];
      if (file_size_ - pos < 4 || !in.read(len4, 4)) return Fail(at, "a record cut short");
      const std::uint32_t header_len = Le32(len4);
      pos += 4;
      if (header_len > file_size_ - pos || header_len > kMaxHeaderBytes)
        return Fail(at, "a record header of " + std::to_string(header_len) + " bytes runs past the file");
      header.resize(header_len);
      if (!in.read(header.data(), header_len)) return Fail(at, "a record header cut short");
      Fields fields;
      if (auto ok = ParseFields(header, pos, fields); !ok) return ok;
      pos += header_len;
      auto op_field = fields.find("op");
      if (op_field == fields.end() || op_field->second.size() != 1) return Fail(at, "a record without its op field");
      const auto op = static_cast<std::uint8_t>(op_field->second[0]);
      if (file_size_ - pos < 4 || !in.read(len4, 4)) return Fail(at, "a record's data length cut short");
      const std::uint32_t data_len = Le32(len4);
      pos += 4;
      if (data_len > file_size_ - pos)
        return Fail(at, "a record's data of " + std::to_string(data_len) + " bytes runs past the file");
      const std::uint64_t data_at = pos;
      if (first && op != kOpBagHeader) return Fail(at, "the first record is not the bag header");
      first = false;
      bool read_data = false;
      switch (op) {
        case kOpBagHeader: {
          auto ip = U64(fields, "index_pos", at);
          if (!ip) return std::unexpected(ip.error());
          auto connections = U32(fields, "conn_count", at);
          if (!connections) return std::unexpected(connections.error());
          auto chunks = U32(fields, "chunk_count", at);
          if (!chunks) return std::unexpected(chunks.error());
          empty = *connections == 0 && *chunks == 0;
          index_pos = *ip;
          break;
        }
        case kOpChunk: {
          auto size = U32(fields, "size", at);
          if (!size) return std::unexpected(size.error());
          auto c = fields.find("compression");
          if (c == fields.end()) return Fail(at, "a chunk without its compression field");
          if (c->second != "none" && c->second != "bz2" && c->second != "lz4")
            return InputError(EscapeControl(path_) + ": a chunk of unknown compression " + Quote(c->second) +
                              " (ROS 1 bags know none, bz2 and lz4)");
          if (*size > kMaxChunkBytes) return Fail(at, "a chunk of " + std::to_string(*size) + " bytes uncompressed");
          chunk_offsets.insert(at);
          chunk_size = *size;
          chunk_records.clear();
          const bool compressed = c->second != "none";
          if (!compressed && *size != data_len)
            return Fail(at, "an uncompressed chunk whose size is not its data length");
          data.resize(data_len);
          if (!in.read(data.data(), data_len)) return Fail(at, "a chunk cut short");
          read_data = true;
          // A compressed chunk is decompressed here too: librosbag trusts the
          // lengths of the records inside it as much as in an uncompressed one.
          if (compressed) {
            auto records = Decompress(c->second, data, *size, at);
            if (!records) return std::unexpected(records.error());
            data = std::move(*records);
            decompressed_chunk_at_ = at;
          }
          chunk_checked = true;
          const Status inner = ParseInChunk(data, compressed ? 0 : data_at, chunk_records);
          decompressed_chunk_at_.reset();
          if (!inner) return inner;
          break;
        }
        case kOpIndexData: {
          auto count = U32(fields, "count", at);
          if (!count) return std::unexpected(count.error());
          for (const char* n : {"ver", "conn"})
            if (auto v = U32(fields, n, at); !v) return std::unexpected(v.error());
          if (static_cast<std::uint64_t>(*count) * 12 != data_len)
            return Fail(at, "an index record whose data is not 12 bytes per entry");
          if (chunk_offsets.empty()) return Fail(at, "an index record before any chunk");
          data.resize(data_len);
          if (!in.read(data.data(), data_len)) return Fail(at, "an index record cut short");
          read_data = true;
          for (std::uint32_t i = 0; i < *count; ++i) {
            const std::uint32_t offset = Le32(data.data() + 12 * i + 8);
            if (offset >= chunk_size || (chunk_checked && !chunk_records.contains(offset)))
              return Fail(data_at + 12 * i, "an index entry that points outside its chunk's records");
          }
          break;
        }
        case kOpChunkInfo: {
          auto chunk_pos = U64(fields, "chunk_pos", at);
          if (!chunk_pos) return std::unexpected(chunk_pos.error());
          auto count = U32(fields, "count", at);
          if (!count) return std::unexpected(count.error());
          for (const char* n : {"start_time", "end_time"})
            if (auto v = U64(fields, n, at); !v) return std::unexpected(v.error());
          if (static_cast<std::uint64_t>(*count) * 8 != data_len)
            return Fail(at, "a chunk info whose data is not 8 bytes per connection");
          chunk_info_targets.push_back(*chunk_pos);
          break;
        }
        case kOpConnection: {
          if (auto v = U32(fields, "conn", at); !v) return std::unexpected(v.error());
          if (fields.find("topic") == fields.end()) return Fail(at, "a connection without its topic");
          data.resize(data_len);
          if (!in.read(data.data(), data_len)) return Fail(at, "a connection record cut short");
          read_data = true;
          Fields connection;
          if (auto ok = ParseFields(data, data_at, connection); !ok) return ok;
          break;
        }
        default:
          break;  // message data outside chunks and unknown ops: librosbag skips them by their lengths
      }
      pos += data_len;
      if (!read_data) in.seekg(static_cast<std::streamoff>(pos));
    }
    if (!index_pos) return Fail(0, "no bag header");
    // index_pos 0 is an unindexed bag, which the reader reports itself. An
    // empty bag as the official writer closes it (no connection, no chunk) has
    // its index, of no records, at the end of the file.
    const bool empty_index_at_end = empty && *index_pos == file_size_;
    if (*index_pos != 0 && !empty_index_at_end && !record_offsets.contains(*index_pos))
      return Fail(*index_pos, "the bag header's index_pos points at no record");
    for (std::uint64_t target : chunk_info_targets)
      if (!chunk_offsets.contains(target)) return Fail(target, "a chunk info points at no chunk");
    return {};
  }

 private:
  std::string path_;
  std::uint64_t file_size_;
  std::optional<std::uint64_t> decompressed_chunk_at_;  ///< while its records are parsed
};

}  // namespace

Status CheckRos1BagStructure(const std::string& path) {
  std::ifstream probe(path, std::ios::binary | std::ios::ate);
  if (!probe) return InputError(EscapeControl(path) + ": cannot open");
  const auto size = static_cast<std::uint64_t>(probe.tellg());
  Checker checker(path, size);
  return checker.Run();
}

}  // namespace sn
