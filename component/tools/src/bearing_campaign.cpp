#include "gyrocompass/tools/bearing_campaign.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <numbers>
#include <random>
#include <sstream>

#include "gyrocompass/common/atomic_file.hpp"
#include "gyrocompass/common/text.hpp"
#include "gyrocompass/common/units.hpp"
#include "gyrocompass/hal/open_source.hpp"
#include "gyrocompass/hal/recording_format.hpp"
#include "gyrocompass/hal/sim/pose_schedule.hpp"
#include "gyrocompass/hal/sim/sim_config.hpp"
#include "gyrocompass/hal/sim/sim_pose.hpp"
#include "gyrocompass/hal/sim/write_simulation.hpp"
#include "gyrocompass/runtime/imu_measurement.hpp"
#include "gyrocompass/tools/sample_loop.hpp"

namespace gyrocompass::tools {
namespace {

constexpr double kDeg = common::kRadPerDeg;

using common::format;

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return {};
  const auto e = s.find_last_not_of(" \t\r");
  return s.substr(b, e - b + 1);
}

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> fields;
  std::string field;
  std::istringstream in(line);
  while (std::getline(in, field, ',')) fields.push_back(trim(field));
  if (!line.empty() && line.back() == ',') fields.emplace_back();
  return fields;
}

/// A CSV with a header row: rows as maps column -> text.
struct Table {
  std::vector<std::map<std::string, std::string>> rows;
  std::vector<std::size_t> lines;
};

Table read_table(const std::string& path, const std::vector<std::string>& required) {
  std::ifstream in(path);
  if (!in) throw CampaignError("cannot read '" + path + "'");
  Table table;
  std::vector<std::string> header;
  std::string line;
  std::size_t number = 0;
  while (std::getline(in, line)) {
    ++number;
    const std::string t = trim(line);
    if (t.empty() || t[0] == '#') continue;
    const auto fields = split(t);
    if (header.empty()) {
      header = fields;
      for (const auto& r : required) {
        if (std::find(header.begin(), header.end(), r) == header.end()) {
          std::string list;
          for (const auto& q : required) list += (list.empty() ? "" : ", ") + q;
          throw CampaignError(path + ":" + std::to_string(number) + ": header lacks column '" + r +
                              "' (needs " + list + ")");
        }
      }
      continue;
    }
    if (fields.size() != header.size()) {
      throw CampaignError(format("%s:%zu: %zu fields, the header has %zu", path.c_str(), number,
                                 fields.size(), header.size()));
    }
    std::map<std::string, std::string> row;
    for (std::size_t i = 0; i < header.size(); ++i) row[header[i]] = fields[i];
    table.rows.push_back(std::move(row));
    table.lines.push_back(number);
  }
  if (header.empty()) throw CampaignError(path + ": empty (no header row)");
  return table;
}

double number_field(const std::string& path, std::size_t line, const std::string& column,
                    const std::string& text, double lo, double hi) {
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || end == nullptr || *end != '\0' || !std::isfinite(v) || v < lo || v > hi) {
    throw CampaignError(format("%s:%zu: %s = '%s': expected a number in [%g, %g]", path.c_str(),
                               line, column.c_str(), text.c_str(), lo, hi));
  }
  return v;
}

std::string resolve(const std::string& csv_path, const std::string& recording) {
  if (recording.find("://") != std::string::npos) return recording;
  std::filesystem::path p(recording);
  if (p.is_relative())
    p = std::filesystem::absolute(std::filesystem::path(csv_path).parent_path() / p);
  return "file://" + p.lexically_normal().string();
}

std::string safe_name(const std::string& name) {
  std::string out;
  for (const char c : name) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                    c == '-' || c == '_';
    out += ok ? c : '_';
  }
  return out.empty() ? std::string("landmark") : out;
}

}  // namespace

std::vector<CampaignRow> read_campaign_csv(const std::string& path) {
  const Table table = read_table(path, {"recording", "observer_lat_deg", "observer_lon_deg",
                                        "landmark_lat_deg", "landmark_lon_deg"});
  std::vector<CampaignRow> rows;
  for (std::size_t i = 0; i < table.rows.size(); ++i) {
    const auto& r = table.rows[i];
    const std::size_t line = table.lines[i];
    CampaignRow row;
    row.line = line;
    row.recording = r.at("recording");
    if (row.recording.empty())
      throw CampaignError(format("%s:%zu: empty recording", path.c_str(), line));
    row.observer = {
        number_field(path, line, "observer_lat_deg", r.at("observer_lat_deg"), -89, 89),
        number_field(path, line, "observer_lon_deg", r.at("observer_lon_deg"), -540, 540)};
    row.landmark = {
        number_field(path, line, "landmark_lat_deg", r.at("landmark_lat_deg"), -90, 90),
        number_field(path, line, "landmark_lon_deg", r.at("landmark_lon_deg"), -540, 540)};
    const auto name = r.find("landmark");
    row.landmark_name =
        name != r.end() && !name->second.empty()
            ? name->second
            : format("%.7f,%.7f", row.landmark.latitude_deg, row.landmark.longitude_deg);
    rows.push_back(row);
  }
  if (rows.empty()) throw CampaignError(path + ": no recordings listed");
  return rows;
}

BearingCampaignResult evaluate_campaign(const std::string& csv_path,
                                        const BearingCampaignOptions& options) {
  BearingCampaignResult result;
  result.calibrated = options.calibration.has_value();
  std::vector<estimator::BearingObservation> observations;
  for (const CampaignRow& row : read_campaign_csv(csv_path)) {
    RecordingBearing rb;
    rb.row = row;
    rb.uri = resolve(csv_path, row.recording);
    const estimator::LandmarkBearing truth =
        estimator::landmark_bearing(row.observer, row.landmark);
    rb.truth_rad = truth.azimuth_rad;
    rb.distance_m = truth.distance_m;
    estimator::AlignerConfig aligner_config = options.aligner;
    if (options.calibration) {
      aligner_config.gyro_bias_rad_s = options.calibration->gyro_bias_rad_s;
      aligner_config.accel_bias_m_s2 = options.calibration->accel_bias_m_s2;
    }
    estimator::StaticAligner aligner(
        aligner_config, estimator::EarthModel(row.observer.latitude_deg, options.height_m));
    const auto source = hal::open_source(rb.uri);
    (void)read_all(*source,
                   [&](const hal::ImuSample& s) { aligner.add(runtime::to_measurement(s)); });
    const auto& sol = aligner.solution();
    rb.state = sol.state;
    rb.averaging_s = sol.averaging_s;
    if (!sol.attitude_valid) {
      throw CampaignError(format("%s:%zu: %s gave no attitude (state %s%s%s)", csv_path.c_str(),
                                 row.line, rb.uri.c_str(), estimator::to_string(sol.state),
                                 sol.fault_reason.empty() ? "" : ": ", sol.fault_reason.c_str()));
    }
    rb.measured_rad = estimator::tube_heading_rad(sol.attitude.R_nb, options.R_bt);
    rb.heading_std_rad = sol.uncertainty.heading_std_rad;
    observations.push_back({row.recording, row.landmark_name, rb.measured_rad, rb.truth_rad});
    result.recordings.push_back(rb);
  }
  result.evaluation = estimator::evaluate_bearings(observations);
  return result;
}

std::string campaign_text(const BearingCampaignResult& result, bool list_pairs) {
  const auto& ev = result.evaluation;
  std::string out = format("%zu recordings, %s\n", result.recordings.size(),
                           result.calibrated ? "biases from the calibration file" : "uncalibrated");
  out +=
      "   #  landmark              truth_deg  measured_deg  measured-truth_deg  residual_deg  "
      "sigma_deg  distance_m  state\n";
  for (std::size_t i = 0; i < result.recordings.size(); ++i) {
    const auto& r = result.recordings[i];
    const double diff = std::remainder(r.measured_rad - r.truth_rad, 2 * std::numbers::pi);
    out += format("  %2zu  %-20s  %9.3f  %12.3f  %18.3f  %12.3f  %9.3f  %10.0f  %s\n", i + 1,
                  r.row.landmark_name.substr(0, 20).c_str(), r.truth_rad / kDeg,
                  r.measured_rad / kDeg, diff / kDeg, ev.residual_rad[i] / kDeg,
                  r.heading_std_rad / kDeg, r.distance_m, estimator::to_string(r.state));
  }
  if (list_pairs) {
    out += "pairs (second - first): measured_delta_deg truth_delta_deg deviation_deg\n";
    for (const auto& p : ev.pairs) {
      out += format("  %2zu-%2zu  %9.3f  %9.3f  %7.3f\n", p.first + 1, p.second + 1,
                    p.measured_delta_rad / kDeg, p.truth_delta_rad / kDeg, p.deviation_rad / kDeg);
    }
  }
  out += format("common offset (tube misalignment + mean error): %.3f deg\n", ev.offset_rad / kDeg);
  out += format(
      "%zu pairs of bearings to different landmarks: mean absolute deviation %.3f deg, "
      "RMS %.3f deg, max %.3f deg\n",
      ev.pairs.size(), ev.mean_abs_deviation_rad / kDeg, ev.rms_deviation_rad / kDeg,
      ev.max_abs_deviation_rad / kDeg);
  out += format("per bearing, offset removed: mean absolute %.3f deg, RMS %.3f deg\n",
                ev.residual_mean_abs_rad / kDeg, ev.residual_rms_rad / kDeg);
  return out;
}

nlohmann::json campaign_json(const BearingCampaignResult& result) {
  const auto& ev = result.evaluation;
  nlohmann::json j;
  j["calibrated"] = result.calibrated;
  nlohmann::json recs = nlohmann::json::array();
  for (std::size_t i = 0; i < result.recordings.size(); ++i) {
    const auto& r = result.recordings[i];
    recs.push_back({{"recording", r.row.recording},
                    {"landmark", r.row.landmark_name},
                    {"truth_deg", r.truth_rad / kDeg},
                    {"measured_deg", r.measured_rad / kDeg},
                    {"residual_deg", ev.residual_rad[i] / kDeg},
                    {"heading_std_deg", r.heading_std_rad / kDeg},
                    {"distance_m", r.distance_m},
                    {"averaging_s", r.averaging_s},
                    {"state", estimator::to_string(r.state)}});
  }
  j["recordings"] = recs;
  nlohmann::json pairs = nlohmann::json::array();
  for (const auto& p : ev.pairs) {
    pairs.push_back({{"first", p.first + 1},
                     {"second", p.second + 1},
                     {"measured_delta_deg", p.measured_delta_rad / kDeg},
                     {"truth_delta_deg", p.truth_delta_rad / kDeg},
                     {"deviation_deg", p.deviation_rad / kDeg}});
  }
  j["pairs"] = pairs;
  j["mean_abs_deviation_deg"] = ev.mean_abs_deviation_rad / kDeg;
  j["rms_deviation_deg"] = ev.rms_deviation_rad / kDeg;
  j["max_abs_deviation_deg"] = ev.max_abs_deviation_rad / kDeg;
  j["offset_deg"] = ev.offset_rad / kDeg;
  j["residual_mean_abs_deg"] = ev.residual_mean_abs_rad / kDeg;
  j["residual_rms_deg"] = ev.residual_rms_rad / kDeg;
  return j;
}

std::vector<LandmarkSpec> read_landmark_spec(const std::string& path) {
  const Table table = read_table(path, {"landmark", "observer_lat_deg", "observer_lon_deg",
                                        "landmark_lat_deg", "landmark_lon_deg", "repeats"});
  std::vector<LandmarkSpec> specs;
  for (std::size_t i = 0; i < table.rows.size(); ++i) {
    const auto& r = table.rows[i];
    const std::size_t line = table.lines[i];
    LandmarkSpec s;
    s.line = line;
    s.name = r.at("landmark");
    s.observer = {
        number_field(path, line, "observer_lat_deg", r.at("observer_lat_deg"), -89, 89),
        number_field(path, line, "observer_lon_deg", r.at("observer_lon_deg"), -540, 540)};
    s.landmark = {
        number_field(path, line, "landmark_lat_deg", r.at("landmark_lat_deg"), -90, 90),
        number_field(path, line, "landmark_lon_deg", r.at("landmark_lon_deg"), -540, 540)};
    s.repeats = static_cast<int>(number_field(path, line, "repeats", r.at("repeats"), 1, 100));
    specs.push_back(s);
  }
  if (specs.empty()) throw CampaignError(path + ": no landmarks listed");
  return specs;
}

SimulatedCampaign simulate_campaign(const std::string& spec_path, const std::string& out_dir,
                                    const CampaignSimulation& sim) {
  const auto specs = read_landmark_spec(spec_path);
  std::error_code ec;
  std::filesystem::create_directories(out_dir, ec);
  if (ec) throw CampaignError("cannot create '" + out_dir + "': " + ec.message());
  SimulatedCampaign out;
  out.campaign_csv = (std::filesystem::path(out_dir) / "campaign.csv").string();
  std::ostringstream csv;  // written atomically once complete
  csv << "# simulated bearing campaign (gyrocompass bearing simulate " << spec_path << ")\n"
      << "recording,observer_lat_deg,observer_lon_deg,landmark_lat_deg,landmark_lon_deg,landmark\n";
  std::mt19937_64 setup_rng(sim.seed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  // The tube's true direction in the body: along x, yawed by the unknown misalignment.
  const Eigen::Vector3d tube_b =
      Eigen::AngleAxisd(sim.tube_misalignment_deg * kDeg, Eigen::Vector3d::UnitZ()) *
      Eigen::Vector3d::UnitX();
  std::uint64_t k = 0;
  for (const LandmarkSpec& spec : specs) {
    const double azimuth = estimator::landmark_bearing(spec.observer, spec.landmark).azimuth_rad;
    for (int rep = 1; rep <= spec.repeats; ++rep, ++k) {
      hal::sim::SimConfig c;
      c.lat_deg = spec.observer.latitude_deg;
      c.pitch_deg = sim.max_elevation_deg * unit(setup_rng);
      c.roll_deg = sim.max_roll_deg * unit(setup_rng);
      // Heading such that the tube (not body x) points at the landmark: Rz(h) turns azimuths.
      const Eigen::Matrix3d level = hal::sim::attitude_from_euler_deg(0.0, c.pitch_deg, c.roll_deg);
      const Eigen::Vector3d p0 = level * tube_b;
      c.heading_deg = common::wrap_two_pi(azimuth - std::atan2(p0.y(), p0.x())) / kDeg;
      if (c.heading_deg > 360.0) c.heading_deg -= 360.0;
      c.arw_deg_sqrt_h = sim.arw_deg_sqrt_h;
      c.accel_noise_mg_sqrt_hz = sim.accel_noise_mg_sqrt_hz;
      c.gyro_bias_deg_h = sim.gyro_bias_deg_h;
      c.accel_bias_mg = sim.accel_bias_mg;
      c.duration_s = sim.duration_s;
      c.seed = sim.seed + k;
      const std::string name = safe_name(spec.name) + "_" + std::to_string(rep) + ".kvh";
      hal::sim::write_simulation(c, std::filesystem::path(out_dir) / name,
                                 hal::RecordingFormat::kKvh);
      csv << name
          << format(",%.9f,%.9f,%.9f,%.9f,", spec.observer.latitude_deg,
                    spec.observer.longitude_deg, spec.landmark.latitude_deg,
                    spec.landmark.longitude_deg)
          << spec.name << "\n";
      ++out.recordings;
    }
  }
  try {
    common::write_file_atomically(out.campaign_csv, csv.str());
  } catch (const common::AtomicFileError& e) {
    throw CampaignError(e.what());
  }
  if (sim.calibration_hold_s > 0.0) {
    hal::sim::SimConfig c;
    c.lat_deg = specs.front().observer.latitude_deg;
    c.poses = hal::sim::calibration_poses_12(sim.calibration_hold_s, 5.0);
    c.arw_deg_sqrt_h = sim.arw_deg_sqrt_h;
    c.accel_noise_mg_sqrt_hz = sim.accel_noise_mg_sqrt_hz;
    c.gyro_bias_deg_h = sim.gyro_bias_deg_h;
    c.accel_bias_mg = sim.accel_bias_mg;
    c.seed = sim.seed + 100000;
    out.calibration_kvh = (std::filesystem::path(out_dir) / "calibration.kvh").string();
    hal::sim::write_simulation(c, out.calibration_kvh, hal::RecordingFormat::kKvh);
  }
  return out;
}

}  // namespace gyrocompass::tools
