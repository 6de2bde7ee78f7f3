#include "lib/bag/cdr_imu.h"

#include <array>
#include <bit>
#include <cstdio>
#include <string>
#include <string_view>
#include <type_traits>

namespace sn {
namespace {

// Encapsulation identifiers of plain CDR (OMG DDS-XTYPES 1.3, 7.6.3.1.2,
// Table 60): CDR_BE = {0x00, 0x00}, CDR_LE = {0x00, 0x01}. The two option
// bytes after them carry no information for plain CDR and are not checked.
constexpr std::size_t kEncapsulationSize = 4;

// The fields after the header, with their CDR sizes (float64 = 8 bytes).
constexpr std::size_t kQuaternion = 4, kCovariance = 9;

// Reads primitives from the bytes after the encapsulation header. CDR aligns a
// primitive of size n to a multiple of n (CORBA 3.0, 15.3.1.1), the origin
// being the first byte after the encapsulation header (DDS-XTYPES 1.3,
// 7.4.1.1.1 / DDS-RTPS 2.3, 10.2: "alignment is relative to the start of the
// serialized data").
class CdrCursor {
 public:
  CdrCursor(std::span<const std::uint8_t> body, bool little_endian) : body_(body), little_(little_endian) {}

  Status Align(std::size_t n, const char* field) {
    const std::size_t aligned = (pos_ + n - 1) / n * n;
    if (aligned > body_.size()) return Short(field, aligned - pos_);
    pos_ = aligned;
    return {};
  }

  template <typename T>
  Status Read(T& value, const char* field) {
    static_assert(sizeof(T) == 4 || sizeof(T) == 8);
    if (auto ok = Align(sizeof(T), field); !ok) return ok;
    if (body_.size() - pos_ < sizeof(T)) return Short(field, sizeof(T));
    using U = std::conditional_t<sizeof(T) == 4, std::uint32_t, std::uint64_t>;
    U raw = 0;
    for (std::size_t i = 0; i < sizeof(T); ++i) {
      const U byte = body_[pos_ + i];
      raw |= byte << (8 * (little_ ? i : sizeof(T) - 1 - i));
    }
    pos_ += sizeof(T);
    value = std::bit_cast<T>(raw);
    return {};
  }

  template <std::size_t N>
  Status ReadDoubles(std::array<double, N>& values, const char* field) {
    for (double& v : values)
      if (auto ok = Read(v, field); !ok) return ok;
    return {};
  }

  Status Skip(std::size_t count, const char* field) {
    double ignored = 0.0;
    for (std::size_t i = 0; i < count; ++i)
      if (auto ok = Read(ignored, field); !ok) return ok;
    return {};
  }

  // A CDR string (CORBA 3.0, 15.3.2.7): an unsigned long length counting the
  // terminating NUL, then that many bytes, the last of them NUL.
  Status ReadString(std::string_view& text, const char* field) {
    std::uint32_t length = 0;
    if (auto ok = Read(length, field); !ok) return ok;
    if (length == 0)
      return InputError(std::string(field) + ": string length 0 (a CDR string counts its terminating NUL)");
    if (length > body_.size() - pos_)
      return InputError(std::string(field) + ": string of " + std::to_string(length) + " bytes past the end (" +
                        std::to_string(body_.size() - pos_) + " bytes left)");
    const auto* chars = reinterpret_cast<const char*>(body_.data() + pos_);
    if (chars[length - 1] != '\0') return InputError(std::string(field) + ": string without its terminating NUL");
    text = std::string_view(chars, length - 1);
    if (text.find('\0') != std::string_view::npos) return InputError(std::string(field) + ": a NUL inside the string");
    pos_ += length;
    return {};
  }

  std::size_t remaining() const { return body_.size() - pos_; }

 private:
  Status Short(const char* field, std::size_t needed) const {
    return InputError(std::string(field) + ": message ends early (" + std::to_string(needed) + " more bytes needed, " +
                      std::to_string(body_.size() - pos_) + " left)");
  }

  std::span<const std::uint8_t> body_;
  bool little_;
  std::size_t pos_ = 0;
};

}  // namespace

Status DecodeCdrImu(std::span<const std::uint8_t> bytes, ImuMessage& out) {
  if (bytes.size() < kEncapsulationSize)
    return InputError("encapsulation header: message of " + std::to_string(bytes.size()) +
                      " bytes, shorter than the 4-byte CDR header");
  if (bytes[0] != 0x00 || bytes[1] > 0x01) {
    char id[16];
    std::snprintf(id, sizeof id, "0x%02x%02x", bytes[0], bytes[1]);
    return InputError(std::string("encapsulation header: kind ") + id +
                      " is not plain CDR (0x0000 big-endian or 0x0001 little-endian)");
  }
  CdrCursor in(bytes.subspan(kEncapsulationSize), bytes[1] == 0x01);

  // sensor_msgs/msg/Imu in declaration order (sensor_msgs/msg/Imu.msg,
  // std_msgs/msg/Header.msg, builtin_interfaces/msg/Time.msg).
  std::int32_t sec = 0;
  std::uint32_t nanosec = 0;
  if (auto ok = in.Read(sec, "header.stamp.sec"); !ok) return ok;
  if (auto ok = in.Read(nanosec, "header.stamp.nanosec"); !ok) return ok;
  // As rclcpp::Time(builtin_interfaces::msg::Time) does: sec * 1e9 + nanosec,
  // whatever nanosec is; the largest value (2^31 - 1) * 1e9 + 2^32 - 1 fits int64.
  out.header_stamp_ns = std::int64_t{sec} * 1'000'000'000 + std::int64_t{nanosec};
  if (auto ok = in.ReadString(out.frame_id, "header.frame_id"); !ok) return ok;

  if (auto ok = in.Skip(kQuaternion, "orientation"); !ok) return ok;
  if (auto ok = in.Skip(kCovariance, "orientation_covariance"); !ok) return ok;
  if (auto ok = in.ReadDoubles(out.angular_velocity, "angular_velocity"); !ok) return ok;
  std::array<double, kCovariance> covariance{};
  if (auto ok = in.ReadDoubles(covariance, "angular_velocity_covariance"); !ok) return ok;
  // sensor_msgs/msg/Imu.msg: "If you have no estimate for one of the data
  // elements ... please set element 0 of the associated covariance matrix to -1".
  out.has_angular_velocity = covariance[0] != -1.0;
  if (auto ok = in.ReadDoubles(out.linear_acceleration, "linear_acceleration"); !ok) return ok;
  if (auto ok = in.ReadDoubles(covariance, "linear_acceleration_covariance"); !ok) return ok;
  out.has_linear_acceleration = covariance[0] != -1.0;

  // The message ends 8-aligned; what may follow is padding of the serialized
  // payload to a multiple of 4 (DDS-XTYPES 1.3, 7.6.3.1.2, the options' two
  // low bits) and never a whole float64.
  if (in.remaining() >= 8)
    return InputError(std::to_string(in.remaining()) +
                      " bytes after linear_acceleration_covariance, more than alignment padding");
  return {};
}

}  // namespace sn
