// Writes sensor_msgs/msg/Imu messages in CDR (little-endian, as rosbag2 stores
// them) with an independent serializer, @foxglove/rosmsg2-serialization, for
// the tests of lib/bag/cdr_imu.cc. Each message goes to <name>.cdr; the inputs
// go to manifest.txt, one line per message, which the tests compare against:
//   name sec nanosec frame_id, then the 37 float64 in wire order: orientation
//   x y z w, orientation_covariance[9], angular_velocity x y z,
//   angular_velocity_covariance[9], linear_acceleration x y z,
//   linear_acceleration_covariance[9]
// frame_id is written as "-" when empty (fixture frame ids are ASCII without
// spaces). Numbers are JavaScript's shortest round-trip form.
//
// Usage: node make_imu_fixtures.js OUTPUT_FOLDER
// (with @foxglove/rosmsg and @foxglove/rosmsg2-serialization installed).
"use strict";
const fs = require("fs");
const path = require("path");
const { parse } = require("@foxglove/rosmsg");
const { MessageWriter, MessageReader } = require("@foxglove/rosmsg2-serialization");

// sensor_msgs/msg/Imu and its dependencies as ros2 interface show prints them
// (constants and comments left out; they do not change the encoding).
const definition = `
std_msgs/Header header
geometry_msgs/Quaternion orientation
float64[9] orientation_covariance
geometry_msgs/Vector3 angular_velocity
float64[9] angular_velocity_covariance
geometry_msgs/Vector3 linear_acceleration
float64[9] linear_acceleration_covariance
================================================================================
MSG: std_msgs/Header
builtin_interfaces/Time stamp
string frame_id
================================================================================
MSG: builtin_interfaces/Time
int32 sec
uint32 nanosec
================================================================================
MSG: geometry_msgs/Quaternion
float64 x
float64 y
float64 z
float64 w
================================================================================
MSG: geometry_msgs/Vector3
float64 x
float64 y
float64 z
`;

const types = parse(definition, { ros2: true });
const writer = new MessageWriter(types);
const reader = new MessageReader(types);

function covariance(first, step) {
  const c = [];
  for (let i = 0; i < 9; ++i) c.push(i === 0 ? first : first + step * i);
  return c;
}

const messages = [];
function add(name, sec, nanosec, frame_id, av, avCov0, la, laCov0, orientation, orCov0) {
  messages.push({
    name,
    msg: {
      header: { stamp: { sec, nanosec }, frame_id },
      orientation: { x: orientation[0], y: orientation[1], z: orientation[2], w: orientation[3] },
      orientation_covariance: covariance(orCov0, 0.5),
      angular_velocity: { x: av[0], y: av[1], z: av[2] },
      angular_velocity_covariance: covariance(avCov0, 0.25),
      linear_acceleration: { x: la[0], y: la[1], z: la[2] },
      linear_acceleration_covariance: covariance(laCov0, 0.125),
    },
  });
}

// A typical message: gyro at rest with a small bias, gravity on z.
add("imu_typical", 1700000000, 123456789, "imu_link",
    [0.001, -0.002, 0.0035], 1e-6, [0.05, -0.12, 9.80665], 4e-4,
    [0.0, 0.0, 0.7071067811865476, 0.7071067811865476], 0.01);
// Every field marked absent per sensor_msgs/msg/Imu (covariance[0] = -1).
add("imu_absent", 12, 999999999, "base_imu",
    [0, 0, 0], -1, [0, 0, 0], -1, [0, 0, 0, 1], -1);
// Only the accelerometer present; negative seconds (int32) and the stamp limits.
add("imu_accel_only", -5, 0, "accel",
    [0, 0, 0], -1, [-9.81, 0.25, 1e-300], 0, [0, 0, 0, 1], -1);
// Extremes of float64: the largest finite, the smallest subnormal, minus zero.
add("imu_extremes", 2147483647, 4294967295, "x",
    [1.7976931348623157e308, 5e-324, -0], 2.5, [-1.7976931348623157e308, -5e-324, 123456.789], 0.5,
    [1, 2, 3, 4], 0);
// frame_id lengths 0..8: the string's length decides the padding before the
// float64 orientation (alignment 8 from the end of the encapsulation header).
const letters = "abcdefgh";
for (let n = 0; n <= 8; ++n) {
  const k = n + 1;
  add(`imu_frame_len${n}`, 100 + n, 1000 * k, letters.slice(0, n),
      [0.1 * k, -0.01 * k, 0.001 * k], 0.5 * k, [1.5 * k, -2.25 * k, 9.75 + k], 0.125 * k,
      [0.5, -0.5, 0.5, -0.5], 0.03125 * k);
}

const outDir = process.argv[2];
if (!outDir) {
  console.error("usage: node make_imu_fixtures.js OUTPUT_FOLDER");
  process.exit(2);
}
fs.mkdirSync(outDir, { recursive: true });
const lines = [];
for (const { name, msg } of messages) {
  const bytes = writer.writeMessage(msg);
  // The serializer's own reader must give the inputs back (a check of the
  // fixture, independent of our decoder).
  const back = reader.readMessage(bytes);
  // (The reader gives fixed arrays as Float64Array; compare them as arrays,
  // and -0 as itself, which JSON would turn into 0.)
  const plain = (v) => JSON.stringify(v, (k, x) =>
    ArrayBuffer.isView(x) ? Array.from(x) : Object.is(x, -0) ? "-0" : x);
  if (plain(back) !== plain(msg)) {
    throw new Error(`${name}: round trip differs`);
  }
  fs.writeFileSync(path.join(outDir, `${name}.cdr`), bytes);
  const h = msg.header;
  const f = (v) => (Object.is(v, -0) ? "-0" : String(v));
  const o = msg.orientation, w = msg.angular_velocity, a = msg.linear_acceleration;
  lines.push([
    name, h.stamp.sec, h.stamp.nanosec, h.frame_id === "" ? "-" : h.frame_id,
    ...[o.x, o.y, o.z, o.w].map(f), ...msg.orientation_covariance.map(f),
    ...[w.x, w.y, w.z].map(f), ...msg.angular_velocity_covariance.map(f),
    ...[a.x, a.y, a.z].map(f), ...msg.linear_acceleration_covariance.map(f),
  ].join(" "));
}
fs.writeFileSync(path.join(outDir, "manifest.txt"),
  "# name sec nanosec frame_id orientation[4] orientation_covariance[9] angular_velocity[3] " +
  "angular_velocity_covariance[9] linear_acceleration[3] linear_acceleration_covariance[9] " +
  "(written by make_imu_fixtures.js; frame_id - = empty)\n" +
  lines.join("\n") + "\n");
