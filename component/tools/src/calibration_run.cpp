#include "gyrocompass/tools/calibration_run.hpp"

#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <numbers>

#include "gyrocompass/common/text.hpp"
#include "gyrocompass/common/units.hpp"
#include "gyrocompass/estimator/noise_model.hpp"
#include "gyrocompass/runtime/imu_measurement.hpp"
#include "gyrocompass/tools/sample_loop.hpp"

namespace gyrocompass::tools {
namespace {

constexpr double kDegHPerRadS = common::kDegPerRad * 3600.0;
// 1 mg = 1e-3 standard gravity: the datasheet unit, not local gravity.
constexpr double kMgPerM_S2 = 1.0 / (1e-3 * common::kStandardGravity_m_s2);

using common::format;

nlohmann::json vec(const Eigen::Vector3d& v) { return nlohmann::json::array({v[0], v[1], v[2]}); }

double arw_deg_sqrt_h(double rad_sqrt_s) {
  return rad_sqrt_s / estimator::NoiseModel::from_datasheet(1.0, 1.0).gyro_arw_rad_sqrt_s;
}
double noise_mg_sqrt_hz(double m_s_sqrt_s) {
  return m_s_sqrt_s / estimator::NoiseModel::from_datasheet(1.0, 1.0).accel_vrw_m_s_sqrt_s;
}

}  // namespace

std::string CalibrationRun::refusal() const {
  std::string text = result.reason;
  if (result.poses < result.poses_needed && !rejections.empty()) {
    text += "; not poses:";
    for (const auto& r : rejections) text += " " + r + ";";
    text.pop_back();
  }
  return text;
}

CalibrationRun run_calibration(hal::ImuSource& source, const CalibrationRunOptions& options) {
  const estimator::EarthModel earth(options.latitude_deg, options.height_m);
  estimator::StaticDetector detector(options.detector, earth);
  CalibrationRun run;
  run.source_description = source.describe();
  run.latitude_deg = options.latitude_deg;
  run.height_m = options.height_m;
  const ReadSummary summary = read_all(
      source, [&](const hal::ImuSample& s) { detector.add(runtime::to_measurement(s)); },
      options.stop);
  detector.finish();
  run.source_health = source.health();
  run.samples = summary.samples;
  run.invalid_samples = detector.invalid_samples();
  run.rate_hz = summary.rate_hz;
  run.duration_s = static_cast<double>(summary.last_t_ns - summary.first_t_ns) * 1e-9 +
                   (summary.rate_hz > 0.0 ? 1.0 / summary.rate_hz : 0.0);
  run.stopped = summary.stopped;
  run.poses = detector.poses();
  run.intervals = detector.intervals();
  run.rejections = detector.rejection_summary();
  run.gyro_variance_ratio = detector.gyro_variance_ratio();
  run.accel_variance_ratio = detector.accel_variance_ratio();
  run.result = estimator::calibrate_biases(run.poses, earth, options.calibration);
  return run;
}

std::string calibration_text(const CalibrationRun& run) {
  const auto& r = run.result;
  std::string out;
  out += "source: " + run.source_description + "\n";
  out += format("samples: %llu (%llu invalid), %.1f s at %.2f Hz; latitude %.6g deg, height %g m\n",
                static_cast<unsigned long long>(run.samples),
                static_cast<unsigned long long>(run.invalid_samples), run.duration_s, run.rate_hz,
                run.latitude_deg, run.height_m);
  out += format("static poses: %zu found (need %zu)\n", run.poses.size(), r.poses_needed);
  const bool have_residuals = r.residuals.size() == run.poses.size();
  out += "   #   start_s    dur_s";
  if (have_residuals) {
    out += "  accel_res_mg  gyro_mag_res_deg_h  gyro_vert_res_deg_h  weight_a  weight_g";
  }
  out += "\n";
  for (std::size_t i = 0; i < run.poses.size(); ++i) {
    const auto& p = run.poses[i];
    out += format("  %2zu  %8.2f  %7.2f", i + 1, static_cast<double>(p.t_start_ns) * 1e-9,
                  p.duration_s);
    if (have_residuals) {
      const auto& res = r.residuals[i];
      out += format("  %12.5f  %18.5f  %19.5f  %8.3f  %8.3f", res.accel_magnitude_m_s2 * kMgPerM_S2,
                    res.gyro_magnitude_rad_s * kDegHPerRadS, res.gyro_vertical_rad_s * kDegHPerRadS,
                    res.accel_weight, res.gyro_weight);
    }
    out += "\n";
  }
  for (const auto& line : run.rejections) out += "not a pose: " + line + "\n";
  if (!r.ok) {
    out += "calibration refused: " + r.reason + "\n";
    return out;
  }
  out += format("method %s, accelerometer model %s\n", estimator::to_string(r.method),
                estimator::to_string(r.accel_model));
  const auto axes = [&](const char* label, const Eigen::Vector3d& v, const Eigen::Vector3d& s,
                        double scale, const char* unit, const char* fmt) {
    std::string line = format("%-11s [%s]:", label, unit);
    for (int i = 0; i < 3; ++i) {
      line += format("  %c ", "xyz"[i]);
      line += format(fmt, v[i] * scale, s[i] * scale);
    }
    return line + "\n";
  };
  out += axes("gyro bias", r.gyro_bias_rad_s, r.gyro_bias_std_rad_s, kDegHPerRadS, "deg/h",
              "%+.4f +- %.4f");
  out += axes("", r.gyro_bias_rad_s, r.gyro_bias_std_rad_s, 1.0, "rad/s", "%+.4e +- %.2e");
  out += axes("accel bias", r.accel_bias_m_s2, r.accel_bias_std_m_s2, kMgPerM_S2, "mg",
              "%+.4f +- %.4f");
  out += axes("", r.accel_bias_m_s2, r.accel_bias_std_m_s2, 1.0, "m/s^2", "%+.4e +- %.2e");
  if (r.accel_model == estimator::AccelModel::kScaleMisalignment) {
    out += "accel matrix M (corrected = M (raw - bias)), 1-sigma:\n";
    for (int i = 0; i < 3; ++i) {
      out += format("  [%.7f %.7f %.7f]  +- [%.1e %.1e %.1e]\n", r.accel_matrix(i, 0),
                    r.accel_matrix(i, 1), r.accel_matrix(i, 2), r.accel_matrix_std(i, 0),
                    r.accel_matrix_std(i, 1), r.accel_matrix_std(i, 2));
    }
  }
  out += format(
      "residual RMS: accel %.5f mg, gyro %.5f deg/h; chi2/dof %.2f (accel), %.2f (gyro); "
      "condition number %.3g (accel), %.3g (gyro)\n",
      r.accel_residual_rms_m_s2 * kMgPerM_S2, r.gyro_residual_rms_rad_s * kDegHPerRadS,
      r.accel_chi2_dof, r.gyro_chi2_dof, r.accel_condition, r.gyro_condition);
  out += format("noise %s: gyro %.4g deg/sqrt(h), accel %.4g mg/sqrt(Hz)\n",
                r.noise_measured ? "measured in the poses" : "from the noise model",
                arw_deg_sqrt_h(r.gyro_density_rad_sqrt_s),
                noise_mg_sqrt_hz(r.accel_density_m_s_sqrt_s));
  return out;
}

nlohmann::json calibration_json(const CalibrationRun& run) {
  const auto& r = run.result;
  nlohmann::json j;
  j["ok"] = r.ok;
  j["reason"] = r.ok ? "" : run.refusal();
  j["method"] = estimator::to_string(r.method);
  j["accel_model"] = estimator::to_string(r.accel_model);
  j["source"] = run.source_description;
  j["samples"] = run.samples;
  j["invalid_samples"] = run.invalid_samples;
  j["rate_hz"] = run.rate_hz;
  j["latitude_deg"] = run.latitude_deg;
  j["height_m"] = run.height_m;
  j["pose_count"] = run.poses.size();
  j["poses_needed"] = r.poses_needed;
  j["gyro_bias_rad_s"] = vec(r.gyro_bias_rad_s);
  j["gyro_bias_std_rad_s"] = vec(r.gyro_bias_std_rad_s);
  j["accel_bias_m_s2"] = vec(r.accel_bias_m_s2);
  j["accel_bias_std_m_s2"] = vec(r.accel_bias_std_m_s2);
  j["accel_matrix"] = nlohmann::json::array({vec(r.accel_matrix.row(0).transpose()),
                                             vec(r.accel_matrix.row(1).transpose()),
                                             vec(r.accel_matrix.row(2).transpose())});
  j["accel_residual_rms_m_s2"] = r.accel_residual_rms_m_s2;
  j["gyro_residual_rms_rad_s"] = r.gyro_residual_rms_rad_s;
  j["accel_chi2_dof"] = r.accel_chi2_dof;
  j["gyro_chi2_dof"] = r.gyro_chi2_dof;
  j["accel_condition"] = std::isfinite(r.accel_condition) ? nlohmann::json(r.accel_condition)
                                                          : nlohmann::json(nullptr);
  j["gyro_condition"] =
      std::isfinite(r.gyro_condition) ? nlohmann::json(r.gyro_condition) : nlohmann::json(nullptr);
  j["noise_measured"] = r.noise_measured;
  j["gyro_arw_deg_sqrt_h"] = arw_deg_sqrt_h(r.gyro_density_rad_sqrt_s);
  j["accel_noise_mg_sqrt_hz"] = noise_mg_sqrt_hz(r.accel_density_m_s_sqrt_s);
  nlohmann::json poses = nlohmann::json::array();
  for (std::size_t i = 0; i < run.poses.size(); ++i) {
    const auto& p = run.poses[i];
    nlohmann::json pj;
    pj["index"] = i + 1;
    pj["t_start_s"] = static_cast<double>(p.t_start_ns) * 1e-9;
    pj["duration_s"] = p.duration_s;
    pj["samples"] = p.samples;
    pj["gyro_mean_rad_s"] = vec(p.gyro_mean_rad_s);
    pj["accel_mean_m_s2"] = vec(p.accel_mean_m_s2);
    if (i < r.residuals.size()) {
      const auto& res = r.residuals[i];
      pj["accel_residual_m_s2"] = res.accel_magnitude_m_s2;
      pj["gyro_magnitude_residual_rad_s"] = res.gyro_magnitude_rad_s;
      pj["gyro_vertical_residual_rad_s"] = res.gyro_vertical_rad_s;
      pj["accel_weight"] = res.accel_weight;
      pj["gyro_weight"] = res.gyro_weight;
    }
    poses.push_back(pj);
  }
  j["poses"] = poses;
  nlohmann::json rejected = nlohmann::json::array();
  for (const auto& i : run.intervals) {
    if (i.kind == estimator::IntervalKind::kPose) continue;
    rejected.push_back({{"kind", estimator::to_string(i.kind)},
                        {"t_start_s", i.t_start_s},
                        {"t_end_s", i.t_end_s},
                        {"reason", i.reason}});
  }
  j["rejected"] = rejected;
  return j;
}

}  // namespace gyrocompass::tools
