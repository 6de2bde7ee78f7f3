// GTSAM's IMU metadata file, the one its IMUKittiExampleGPS (C++ and Python)
// reads: the first line is a header the example skips, the second twelve
// whitespace-separated numbers it scans with "%lf" x 12 into
//   BodyPtx BodyPty BodyPtz BodyPrx BodyPry BodyPrz  (the IMU's pose in the
//     body frame, Pose3::Expmap; the example requires identity: zeros)
//   AccelerometerSigma GyroscopeSigma  (continuous white densities N: the
//     example sets PreintegrationParams accelerometerCovariance and
//     gyroscopeCovariance to sigma^2 I)
//   IntegrationSigma  (integrationCovariance: the position-from-velocity
//     integration error, not a sensor term: 0)
//   AccelerometerBiasSigma GyroscopeBiasSigma  (the bias's std per IMU sample:
//     the example's bias BetweenFactor over n samples has sigma sqrt(n) times
//     it, so a random walk K gives K sqrt(dt) = K / sqrt(fs))
//   AverageDeltaT  (1/fs)
// The example reads nothing after the second line: the conventions, the
// mapping notes and the CombinedImuFactor values (biasAccCovariance,
// biasOmegaCovariance = K^2 I, continuous) follow it as comment lines.
#include <cmath>
#include <string>
#include <tuple>

#include "exports/export_renderers.h"
#include "exports/export_text.h"

namespace sn::export_render {

Expected<ExportDocument> Gtsam(const Inputs& in) {
  for (const auto& [r, kind, flag] :
       {std::tuple{in.gyro, "gyroscope", "--gyro-from"}, std::tuple{in.accel, "accelerometer", "--accel-from"}})
    if (r == nullptr)
      return InputError(std::string("export --format gtsam: the model has no ") + kind +
                        " channel, and GTSAM's metadata line holds both sensors (a sigma of 0 makes its "
                        "preintegration covariance singular); give " +
                        flag + " PARAMS.yaml with a fitted " + kind);
  using export_text::Number;
  const ExportOptions& o = in.options;
  const double dt = 1.0 / o.sample_rate_hz, root_dt = std::sqrt(dt);
  ExportDocument doc;
  std::string& s = doc.text;
  s += "BodyPtx BodyPty BodyPtz BodyPrx BodyPry BodyPrz AccelerometerSigma GyroscopeSigma IntegrationSigma "
       "AccelerometerBiasSigma GyroscopeBiasSigma AverageDeltaT\n";
  s += "0 0 0 0 0 0 " + Number(in.accel->noise_density) + " " + Number(in.gyro->noise_density) + " 0 " +
       Number(in.accel->random_walk * root_dt) + " " + Number(in.gyro->random_walk * root_dt) + " " + Number(dt) + "\n";
  s += HeaderLines("#", o, "GTSAM IMU metadata (the KittiEquivBiasedImu_metadata.txt of IMUKittiExampleGPS)");
  s += "# Conventions: line 1 names the fields, line 2 holds them (the example reads these two lines only).\n"
       "# AccelerometerSigma, GyroscopeSigma: continuous white densities N [m/s^2/sqrt(Hz), rad/s/sqrt(Hz)]:\n"
       "# PreintegrationParams accelerometerCovariance = sigma^2 I, gyroscopeCovariance = sigma^2 I.\n"
       "# AccelerometerBiasSigma, GyroscopeBiasSigma: the bias random walk's std per IMU sample, K*sqrt(dt)\n"
       "# [m/s^2, rad/s] (the example's bias BetweenFactor over n samples: sqrt(n) * sigma).\n"
       "# IntegrationSigma 0 (not a sensor term); the IMU pose in the body frame: identity.\n";
  s += "# PreintegrationCombinedParams (CombinedImuFactor), continuous: accelerometerCovariance = " +
       Number(in.accel->noise_density * in.accel->noise_density) +
       " I, gyroscopeCovariance = " + Number(in.gyro->noise_density * in.gyro->noise_density) +
       " I, biasAccCovariance = " + Number(in.accel->random_walk * in.accel->random_walk) +
       " I, biasOmegaCovariance = " + Number(in.gyro->random_walk * in.gyro->random_walk) + " I\n";
  s += NoteLines("#", in.channels);
  return doc;
}

}  // namespace sn::export_render
