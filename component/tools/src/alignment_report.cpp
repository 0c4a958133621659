#include "gyrocompass/tools/alignment_report.hpp"

#include <spdlog/fmt/fmt.h>

#include <algorithm>
#include <cmath>

#include "gyrocompass/common/units.hpp"
#include "gyrocompass/tools/sample_loop.hpp"

namespace gyrocompass::tools {

namespace {

using common::kDegPerRad;

nlohmann::json counters_json(const hal::SourceHealth& h) {
  return {{"frames_ok", h.frames_ok},
          {"crc_errors", h.crc_errors},
          {"resyncs", h.resyncs},
          {"bytes_discarded", h.bytes_discarded},
          {"sequence_gaps", h.sequence_gaps},
          {"truncated_bytes", h.truncated_bytes},
          {"parse_errors", h.parse_errors},
          {"io_errors", h.io_errors},
          {"axis_invalid", h.axis_invalid},
          {"last_error", h.last_error}};
}

constexpr double kDegHPerRadS = kDegPerRad * 3600.0;
constexpr double kMgPerMs2 = 1000.0 / common::kStandardGravity_m_s2;

nlohmann::json xyz(const Eigen::Vector3d& v, double scale) {
  return nlohmann::json::array({v.x() * scale, v.y() * scale, v.z() * scale});
}

double std_of(const Eigen::Matrix3d& cov, int i) { return std::sqrt(std::max(0.0, cov(i, i))); }

nlohmann::json diagonal_std(const Eigen::Matrix3d& cov) {
  return nlohmann::json::array({std_of(cov, 0), std_of(cov, 1), std_of(cov, 2)});
}

nlohmann::json aiding_json(const estimator::AidingCounters& c, bool has_file,
                           const AidingFileCounters& file) {
  nlohmann::json j = {{"received", c.received},
                      {"used", c.used},
                      {"rejected", c.rejected},
                      {"invalid", c.invalid},
                      {"stale", c.stale}};
  if (has_file) {
    j["file_rows"] = file.rows;
    j["handed"] = file.handed;
    j["after_end"] = file.after_end;
  }
  return j;
}

nlohmann::json navigation_json(const OfflineAlignment& r) {
  const estimator::NavigationSolution& n = r.navigation;
  return {{"valid", n.valid},
          {"velocity_aided", n.velocity_aided},
          {"depth_aided", n.depth_aided},
          {"device_t_s", static_cast<double>(n.t_ns) / common::kNsPerS},
          {"velocity_ned_m_s", xyz(n.velocity_n_m_s, 1.0)},
          {"velocity_std_m_s", diagonal_std(n.velocity_cov_m2_s2)},
          {"position_ned_m", xyz(n.position_n_m, 1.0)},
          {"position_std_m", diagonal_std(n.position_cov_m2)},
          {"distance_m", n.distance_m},
          {"velocity", aiding_json(n.velocity, r.has_velocity_file, r.velocity_file)},
          {"depth", aiding_json(n.depth, r.has_depth_file, r.depth_file)}};
}

std::string counters_line(const char* name, const estimator::AidingCounters& c, bool has_file,
                          const AidingFileCounters& file) {
  std::string line = fmt::format("{:<10} received {}, used {}, rejected {}, invalid {}, stale {}",
                                 name, c.received, c.used, c.rejected, c.invalid, c.stale);
  if (has_file) {
    line += fmt::format(" ({} rows, {} after the IMU data)", file.rows, file.after_end);
  }
  return line + "\n";
}

}  // namespace

nlohmann::json snapshot_json(const AlignmentSnapshot& snapshot) {
  const estimator::AlignmentSolution& s = snapshot.solution;
  nlohmann::json j;
  j["t_s"] = snapshot.t_s;
  j["state"] = estimator::to_string(s.state);
  if (s.attitude_valid) {
    j["heading_deg"] = common::heading_rad_to_deg(s.attitude.heading_rad);
    j["heading_std_deg"] = s.uncertainty.heading_std_rad * kDegPerRad;
    j["pitch_deg"] = s.attitude.pitch_rad * kDegPerRad;
    j["roll_deg"] = s.attitude.roll_rad * kDegPerRad;
  } else {
    for (const char* key : {"heading_deg", "heading_std_deg", "pitch_deg", "roll_deg"}) {
      j[key] = nullptr;
    }
  }
  if (snapshot.has_filter) {
    j["gyro_bias_deg_h"] = xyz(snapshot.filter.gyro_bias_rad_s, kDegHPerRadS);
    j["gyro_bias_std_deg_h"] = xyz(snapshot.filter.gyro_bias_std_rad_s, kDegHPerRadS);
    j["motion"] = estimator::to_string(snapshot.filter.motion);
  }
  return j;
}

nlohmann::json alignment_json(const OfflineAlignment& r) {
  const estimator::AlignmentSolution& s = r.solution;
  nlohmann::json j;
  j["state"] = estimator::to_string(s.state);
  if (s.attitude_valid) {
    j["heading_deg"] = common::heading_rad_to_deg(s.attitude.heading_rad);
    j["heading_std_deg"] = s.uncertainty.heading_std_rad * kDegPerRad;
    j["pitch_deg"] = s.attitude.pitch_rad * kDegPerRad;
    j["pitch_std_deg"] = s.uncertainty.pitch_std_rad * kDegPerRad;
    j["roll_deg"] = s.attitude.roll_rad * kDegPerRad;
    j["roll_std_deg"] = s.uncertainty.roll_std_rad * kDegPerRad;
  } else {
    for (const char* key : {"heading_deg", "heading_std_deg", "pitch_deg", "pitch_std_deg",
                            "roll_deg", "roll_std_deg"}) {
      j[key] = nullptr;
    }
  }
  j["samples"] = s.samples;
  j["samples_read"] = r.samples_read;
  j["samples_invalid"] = s.invalid_samples;
  j["window_s"] = r.window_s;
  j["averaging_s"] = s.averaging_s;
  j["progress"] = s.progress;
  j["latitude_deg"] = r.latitude_deg;
  j["height_m"] = r.height_m;
  j["motion_restarts"] = s.motion_restarts;
  j["fault_reason"] = s.fault_reason;
  j["stopped"] = r.stopped;
  j["source"] = r.source_description;
  j["source_health"] = counters_json(r.source_health);
  j["method"] = estimator::to_string(r.method);
  j["end"] = to_string(r.end);
  j["duration_s"] = r.duration_s;
  if (r.has_filter) {
    j["motion"] = estimator::to_string(r.filter.motion);
    j["gyro_bias_deg_h"] = xyz(r.filter.gyro_bias_rad_s, kDegHPerRadS);
    j["gyro_bias_std_deg_h"] = xyz(r.filter.gyro_bias_std_rad_s, kDegHPerRadS);
    j["accel_bias_mg"] = xyz(r.filter.accel_bias_m_s2, kMgPerMs2);
    j["accel_bias_std_mg"] = xyz(r.filter.accel_bias_std_m_s2, kMgPerMs2);
  }
  // Only with aiding files, so that the output of an unaided align stays as it was.
  if (r.has_navigation && (r.has_velocity_file || r.has_depth_file)) {
    j["navigation"] = navigation_json(r);
  }
  return j;
}

std::string alignment_text(const OfflineAlignment& r) {
  const estimator::AlignmentSolution& s = r.solution;
  std::string text = fmt::format("source     {}\n", r.source_description);
  text += fmt::format("method     {}\n", estimator::to_string(r.method));
  text += fmt::format(
      "state      {}{}\n", estimator::to_string(s.state),
      estimator::is_aligned(s.state)
          ? ""
          : fmt::format(" (averaged {:.1f} s of the {:.1f} s window)", s.averaging_s, r.window_s));
  if (s.attitude_valid) {
    text += fmt::format("heading    {:.3f} deg +/- {:.3f} deg (1 sigma, true north)\n",
                        common::heading_rad_to_deg(s.attitude.heading_rad),
                        s.uncertainty.heading_std_rad * kDegPerRad);
    text += fmt::format("pitch      {:.3f} deg +/- {:.4f} deg\n", s.attitude.pitch_rad * kDegPerRad,
                        s.uncertainty.pitch_std_rad * kDegPerRad);
    text += fmt::format("roll       {:.3f} deg +/- {:.4f} deg\n", s.attitude.roll_rad * kDegPerRad,
                        s.uncertainty.roll_std_rad * kDegPerRad);
  } else {
    text += "attitude   no estimate\n";
  }
  text += fmt::format("averaged   {:.1f} s, {} samples ({} read, {} invalid), window {:.1f} s\n",
                      s.averaging_s, s.samples, r.samples_read, s.invalid_samples, r.window_s);
  text +=
      fmt::format("position   latitude {:.4f} deg, height {:.1f} m\n", r.latitude_deg, r.height_m);
  text += fmt::format("motion     {} restarts", s.motion_restarts);
  if (!s.fault_reason.empty()) text += fmt::format("; {}", s.fault_reason);
  text += "\n";
  if (r.has_filter) {
    const estimator::FilterStatus& f = r.filter;
    const Eigen::Vector3d g = f.gyro_bias_rad_s * kDegHPerRadS;
    const Eigen::Vector3d gs = f.gyro_bias_std_rad_s * kDegHPerRadS;
    const Eigen::Vector3d a = f.accel_bias_m_s2 * kMgPerMs2;
    const Eigen::Vector3d as = f.accel_bias_std_m_s2 * kMgPerMs2;
    text += fmt::format("base       {} (still {:.1f} s, moving {:.1f} s)\n",
                        estimator::to_string(f.motion), f.still_s, f.moving_s);
    text += fmt::format(
        "gyro bias  x {:.4f} +/- {:.4f}, y {:.4f} +/- {:.4f}, z {:.4f} +/- {:.4f} deg/h\n", g.x(),
        gs.x(), g.y(), gs.y(), g.z(), gs.z());
    text +=
        fmt::format("acc. bias  x {:.4f} +/- {:.4f}, y {:.4f} +/- {:.4f}, z {:.4f} +/- {:.4f} mg\n",
                    a.x(), as.x(), a.y(), as.y(), a.z(), as.z());
  }
  if (r.has_navigation && (r.has_velocity_file || r.has_depth_file)) {
    const estimator::NavigationSolution& n = r.navigation;
    const Eigen::Vector3d& p = n.position_n_m;
    text += fmt::format(
        "navigation {} position N {:.2f} E {:.2f} D {:.2f} m (+/- {:.2f} {:.2f} {:.2f} m), "
        "travelled {:.1f} m\n",
        n.valid ? (n.velocity_aided ? "DVL-aided" : "unaided") : "not running", p.x(), p.y(), p.z(),
        std_of(n.position_cov_m2, 0), std_of(n.position_cov_m2, 1), std_of(n.position_cov_m2, 2),
        n.distance_m);
    text += counters_line("velocity", n.velocity, r.has_velocity_file, r.velocity_file);
    text += counters_line("depth", n.depth, r.has_depth_file, r.depth_file);
  }
  text += fmt::format("decoder    {}\n", counters_text(r.source_health));
  return text;
}

}  // namespace gyrocompass::tools
