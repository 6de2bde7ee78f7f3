// The one translation unit of the program that holds the MCAP library's
// implementation (reader and writer: the tests write their MCAP fixtures with
// the library's own writer and link it from here).
#define MCAP_IMPLEMENTATION
#include <mcap/mcap.hpp>

#include "lib/bag/mcap_bag_reader.h"

#include <algorithm>
#include <bit>
#include <cstdio>
#include <cstring>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <span>

#include "lib/bag/cdr_imu.h"
#include "lib/message_text.h"

namespace sn {
namespace {

// What a ROS 2 bag writes (rosbag2_storage_mcap): channels of message encoding
// "cdr" whose schema is named after the ROS 2 type.
constexpr std::string_view kImuSchema = "sensor_msgs/msg/Imu";
constexpr std::string_view kCdr = "cdr";

std::string Where(const std::string& path) { return EscapeControl(path) + ": "; }

std::unexpected<Error> McapError(const std::string& path, const mcap::Status& status) {
  const std::string why = EscapeControl(status.message);
  switch (status.code) {
    case mcap::StatusCode::UnrecognizedCompression:
    case mcap::StatusCode::UnsupportedCompression:
      return InputError(Where(path) + "unknown chunk compression (MCAP reads \"\", lz4 and zstd): " + why);
    case mcap::StatusCode::OpenFailed:
      return InputError(Where(path) + "cannot open: " + why);
    default:
      return InputError(Where(path) + "a truncated or corrupt MCAP file: " + why);
  }
}

struct FileClose {
  void operator()(std::FILE* f) const { std::fclose(f); }
};

// The CRC-32 that MCAP uses (the MCAP specification, "Footer" and "Chunk":
// CRC-32 of ISO-HDLC / zlib, 0 meaning "not computed"), over `size` bytes of
// `source` from `offset`, read in blocks.
std::optional<std::uint32_t> Crc32Of(mcap::IReadable& source, std::uint64_t offset, std::uint64_t size) {
  constexpr std::uint64_t kBlock = 1 << 20;
  std::uint32_t crc = mcap::internal::CRC32_INIT;
  while (size > 0) {
    std::byte* data = nullptr;
    const std::uint64_t n = std::min(size, kBlock);
    if (source.read(&data, offset, n) != n) return std::nullopt;
    crc = mcap::internal::crc32Update(crc, data, n);
    offset += n;
    size -= n;
  }
  return mcap::internal::crc32Final(crc);
}

std::int64_t Nanoseconds(mcap::Timestamp t) {
  return t > static_cast<mcap::Timestamp>(std::numeric_limits<std::int64_t>::max())
             ? std::numeric_limits<std::int64_t>::max()
             : static_cast<std::int64_t>(t);
}

// An open MCAP file with its summary: from the Summary section when the file
// has one with a Statistics record, else from a scan of the Data section (the
// library's AllowFallbackScan).
class McapBag {
 public:
  Status Open(const std::string& path) {
    path_ = path;
    if (auto s = reader_.open(path); !s.ok()) return McapError(path, s);
    mcap::IReadable& source = *reader_.dataSource();
    // Every MCAP file ends in a Footer record and the magic (the MCAP
    // specification, "File structure"); without them the file was cut.
    mcap::Footer footer;
    if (auto s = mcap::McapReader::ReadFooter(source, source.size() - mcap::internal::FooterLength, &footer); !s.ok())
      return InputError(Where(path) +
                        "a truncated or corrupt MCAP file (no footer at its end: " + EscapeControl(s.message) + ")");
    if (auto ok = CheckSummaryCrc(footer); !ok) return ok;
    std::optional<mcap::Status> problem;
    const auto on_problem = [&problem](const mcap::Status& s) {
      if (!problem) problem = s;
    };
    // The summary section first, without the library's fallback scan: a scan
    // decompresses every chunk it meets, so the chunks' sizes are checked
    // before one runs (CheckChunkSizesBeforeAScan).
    const bool summarised =
        reader_.readSummary(mcap::ReadSummaryMethod::NoFallbackScan, [](const mcap::Status&) {}).ok();
    if (summarised)
      if (auto ok = CheckChunkSizes(); !ok) return ok;
    // The MCAP specification, "Summary Section": it repeats every Schema and
    // Channel record of the data section. A summary that lists chunks or
    // messages but no channel does not, and the library would take it at
    // its word (0 topics): the channels are then found by a scan, as for a
    // file without a (complete) summary, which has no Statistics record.
    const auto& statistics = reader_.statistics();
    const bool channels_missing =
        reader_.channels().empty() && (!reader_.chunkIndexes().empty() || (statistics && statistics->messageCount > 0));
    // Without chunk indexes the messages themselves are read by a scan.
    if (!summarised || channels_missing || reader_.chunkIndexes().empty())
      if (auto ok = CheckChunkSizesBeforeAScan(); !ok) return ok;
    if (!summarised || channels_missing) {
      if (auto s = reader_.readSummary(mcap::ReadSummaryMethod::ForceScan, on_problem); !s.ok())
        return McapError(path, s);
      if (problem) return McapError(path, *problem);
    }
    // Message indexes exist only when they come from the Summary section's
    // Chunk Index records; a scan leaves messageIndexLength at 0.
    const auto& chunks = reader_.chunkIndexes();
    indexed_ =
        std::any_of(chunks.begin(), chunks.end(), [](const mcap::ChunkIndex& c) { return c.messageIndexLength > 0; });
    if (indexed_)
      for (const mcap::ChunkIndex& index : chunks)
        if (auto ok = CheckMessageIndexesOf(index); !ok) return ok;
    return {};
  }

  // Channels by id, with the schema name ("" for a channel without schema).
  std::map<mcap::ChannelId, std::pair<mcap::ChannelPtr, std::string>> Channels() const {
    std::map<mcap::ChannelId, std::pair<mcap::ChannelPtr, std::string>> out;
    for (const auto& [id, channel] : reader_.channels()) {
      const mcap::SchemaPtr schema = channel->schemaId == 0 ? nullptr : reader_.schema(channel->schemaId);
      out.emplace(id, std::make_pair(channel, schema ? schema->name : std::string()));
    }
    return out;
  }

  // The MCAP specification, "Chunk": uncompressed_crc is the CRC-32 of the
  // decompressed records, 0 when the writer did not compute it. The library
  // does not check it, so a damaged uncompressed chunk would read as other
  // numbers; each chunk is checked once, through its own file handle so the
  // library's buffers stay as they are.
  Status CheckChunkCrc(mcap::ByteOffset offset) {
    if (!checked_chunks_.insert(offset).second) return {};
    if (!crc_file_) {
      crc_file_.reset(std::fopen(path_.c_str(), "rb"));
      if (!crc_file_) return InputError(Where(path_) + "cannot open a second time to check chunk CRCs");
      crc_reader_.emplace(crc_file_.get());
    }
    const std::string where = Where(path_) + "chunk at byte " + std::to_string(offset) + ": ";
    if (offset >= crc_reader_->size()) return InputError(where + "past the end of the file");
    mcap::Record record;
    if (auto s = mcap::McapReader::ReadRecord(*crc_reader_, offset, &record); !s.ok()) return McapError(path_, s);
    mcap::Chunk chunk;
    if (record.opcode != mcap::OpCode::Chunk) return InputError(where + "not a Chunk record");
    if (auto s = mcap::McapReader::ParseChunk(record, &chunk); !s.ok()) return McapError(path_, s);
    if (chunk.uncompressedCrc == 0) return {};
    const std::byte* data = chunk.records;
    std::unique_ptr<mcap::ICompressedReader> decompressor;
    if (chunk.compression == "lz4") {
      decompressor = std::make_unique<mcap::LZ4Reader>();
    } else if (chunk.compression == "zstd") {
      decompressor = std::make_unique<mcap::ZStdReader>();
    } else if (!chunk.compression.empty()) {
      return InputError(where + "unknown compression " + Quote(chunk.compression) + " (MCAP reads \"\", lz4 and zstd)");
    }
    if (decompressor) {
      decompressor->reset(chunk.records, chunk.compressedSize, chunk.uncompressedSize);
      if (auto s = decompressor->status(); !s.ok()) return McapError(path_, s);
      std::byte* out = nullptr;
      if (decompressor->read(&out, 0, chunk.uncompressedSize) != chunk.uncompressedSize)
        return InputError(where + "decompressed records shorter than the chunk's uncompressed_size");
      data = out;
    } else if (chunk.compressedSize != chunk.uncompressedSize) {
      return InputError(where + "uncompressed, but its compressed and uncompressed sizes differ");
    }
    const std::uint32_t crc = mcap::internal::crc32Final(
        mcap::internal::crc32Update(mcap::internal::CRC32_INIT, data, chunk.uncompressedSize));
    if (crc != chunk.uncompressedCrc) {
      char got[24];
      std::snprintf(got, sizeof got, "0x%08x", crc);
      char want[24];
      std::snprintf(want, sizeof want, "0x%08x", chunk.uncompressedCrc);
      return InputError(where + "CRC " + got + " of its records, the chunk says " + want + " (corrupt file)");
    }
    return {};
  }

  mcap::McapReader& reader() { return reader_; }
  bool indexed() const { return indexed_; }
  const std::string& path() const { return path_; }

 private:
  // The MCAP specification, "Chunk": an uncompressed chunk ("" compression)
  // holds uncompressed_size bytes of records. MCAP C++ 2.1.3 copies
  // uncompressed_size bytes out of such a chunk when it reads through the
  // indexes (IndexedMessageReader::decompressChunk) without comparing it with
  // the records' length, so a damaged size would read past the buffer: every
  // chunk the summary lists is checked first, from its fixed header fields
  // (opcode, length, start and end time, uncompressed_size, uncompressed_crc,
  // compression, records length), without reading its records.
  Status CheckChunkSizes() {
    for (const mcap::ChunkIndex& index : reader_.chunkIndexes())
      if (auto ok = CheckChunkAt(index.chunkStartOffset); !ok) return ok;
    return {};
  }

  // A scan of the data section (a file without a summary, or one whose
  // summary lacks the channels) decompresses every chunk it meets: each
  // chunk's sizes are checked first, walking the data section's records by
  // their opcode and length fields alone (the MCAP specification, "Records").
  Status CheckChunkSizesBeforeAScan() {
    mcap::IReadable& source = *reader_.dataSource();
    // To the end of the file, past summary_start and the footer too: the
    // library's scan ends where its own reading of the footer put the data
    // section's end (the file's end when it found none), which a damaged
    // summary_start need not match; a Chunk record is checked wherever it lies.
    const std::uint64_t end = source.size();
    constexpr std::uint64_t kRecordHead = 1 + 8;
    for (std::uint64_t at = sizeof(mcap::Magic); at < end && end - at >= kRecordHead;) {
      std::byte* head = nullptr;
      if (source.read(&head, at, kRecordHead) != kRecordHead) break;  // the scan says what is wrong
      const auto opcode = static_cast<mcap::OpCode>(head[0]);
      std::uint64_t length = 0;
      std::memcpy(&length, head + 1, sizeof length);
      if (opcode == mcap::OpCode::DataEnd) break;
      // A chunk is checked even when its length runs past the file: its
      // header is what the library allocates by.
      if (opcode == mcap::OpCode::Chunk)
        if (auto ok = CheckChunkAt(at); !ok) return ok;
      if (length > end - at - kRecordHead) break;
      at += kRecordHead + length;
    }
    return {};
  }

  // Reading in log-time order, MCAP C++ 2.1.3 decompresses the chunk a
  // Chunk Index points at and then reads each message at the offset the
  // Message Index records after it give (IndexedMessageReader::next), over
  // the bytes from chunk_start_offset through chunk_length +
  // message_index_length. An offset at or past the decompressed records'
  // end yields no record and no error there, which the library then
  // dereferences; a second chunk in that range would replace the first
  // under offsets that were meant for it. So the range must hold one chunk
  // and then Message Index records whose offsets lie inside that chunk's
  // uncompressed_size (the MCAP specification, "Message Index": offsets
  // into the chunk's decompressed records).
  Status CheckMessageIndexesOf(const mcap::ChunkIndex& index) {
    mcap::IReadable& source = *reader_.dataSource();
    const std::string where = Where(path_) + "a corrupt MCAP file: the message indexes after the chunk at byte " +
                              std::to_string(index.chunkStartOffset);
    std::uint64_t uncompressed = 0, length = 0;
    if (auto ok = CheckChunkAt(index.chunkStartOffset, &uncompressed, &length); !ok) return ok;
    // The library's own end of the range, in its own (wrapping) arithmetic.
    const std::uint64_t end = index.chunkStartOffset + index.chunkLength + index.messageIndexLength;
    constexpr std::uint64_t kRecordHead = 1 + 8;
    std::uint64_t at = index.chunkStartOffset + kRecordHead + length;
    if (at < index.chunkStartOffset) return InputError(where + ": the chunk's length runs past the file");
    while (at < end) {
      mcap::Record record;
      if (auto s = mcap::McapReader::ReadRecord(source, at, &record); !s.ok()) return McapError(path_, s);
      if (record.opcode == mcap::OpCode::Chunk) return InputError(where + ": a second chunk in one index entry");
      if (record.opcode == mcap::OpCode::MessageIndex) {
        mcap::MessageIndex message_index;
        if (auto s = mcap::McapReader::ParseMessageIndex(record, &message_index); !s.ok()) return McapError(path_, s);
        for (const auto& [log_time, offset] : message_index.records)
          if (offset >= uncompressed)
            return InputError(where + ": a message at offset " + std::to_string(offset) + ", past the chunk's " +
                              std::to_string(uncompressed) + " bytes of records");
      }
      const std::uint64_t next = at + record.recordSize();
      if (next <= at) break;
      at = next;
    }
    return {};
  }

  Status CheckChunkAt(std::uint64_t at, std::uint64_t* uncompressed_size = nullptr,
                      std::uint64_t* record_length = nullptr) {
    mcap::IReadable& source = *reader_.dataSource();
    const std::string where = Where(path_) + "a corrupt MCAP file: the chunk at byte " + std::to_string(at);
    constexpr std::uint64_t kFixed = 1 + 8 + 8 + 8 + 8 + 4 + 4;  // up to the compression string's length
    std::byte* head = nullptr;
    if (at >= source.size() || source.size() - at < kFixed || source.read(&head, at, kFixed) != kFixed)
      return InputError(where + " is cut short");
    if (static_cast<mcap::OpCode>(head[0]) != mcap::OpCode::Chunk) return InputError(where + " is not a Chunk record");
    std::uint64_t uncompressed = 0;
    std::uint32_t compression_length = 0;
    std::memcpy(&uncompressed, head + 1 + 8 + 8 + 8, sizeof uncompressed);
    if (uncompressed_size) *uncompressed_size = uncompressed;
    if (record_length) std::memcpy(record_length, head + 1, sizeof *record_length);
    std::memcpy(&compression_length, head + kFixed - 4, sizeof compression_length);
    // MCAP is little-endian, like every machine this builds on (static_assert below).
    const std::uint64_t records_at = at + kFixed + compression_length;
    std::byte* tail = nullptr;
    if (records_at < at || records_at > source.size() || source.size() - records_at < 8 ||
        source.read(&tail, records_at, 8) != 8)
      return InputError(where + " is cut short");
    std::uint64_t records = 0;
    std::memcpy(&records, tail, sizeof records);
    if (compression_length == 0 && records != uncompressed)
      return InputError(where + " is uncompressed, but its records hold " + std::to_string(records) +
                        " bytes and its uncompressed_size says " + std::to_string(uncompressed));
    // The library allocates uncompressed_size to decompress a chunk: a
    // declared size is a budget, and one beyond 1024 times the compressed
    // records (lz4's format cannot exceed ~255:1; IMU messages compress a
    // few times) and beyond 64 MiB (rosbag2 writes 4 MiB chunks) is a
    // damaged or hostile file, not an allocation.
    constexpr std::uint64_t kMaxRatio = 1024, kAlwaysAllowed = 64ull << 20;
    if (compression_length != 0 && uncompressed > kAlwaysAllowed &&
        (records == 0 || uncompressed / records >= kMaxRatio))
      return InputError(where + " declares " + std::to_string(uncompressed) + " bytes uncompressed from " +
                        std::to_string(records) + " compressed (more than 1024:1 and 64 MiB); refused");
    return {};
  }
  static_assert(std::endian::native == std::endian::little, "MCAP's fields are read as little-endian");

  // The MCAP specification, "Footer": summary_crc covers the bytes from
  // summary_start through the footer's summary_offset_start field; 0 = not
  // computed. The library does not check it.
  Status CheckSummaryCrc(const mcap::Footer& footer) {
    if (footer.summaryStart == 0 || footer.summaryCrc == 0) return {};
    mcap::IReadable& source = *reader_.dataSource();
    const std::uint64_t footer_start = source.size() - mcap::internal::FooterLength;
    if (footer.summaryStart > footer_start)
      return InputError(Where(path_) + "a corrupt MCAP file: summary_start past the footer");
    const std::uint64_t end = footer_start + 1 + 8 + 8 + 8;  // opcode, length, summary_start, summary_offset_start
    const auto crc = Crc32Of(source, footer.summaryStart, end - footer.summaryStart);
    if (!crc) return InputError(Where(path_) + "cannot read the summary section");
    if (*crc != footer.summaryCrc)
      return InputError(Where(path_) + "a corrupt MCAP file: the summary section's CRC does not match the footer's");
    return {};
  }

  std::string path_;
  mcap::McapReader reader_;
  bool indexed_ = false;
  std::unique_ptr<std::FILE, FileClose> crc_file_;
  std::optional<mcap::FileReader> crc_reader_;
  std::set<mcap::ByteOffset> checked_chunks_;
};

std::string ImuTopicList(const McapBag& bag) {
  std::set<std::string> names;
  for (const auto& [id, channel] : bag.Channels())
    if (channel.second == kImuSchema) names.insert(channel.first->topic);
  if (names.empty()) return "the bag has no sensor_msgs/msg/Imu topic";
  std::string text = "its sensor_msgs/msg/Imu topics: ";
  std::size_t i = 0;
  for (const std::string& name : names) {
    if (i == 8) {
      text += ", ...";
      break;
    }
    text += (i++ ? ", " : "") + Quote(name);
  }
  return text;
}

struct ChannelSpan {
  long long count = 0;
  mcap::Timestamp first = std::numeric_limits<mcap::Timestamp>::max(), last = 0;
  void Add(mcap::Timestamp t, long long n = 1) {
    count += n;
    first = std::min(first, t);
    last = std::max(last, t);
  }
};

// Per channel: count and first/last log time. From the Message Index records
// that the Chunk Indexes point at when the file has them (log times without
// decompressing a chunk), else from reading every message.
Expected<std::map<mcap::ChannelId, ChannelSpan>> ChannelSpans(McapBag& bag) {
  std::map<mcap::ChannelId, ChannelSpan> spans;
  mcap::McapReader& reader = bag.reader();
  if (bag.indexed()) {
    mcap::IReadable& source = *reader.dataSource();
    for (const mcap::ChunkIndex& chunk : reader.chunkIndexes()) {
      for (const auto& [channel, offset] : chunk.messageIndexOffsets) {
        if (offset >= source.size())
          return InputError(Where(bag.path()) + "a corrupt MCAP file: a message index past the end of the file");
        mcap::Record record;
        if (auto s = mcap::McapReader::ReadRecord(source, offset, &record); !s.ok()) return McapError(bag.path(), s);
        if (record.opcode != mcap::OpCode::MessageIndex)
          return InputError(Where(bag.path()) + "a corrupt MCAP file: no Message Index record at byte " +
                            std::to_string(offset));
        mcap::MessageIndex index;
        if (auto s = mcap::McapReader::ParseMessageIndex(record, &index); !s.ok()) return McapError(bag.path(), s);
        ChannelSpan& span = spans[index.channelId];
        for (const auto& [log_time, message_offset] : index.records) span.Add(log_time);
      }
    }
    return spans;
  }
  std::optional<mcap::Status> problem;
  const auto on_problem = [&problem](const mcap::Status& s) {
    if (!problem) problem = s;
  };
  mcap::ReadMessageOptions options;
  options.readOrder = mcap::ReadMessageOptions::ReadOrder::FileOrder;
  auto view = reader.readMessages(on_problem, options);
  for (auto it = view.begin(); it != view.end() && !problem; ++it) spans[it->channel->id].Add(it->message.logTime);
  if (problem) return McapError(bag.path(), *problem);
  return spans;
}

}  // namespace

Expected<std::vector<BagTopic>> ListMcapTopics(const std::string& path) {
  McapBag bag;
  if (auto ok = bag.Open(path); !ok) return std::unexpected(ok.error());
  auto spans = ChannelSpans(bag);
  if (!spans) return std::unexpected(spans.error());
  const auto& statistics = bag.reader().statistics();

  // A topic may have several channels (one per publisher): their counts add up
  // and their spans join; the type is the schema of its first channel.
  std::map<std::string, std::pair<std::string, ChannelSpan>> topics;
  for (const auto& [id, channel] : bag.Channels()) {
    auto [it, added] = topics.try_emplace(channel.first->topic, channel.second, ChannelSpan{});
    ChannelSpan& topic = it->second.second;
    const auto span = spans->find(id);
    long long count = span == spans->end() ? 0 : span->second.count;
    // The Statistics record's per-channel count, where the writer gave one.
    if (statistics) {
      if (const auto c = statistics->channelMessageCounts.find(id); c != statistics->channelMessageCounts.end())
        count = static_cast<long long>(c->second);
    }
    if (span != spans->end() && span->second.count > 0) {
      topic.Add(span->second.first, count);
      topic.Add(span->second.last, 0);
    } else {
      topic.count += count;
    }
  }
  std::vector<BagTopic> out;
  for (const auto& [name, entry] : topics) {
    const ChannelSpan& span = entry.second;
    BagTopic topic{name, entry.first, span.count, 0.0};
    if (span.count >= 2 && span.last > span.first)
      topic.rate_hz = static_cast<double>(span.count - 1) / (static_cast<double>(span.last - span.first) * 1e-9);
    out.push_back(std::move(topic));
  }
  return out;  // std::map keeps them sorted by name
}

Status ReadMcapImu(const std::string& path, const std::string& topic, ImuMessageSink& sink) {
  McapBag bag;
  if (auto ok = bag.Open(path); !ok) return ok;
  bool found = false;
  for (const auto& [id, channel] : bag.Channels()) {
    if (channel.first->topic != topic) continue;
    found = true;
    if (channel.second != kImuSchema)
      return InputError(Where(path) + "topic " + Quote(topic) + " is of type " +
                        (channel.second.empty() ? std::string("(no schema)") : Quote(channel.second)) +
                        ", not sensor_msgs/msg/Imu");
    if (channel.first->messageEncoding != kCdr)
      return InputError(Where(path) + "topic " + Quote(topic) + " has message encoding " +
                        Quote(channel.first->messageEncoding) + "; only cdr is read");
  }
  if (!found) return InputError(Where(path) + "no topic " + Quote(topic) + " (" + ImuTopicList(bag) + ")");

  std::optional<mcap::Status> problem;
  const auto on_problem = [&problem](const mcap::Status& s) {
    if (!problem) problem = s;
  };
  mcap::ReadMessageOptions options;
  options.topicFilter = [&topic](std::string_view t) { return t == topic; };
  // Log-time order through the message indexes; a file without them (written
  // unchunked, or without a summary) is read in its own order, which is the
  // order of arrival for a recorder.
  options.readOrder = bag.indexed() ? mcap::ReadMessageOptions::ReadOrder::LogTimeOrder
                                    : mcap::ReadMessageOptions::ReadOrder::FileOrder;
  const std::string where = Where(path) + "topic " + Quote(topic) + " message ";
  long long number = 0;  // from 1, in reading order
  auto view = bag.reader().readMessages(on_problem, options);
  for (auto it = view.begin(); it != view.end(); ++it) {
    if (problem) break;
    ++number;
    // The chunk's file offset: MCAP C++ 2.1.3 gives it as chunkOffset when it
    // reads through the message indexes, but in file order as offset (with
    // chunkOffset then the message's place inside the chunk).
    if (const auto& at = it->messageOffset; at.chunkOffset)
      if (auto ok = bag.CheckChunkCrc(bag.indexed() ? *at.chunkOffset : at.offset); !ok) return ok;
    const mcap::Message& m = it->message;
    ImuMessage message;
    const auto* data = reinterpret_cast<const std::uint8_t*>(m.data);
    if (auto ok = DecodeCdrImu(std::span<const std::uint8_t>(data, data ? m.dataSize : 0), message); !ok)
      return InputError(where + std::to_string(number) + ": " + ok.error().message);
    // rosbag2_storage_mcap writes the time the recorder received the message
    // as log_time (ns since the epoch).
    message.receive_stamp_ns = Nanoseconds(m.logTime);
    if (auto ok = sink.Add(message); !ok) return ok;
  }
  if (problem) return McapError(path, *problem);
  // No message is dropped silently. The library skips what it cannot reach (a
  // chunk whose record no longer reads, a message index that lists fewer
  // messages than its chunk holds: message indexes are under no CRC, and
  // neither is the data section when its CRC is 0) and a log time of 2^64 - 1
  // (its end time is exclusive). So the messages read are counted against what
  // the file declares for the topic: the Statistics record's channel counts,
  // else the message indexes'.
  long long declared = -1;
  if (const auto& statistics = bag.reader().statistics()) {
    declared = 0;
    for (const auto& [id, channel] : bag.Channels()) {
      if (channel.first->topic != topic) continue;
      const auto c = statistics->channelMessageCounts.find(id);
      if (c == statistics->channelMessageCounts.end()) {
        declared = -1;
        break;
      }
      declared += static_cast<long long>(c->second);
    }
  }
  if (declared < 0 && bag.indexed()) {
    auto spans = ChannelSpans(bag);
    if (!spans) return std::unexpected(spans.error());
    declared = 0;
    for (const auto& [id, channel] : bag.Channels())
      if (channel.first->topic == topic)
        if (const auto span = spans->find(id); span != spans->end()) declared += span->second.count;
  }
  if (declared >= 0 && number != declared)
    return InputError(Where(path) + "a corrupt MCAP file: topic " + Quote(topic) + " has " + std::to_string(declared) +
                      " messages by its " + (bag.reader().statistics() ? "statistics" : "message indexes") + ", and " +
                      std::to_string(number) +
                      " could be read (a chunk or message index is damaged, or a log time is 2^64 - 1)");
  return {};
}

}  // namespace sn
