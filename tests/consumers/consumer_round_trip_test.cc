// The robotics workflow end to end: a ROS 1 bag of sensor_msgs/Imu with known
// noise (white + bias random walk on every axis, gravity on z) is imported,
// run, and exported in every format; each file is then read by the parser its
// consumer uses (OpenVINS: its own ov_core::YamlParser). Expected values come from the simulated truth and from the
// consumers' documented conventions, never from our own output.
#include <gtest/gtest.h>
#include <rosbag/bag.h>

#include <opencv2/core/persistence.hpp>
#include <sdf/Imu.hh>
#include <sdf/Link.hh>
#include <sdf/Model.hh>
#include <sdf/Noise.hh>
#include <sdf/Root.hh>
#include <sdf/Sensor.hh>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "lib/bag/ros1_message_types.h"
#include "opencv_yaml_parse.h"  // third_party/open_vins: OpenVINS's own parser
#include "tests/support/run_command.h"

namespace sn {
namespace {

namespace fs = std::filesystem;
using test::RunSensornoise;
using test::Slurp;

// Truth of the simulated IMU, SI units, fs = 200 Hz.
constexpr double kRate = 200.0;
constexpr double kGyroN = 2e-3;    // rad/s/sqrt(Hz)
constexpr double kGyroK = 2e-4;    // rad/s^2/sqrt(Hz): crosses the white level at tau = sqrt(3) N/K = 17 s
constexpr double kAccelN = 4e-3;   // m/s^2/sqrt(Hz)
constexpr double kAccelK = 4e-4;   // m/s^3/sqrt(Hz): crossing at 17 s too
constexpr double kGravity = 9.81;  // m/s^2 on z; the bias of z rides on it
constexpr double kAccelBias[3] = {0.05, -0.03, 0.04};
constexpr int kMessages = 200 * 600;  // ten minutes

class ConsumerRoundTrip : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = fs::temp_directory_path() / ("sn-consumers-" + std::to_string(::getpid()));
    fs::create_directories(dir_);
    WriteBag((dir_ / "imu.bag").string());
  }
  static void TearDownTestSuite() { fs::remove_all(dir_); }
  static std::string Path(const std::string& name) { return (dir_ / name).string(); }

  // Discrete samples of white density N at fs have std N sqrt(fs); a random
  // walk of density K steps by K sqrt(dt) each sample.
  static void WriteBag(const std::string& path) {
    rosbag::Bag bag(path, rosbag::bagmode::Write);
    std::mt19937_64 rng(20261215);
    std::normal_distribution<double> unit;
    double gyro_walk[3] = {0, 0, 0}, accel_walk[3] = {0, 0, 0};
    const double dt = 1.0 / kRate;
    for (int k = 0; k < kMessages; ++k) {
      ros1::Imu m;
      const std::int64_t stamp_ns = 1'700'000'000'000'000'000LL + static_cast<std::int64_t>(k) * 5'000'000LL;
      m.header.stamp.fromNSec(static_cast<std::uint64_t>(stamp_ns));
      m.header.frame_id = "imu_link";
      m.orientation_covariance[0] = -1.0;  // no orientation
      double g[3], a[3];
      for (int i = 0; i < 3; ++i) {
        gyro_walk[i] += kGyroK * std::sqrt(dt) * unit(rng);
        accel_walk[i] += kAccelK * std::sqrt(dt) * unit(rng);
        g[i] = gyro_walk[i] + kGyroN * std::sqrt(kRate) * unit(rng);
        a[i] = kAccelBias[i] + accel_walk[i] + kAccelN * std::sqrt(kRate) * unit(rng) + (i == 2 ? kGravity : 0.0);
      }
      m.angular_velocity.x = g[0];
      m.angular_velocity.y = g[1];
      m.angular_velocity.z = g[2];
      m.linear_acceleration.x = a[0];
      m.linear_acceleration.y = a[1];
      m.linear_acceleration.z = a[2];
      ros::Time received;
      received.fromNSec(static_cast<std::uint64_t>(stamp_ns + 1'000'000));  // 1 ms transport delay
      bag.write("/imu0", received, m);
    }
    bag.close();
  }

  static fs::path dir_;
};
fs::path ConsumerRoundTrip::dir_;

// Both ground-station grammars: pymavlink's MAVParmDict.load (MAVProxy; ','
// read as a space, then exactly two fields) and Mission Planner's ParamFile
// (exactly two fields split at ',', ' ' or tab); '#' lines are comments.
std::map<std::string, double> ReadParamFile(const std::string& text, int& bad_lines) {
  std::map<std::string, double> params;
  std::istringstream in(text);
  bad_lines = 0;
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    std::string spaced = line;
    for (char& c : spaced)
      if (c == ',' || c == '\t') c = ' ';
    std::istringstream fields(spaced);
    std::string name, value, extra;
    fields >> name >> value;
    if (name.empty() || value.empty() || (fields >> extra)) {
      ++bad_lines;
      continue;
    }
    char* end = nullptr;
    const double v = std::strtod(value.c_str(), &end);
    if (*end != '\0') {
      ++bad_lines;
      continue;
    }
    params[name] = v;
  }
  return params;
}

TEST_F(ConsumerRoundTrip, ImportRunExportAndEveryConsumerReadsItsFile) {
  auto r = RunSensornoise("import " + Path("imu.bag") + " --list");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("/imu0"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find(std::to_string(kMessages)), std::string::npos) << r.out;
  r = RunSensornoise("import " + Path("imu.bag") + " -o " + Path("imu.h5"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = RunSensornoise("run --quiet " + Path("imu.h5") + " -o " + Path("out"));
  ASSERT_TRUE(r.exit_code == 0 || r.exit_code == 5) << r.err;
  const std::string params = Path("out/params.yaml");
  std::map<std::string, std::string> files;
  for (const char* format :
       {"kalibr", "openvins", "vins", "px4", "px4-qgc", "ardupilot", "gtsam", "gazebo", "sdf", "json"}) {
    // OpenVINS's file under the name its configurations give it.
    const std::string file =
        std::string(format) == "openvins" ? Path("kalibr_imu_chain.yaml") : Path(std::string("export.") + format);
    r = RunSensornoise("export " + params + " --format " + format + " -o " + file);
    ASSERT_EQ(r.exit_code, 0) << format << ": " << r.err;
    files[format] = file;
  }

  // Kalibr: PyYAML safe_load, then ImuParameters' own checks (every value a
  // float > 0, rostopic a string, both sensors present).
  const std::string check = Path("kalibr_check.py");
  std::ofstream(check) << "import sys, yaml\n"
                          "d = yaml.safe_load(open(sys.argv[1]))\n"
                          "keys = ['accelerometer_noise_density', 'accelerometer_random_walk',\n"
                          "        'gyroscope_noise_density', 'gyroscope_random_walk', 'update_rate']\n"
                          "for k in keys:\n"
                          "    assert isinstance(d[k], float) and d[k] > 0.0, (k, d.get(k))\n"
                          "assert isinstance(d['rostopic'], str)\n"
                          "print(' '.join(repr(d[k]) for k in keys), d['rostopic'])\n";
  const std::string out_file = Path("kalibr_check.out");
  ASSERT_EQ(
      std::system((std::string(SN_PYTHON) + " " + check + " " + files["kalibr"] + " > " + out_file + " 2>&1").c_str()),
      0)
      << Slurp(out_file) << Slurp(files["kalibr"]);
  std::istringstream kalibr(Slurp(out_file));
  double acc_n = 0, acc_k = 0, gyro_n = 0, gyro_k = 0, update_rate = 0;
  std::string topic;
  kalibr >> acc_n >> acc_k >> gyro_n >> gyro_k >> update_rate >> topic;
  EXPECT_EQ(topic, "/imu0");
  EXPECT_NEAR(update_rate, kRate, 1e-6);
  // 120000 samples: the white level's relative standard error is well under 1 %;
  // the random walks over ten minutes to about 30 %.
  EXPECT_NEAR(gyro_n / kGyroN, 1.0, 0.05);
  EXPECT_NEAR(acc_n / kAccelN, 1.0, 0.05);
  EXPECT_NEAR(gyro_k / kGyroK, 1.0, 0.5);
  EXPECT_NEAR(acc_k / kAccelK, 1.0, 0.5);

  // OpenVINS: its own parser (ov_core::YamlParser, vendored in
  // third_party/open_vins), called as VioManagerOptions and StateOptions call it:
  // an estimator config naming the IMU file, every imu0 key they read, and
  // successful() false if one were missing. The defaults differ from what the
  // file must hold, so a key that is read changes its value.
  std::ofstream(Path("estimator_config.yaml")) << "%YAML:1.0\nrelative_config_imu: \"kalibr_imu_chain.yaml\"\n";
  {
    ov_core::YamlParser parser(Path("estimator_config.yaml"));
    double sigma_w = -1.0, sigma_wb = -1.0, sigma_a = -1.0, sigma_ab = -1.0;
    parser.parse_external("relative_config_imu", "imu0", "gyroscope_noise_density", sigma_w);
    parser.parse_external("relative_config_imu", "imu0", "gyroscope_random_walk", sigma_wb);
    parser.parse_external("relative_config_imu", "imu0", "accelerometer_noise_density", sigma_a);
    parser.parse_external("relative_config_imu", "imu0", "accelerometer_random_walk", sigma_ab);
    std::string model = "none";
    parser.parse_external("relative_config_imu", "imu0", "model", model);
    Eigen::Matrix3d Tw = Eigen::Matrix3d::Zero(), Ta = Eigen::Matrix3d::Zero(), R_IMUtoACC = Eigen::Matrix3d::Zero(),
                    R_IMUtoGYRO = Eigen::Matrix3d::Zero(), Tg = Eigen::Matrix3d::Constant(7.0);
    parser.parse_external("relative_config_imu", "imu0", "Tw", Tw);
    parser.parse_external("relative_config_imu", "imu0", "Ta", Ta);
    parser.parse_external("relative_config_imu", "imu0", "R_IMUtoACC", R_IMUtoACC);
    parser.parse_external("relative_config_imu", "imu0", "R_IMUtoGYRO", R_IMUtoGYRO);
    parser.parse_external("relative_config_imu", "imu0", "Tg", Tg);
    Eigen::Matrix4d T_i_b = Eigen::Matrix4d::Zero();
    parser.parse_external("relative_config_imu", "imu0", "T_i_b", T_i_b);
    double update_rate = 0.0;
    parser.parse_external("relative_config_imu", "imu0", "update_rate", update_rate);
    EXPECT_TRUE(parser.successful()) << Slurp(files["openvins"]);
    EXPECT_NEAR(sigma_w / gyro_n, 1.0, 1e-5);
    EXPECT_NEAR(sigma_wb / gyro_k, 1.0, 1e-5);
    EXPECT_NEAR(sigma_a / acc_n, 1.0, 1e-5);
    EXPECT_NEAR(sigma_ab / acc_k, 1.0, 1e-5);
    EXPECT_EQ(model, "kalibr");
    for (const Eigen::Matrix3d* m : {&Tw, &Ta, &R_IMUtoACC, &R_IMUtoGYRO}) EXPECT_TRUE(m->isIdentity(0.0)) << *m;
    EXPECT_TRUE(Tg.isZero(0.0)) << Tg;
    EXPECT_TRUE(T_i_b.isIdentity(0.0)) << T_i_b;
    EXPECT_NEAR(update_rate, kRate, 1e-9);
  }

  // PX4 and ArduPilot: the ground stations' grammar, discrete values at each
  // EKF's rate (PX4 100 Hz; EKF3 1/0.012 s).
  for (const auto& [format, f_ekf] : {std::pair<const char*, double>{"px4", 100.0}, {"ardupilot", 1.0 / 0.012}}) {
    int bad = 0;
    const auto p = ReadParamFile(Slurp(files[format]), bad);
    EXPECT_EQ(bad, 0) << Slurp(files[format]);
    ASSERT_EQ(p.size(), 4u) << Slurp(files[format]);
    const bool px4 = std::string(format) == "px4";
    EXPECT_NEAR(p.at(px4 ? "EKF2_GYR_NOISE" : "EK3_GYRO_P_NSE") / (gyro_n * std::sqrt(f_ekf)), 1.0, 1e-5);
    EXPECT_NEAR(p.at(px4 ? "EKF2_ACC_B_NOISE" : "EK3_ABIAS_P_NSE") / (acc_k * std::sqrt(f_ekf)), 1.0, 1e-5);
  }

  // VINS-Mono / VINS-Fusion: OpenCV's FileStorage at the top level, as its
  // readParameters does (fsSettings["acc_n"] >> ACC_N); discrete stds at the IMU
  // rate, white x sqrt(2 fs) for its mid-point average of two samples, bias
  // random walk x sqrt(fs).
  {
    cv::FileStorage vins(files["vins"], cv::FileStorage::READ);
    ASSERT_TRUE(vins.isOpened()) << Slurp(files["vins"]);
    for (const char* key : {"acc_n", "acc_w", "gyr_n", "gyr_w"}) EXPECT_TRUE(vins[key].isReal()) << key;
    EXPECT_NEAR(static_cast<double>(vins["gyr_n"]) / (gyro_n * std::sqrt(2.0 * kRate)), 1.0, 1e-5);
    EXPECT_NEAR(static_cast<double>(vins["acc_n"]) / (acc_n * std::sqrt(2.0 * kRate)), 1.0, 1e-5);
    EXPECT_NEAR(static_cast<double>(vins["gyr_w"]) / (gyro_k * std::sqrt(kRate)), 1.0, 1e-5);
    EXPECT_NEAR(static_cast<double>(vins["acc_w"]) / (acc_k * std::sqrt(kRate)), 1.0, 1e-5);
  }

  // GTSAM: IMUKittiExampleGPS's loadKittiData reads its IMU metadata file as
  // getline (the header, skipped), getline, then sscanf "%lf" x 12 of that line:
  // the body pose (identity), the continuous white densities, the integration
  // sigma, the bias's per-sample std K sqrt(dt), and dt.
  {
    std::istringstream in(Slurp(files["gtsam"]));
    std::string line;
    std::getline(in, line);  // ignore the first line
    std::getline(in, line);
    double v[12];
    const int scanned = std::sscanf(line.c_str(), "%lf %lf %lf %lf %lf %lf %lf %lf %lf %lf %lf %lf", &v[0], &v[1],
                                    &v[2], &v[3], &v[4], &v[5], &v[6], &v[7], &v[8], &v[9], &v[10], &v[11]);
    ASSERT_EQ(scanned, 12) << Slurp(files["gtsam"]);
    for (int i = 0; i < 6; ++i) EXPECT_EQ(v[i], 0.0) << i;  // Pose3::Expmap(0) = identity, which the example requires
    EXPECT_NEAR(v[6] / acc_n, 1.0, 1e-5);
    EXPECT_NEAR(v[7] / gyro_n, 1.0, 1e-5);
    EXPECT_EQ(v[8], 0.0);
    EXPECT_NEAR(v[9] / (acc_k / std::sqrt(kRate)), 1.0, 1e-5);
    EXPECT_NEAR(v[10] / (gyro_k / std::sqrt(kRate)), 1.0, 1e-5);
    EXPECT_NEAR(v[11] * kRate, 1.0, 1e-5);
  }

  // QGroundControl: ParameterManager::readParametersFromStream's grammar. A line
  // not starting with '#' splits at tabs into exactly five fields (a line of
  // another count is skipped), the first the vehicle's system id (1, or QGC
  // refuses the whole file), then the component, name, value, MAV_PARAM_TYPE.
  {
    std::istringstream in(Slurp(files["px4-qgc"]));
    std::map<std::string, double> qgc;
    int data_lines = 0;
    for (std::string line; std::getline(in, line);) {
      if (line.rfind("#", 0) == 0) continue;
      std::vector<std::string> fields;
      std::size_t start = 0;
      for (std::size_t tab; (tab = line.find('\t', start)) != std::string::npos; start = tab + 1)
        fields.push_back(line.substr(start, tab - start));
      fields.push_back(line.substr(start));
      ++data_lines;
      ASSERT_EQ(fields.size(), 5u) << line;
      EXPECT_EQ(fields[0], "1");
      EXPECT_EQ(fields[1], "1");
      EXPECT_EQ(fields[4], "9");  // MAV_PARAM_TYPE_REAL32
      qgc[fields[2]] = std::stod(fields[3]);
    }
    EXPECT_EQ(data_lines, 4);
    const auto px4 = [&] {
      int bad = 0;
      return ReadParamFile(Slurp(files["px4"]), bad);
    }();
    for (const auto& [name, value] : px4) EXPECT_EQ(qgc.at(name), value) << name;
  }

  // gz-sim: libsdformat reads the <sensor type="imu"> block inside a link.
  sdf::Root root;
  const std::string sdf_text =
      "<?xml version=\"1.0\"?><sdf version=\"1.9\"><model name=\"m\"><link name=\"imu_link\">" + Slurp(files["sdf"]) +
      "</link></model></sdf>";
  const sdf::Errors errors = root.LoadSdfString(sdf_text);
  ASSERT_TRUE(errors.empty()) << errors.front().Message() << "\n" << Slurp(files["sdf"]);
  const sdf::Model* model = root.Model();
  ASSERT_NE(model, nullptr);
  const sdf::Sensor* sensor = model->LinkByIndex(0)->SensorByIndex(0);
  ASSERT_NE(sensor, nullptr);
  ASSERT_NE(sensor->ImuSensor(), nullptr);
  const sdf::Imu& imu = *sensor->ImuSensor();
  EXPECT_EQ(imu.AngularVelocityZNoise().Type(), sdf::NoiseType::GAUSSIAN);
  EXPECT_NEAR(imu.AngularVelocityXNoise().StdDev() / (gyro_n * std::sqrt(kRate)), 1.0, 1e-5);
  EXPECT_NEAR(imu.LinearAccelerationZNoise().DynamicBiasStdDev() / acc_k, 1.0, 1e-5);
  EXPECT_GT(imu.LinearAccelerationZNoise().DynamicBiasCorrelationTime(), 0.0);
  // Gravity is not a turn-on bias: what is left is the biases' size (< 0.1 m/s^2 here).
  EXPECT_LT(imu.LinearAccelerationZNoise().BiasStdDev(), 0.1);
  EXPECT_NEAR(sensor->UpdateRate(), kRate, 1e-9);

  // RotorS: the plugin block, read by libsdformat as a model's <plugin>, with
  // upstream's element names and the placeholders the user must fill in.
  sdf::Root rotors;
  const sdf::Errors rotors_errors =
      rotors.LoadSdfString("<?xml version=\"1.0\"?><sdf version=\"1.9\"><model name=\"m\"><link name=\"imu_link\"/>" +
                           Slurp(files["gazebo"]) + "</model></sdf>");
  ASSERT_TRUE(rotors_errors.empty()) << rotors_errors.front().Message();
  sdf::ElementPtr plugin = rotors.Element()->GetElement("model")->GetElement("plugin");
  ASSERT_NE(plugin, nullptr);
  for (const char* name :
       {"gyroscopeNoiseDensity", "gyroscopeBiasRandomWalk", "gyroscopeBiasCorrelationTime", "gyroscopeTurnOnBiasSigma",
        "accelerometerNoiseDensity", "accelerometerRandomWalk", "accelerometerBiasCorrelationTime",
        "accelerometerTurnOnBiasSigma", "linkName", "robotNamespace"})
    EXPECT_TRUE(plugin->HasElement(name)) << name;
  EXPECT_NEAR(plugin->Get<double>("gyroscopeNoiseDensity") / gyro_n, 1.0, 1e-5);
  EXPECT_LT(plugin->Get<double>("accelerometerTurnOnBiasSigma"), 0.1);
  EXPECT_EQ(plugin->Get<std::string>("linkName"), "FILL_IN_imu_link");
}

}  // namespace
}  // namespace sn
