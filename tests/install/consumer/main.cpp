// Consumer of the installed gyrocompass package: TRIAD and the static aligner on a noiseless
// static IMU with a known attitude; prints the heading and exits non-zero when it is off.
#include <cmath>
#include <cstdio>
#include <numbers>

#include "gyrocompass/estimator/alignment/static_aligner.hpp"
#include "gyrocompass/estimator/alignment/triad.hpp"
#include "gyrocompass/estimator/earth_model.hpp"
#include "gyrocompass/nmea/sentences.hpp"
#ifdef CONSUMER_HAS_TOPIC_TYPES
#include "gyrocompass.h"
#endif

namespace est = gyrocompass::estimator;

int main() {
  constexpr double kDeg = std::numbers::pi / 180.0;
  const double heading_deg = 123.4;
  const est::EarthModel earth(49.0, 0.0);
  const Eigen::Matrix3d R_nb =
      est::rotation_from_euler(-3.0 * kDeg, 5.0 * kDeg, heading_deg * kDeg);
  // A static IMU measures specific force -g and the earth rate, in body axes.
  const Eigen::Vector3d accel_b = R_nb.transpose() * (-earth.gravity_n_m_s2());
  const Eigen::Vector3d gyro_b = R_nb.transpose() * earth.omega_ie_n_rad_s();

  const auto triad =
      est::triad_attitude(accel_b, gyro_b, earth.gravity_n_m_s2(), earth.omega_ie_n_rad_s());
  if (!triad) {
    std::puts("consumer: TRIAD gave no solution");
    return 1;
  }
  const double triad_deg = triad->heading_rad / kDeg;

  est::StaticAligner aligner(est::AlignerConfig{.window_s = 5.0}, earth);
  for (int i = 0; i <= 600; ++i) {  // 6 s at 100 Hz
    aligner.add(
        est::ImuMeasurement{.t_ns = i * 10'000'000LL, .gyro_rad_s = gyro_b, .accel_m_s2 = accel_b});
  }
  const est::AlignmentSolution& s = aligner.solution();
  const double aligned_deg = s.attitude.heading_rad / kDeg;
  std::printf("consumer: triad heading %.6f deg, aligner %s heading %.6f deg (truth %.1f); %s",
              triad_deg, est::to_string(s.state), aligned_deg, heading_deg,
              gyrocompass::nmea::hdt(aligned_deg).c_str());
#ifdef CONSUMER_HAS_TOPIC_TYPES
  std::printf("consumer: topic type gyrocompass_Heading from the installed IDL, %zu bytes\n",
              sizeof(gyrocompass_Heading));
#endif
  const bool ok = std::abs(triad_deg - heading_deg) < 1e-6 &&
                  s.state == est::AlignmentState::kAligned &&
                  std::abs(aligned_deg - heading_deg) < 1e-6;
  return ok ? 0 : 1;
}
