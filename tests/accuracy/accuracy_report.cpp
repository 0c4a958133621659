// Reproduction of the paper's Fig. 3 and Table I on simulated KVH 1750 data (scripts/accuracy.sh
// runs it and plots the figure). Everything from one fixed seed:
//
//  1. Fig. 3: RMS heading error vs averaging time (1 s .. 600 s) at 49 deg N over N simulated
//     IMUs, each with its own biases (~1 deg/h, ~2 mg per axis), uncalibrated and calibrated
//     from its own 12-pose campaign (joint and paper methods), against the white-noise floor
//     ARW / (sqrt(T) Omega_e cos(lat)).
//  2. The joint vs paper gyro-bias error ratio over the same campaigns.
//  3. Table I: the landmark-bearing campaign of the paper (14 landmarks, 3 bearings each, 30 s
//     per bearing, pairwise differences), uncalibrated and calibrated, for several IMUs.
//
// Usage: gyrocompass_accuracy_report --out DIR [--seeds N] [--campaigns M] [--seed S]
//        [--markdown FILE] [--figure NAME]
// Writes DIR/fig3.tsv and DIR/accuracy.json; with --markdown the whole docs/accuracy.md.

#include <GeographicLib/Constants.hpp>
#include <GeographicLib/Geodesic.hpp>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "gyrocompass/estimator/alignment/triad.hpp"
#include "gyrocompass/estimator/calibration/bias_calibration.hpp"
#include "gyrocompass/estimator/calibration/static_detector.hpp"
#include "gyrocompass/hal/open_source.hpp"
#include "gyrocompass/hal/sim/sim_pose.hpp"
#include "gyrocompass/hal/sim/sim_sample_source.hpp"
#include "gyrocompass/runtime/imu_measurement.hpp"
#include "gyrocompass/tools/bearing_campaign.hpp"
#include "gyrocompass/tools/calibration_run.hpp"
#include "gyrocompass/tools/sample_loop.hpp"

namespace {

namespace est = gyrocompass::estimator;
namespace sim = gyrocompass::hal::sim;
namespace tools = gyrocompass::tools;

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kRadSPerDegH = kDeg / 3600.0;
constexpr double kLatitudeDeg = 49.0;
constexpr double kArwDegSqrtH = 0.012;
const std::vector<double> kAveragingS{1, 2, 3, 5, 10, 20, 30, 60, 120, 200, 300, 450, 600};

double wrap_pi(double a) { return std::remainder(a, 2.0 * std::numbers::pi); }

struct Biases {
  std::array<double, 3> gyro_deg_h{};
  std::array<double, 3> accel_mg{};
};

Biases draw_biases(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> size(0.7, 1.3);
  std::bernoulli_distribution negative(0.5);
  Biases b;
  for (std::size_t i = 0; i < 3; ++i) {
    b.gyro_deg_h[i] = (negative(rng) ? -1.0 : 1.0) * size(rng);
    b.accel_mg[i] = (negative(rng) ? -2.0 : 2.0) * size(rng);
  }
  return b;
}

Eigen::Vector3d rad_s(const std::array<double, 3>& deg_h) {
  return Eigen::Vector3d(deg_h[0], deg_h[1], deg_h[2]) * kRadSPerDegH;
}

struct Fig3 {
  std::vector<double> sum_sq_raw, sum_sq_joint, sum_sq_paper;
  double bias_err2_joint = 0.0;
  double bias_err2_paper = 0.0;
  double gyro_z2 = 0.0;
  int gyro_z_n = 0;
  int runs = 0;
};

/// One simulated IMU: calibrate from a 12-pose campaign, then north seeking for 1..600 s.
void run_imu(std::uint64_t seed, std::mt19937_64& rng, const est::EarthModel& earth, Fig3& fig) {
  const Biases biases = draw_biases(rng);
  sim::SimConfig campaign;
  campaign.lat_deg = kLatitudeDeg;
  campaign.poses = sim::calibration_poses_12(60.0, 5.0);
  campaign.gyro_bias_deg_h = biases.gyro_deg_h;
  campaign.accel_bias_mg = biases.accel_mg;
  campaign.seed = seed;
  est::StaticDetector detector({}, earth);
  {
    sim::SimSampleSource source(campaign);
    (void)tools::read_all(source, [&](const gyrocompass::hal::ImuSample& s) {
      detector.add(gyrocompass::runtime::to_measurement(s));
    });
    detector.finish();
  }
  est::CalibrationOptions paper_options;
  paper_options.method = est::CalibrationMethod::kPaper;
  const est::CalibrationResult joint = est::calibrate_biases(detector.poses(), earth);
  const est::CalibrationResult paper =
      est::calibrate_biases(detector.poses(), earth, paper_options);
  if (!joint.ok || !paper.ok) {
    std::fprintf(stderr, "seed %llu: calibration failed: %s %s\n",
                 static_cast<unsigned long long>(seed), joint.reason.c_str(), paper.reason.c_str());
    std::exit(1);
  }
  const Eigen::Vector3d true_gyro = rad_s(biases.gyro_deg_h);
  fig.bias_err2_joint += (joint.gyro_bias_rad_s - true_gyro).squaredNorm();
  fig.bias_err2_paper += (paper.gyro_bias_rad_s - true_gyro).squaredNorm();
  for (int i = 0; i < 3; ++i) {
    const double z = (joint.gyro_bias_rad_s[i] - true_gyro[i]) / joint.gyro_bias_std_rad_s[i];
    fig.gyro_z2 += z * z;
    ++fig.gyro_z_n;
  }

  sim::SimConfig still;
  still.lat_deg = kLatitudeDeg;
  std::uniform_real_distribution<double> heading(0.0, 360.0);
  std::uniform_real_distribution<double> tilt(-5.0, 5.0);
  still.heading_deg = heading(rng);
  still.pitch_deg = tilt(rng);
  still.roll_deg = tilt(rng);
  still.gyro_bias_deg_h = biases.gyro_deg_h;
  still.accel_bias_mg = biases.accel_mg;
  still.duration_s = kAveragingS.back();
  still.seed = seed + 500000;
  sim::SimSampleSource source(still);
  Eigen::Vector3d gyro_sum = Eigen::Vector3d::Zero();
  Eigen::Vector3d accel_sum = Eigen::Vector3d::Zero();
  std::uint64_t n = 0;
  std::size_t next = 0;
  const auto heading_error = [&](const Eigen::Vector3d& gyro, const Eigen::Vector3d& accel,
                                 const est::CalibrationResult* cal) {
    const Eigen::Vector3d w = cal ? Eigen::Vector3d(gyro - cal->gyro_bias_rad_s) : gyro;
    const Eigen::Vector3d f = cal ? Eigen::Vector3d(accel - cal->accel_bias_m_s2) : accel;
    const auto att = est::triad_attitude(f, w, earth.gravity_n_m_s2(), earth.omega_ie_n_rad_s());
    return wrap_pi(att->heading_rad - still.heading_deg * kDeg);
  };
  gyrocompass::hal::ImuSample s;
  while (source.read(s, std::chrono::milliseconds(0)) == gyrocompass::hal::ReadStatus::kSample) {
    gyro_sum += Eigen::Vector3d(s.gyro_rad_s[0], s.gyro_rad_s[1], s.gyro_rad_s[2]);
    accel_sum += Eigen::Vector3d(s.accel_m_s2[0], s.accel_m_s2[1], s.accel_m_s2[2]);
    ++n;
    if (next < kAveragingS.size() &&
        n == static_cast<std::uint64_t>(std::llround(kAveragingS[next] * still.rate_hz))) {
      const Eigen::Vector3d gm = gyro_sum / static_cast<double>(n);
      const Eigen::Vector3d am = accel_sum / static_cast<double>(n);
      const double e_raw = heading_error(gm, am, nullptr);
      const double e_joint = heading_error(gm, am, &joint);
      const double e_paper = heading_error(gm, am, &paper);
      fig.sum_sq_raw[next] += e_raw * e_raw;
      fig.sum_sq_joint[next] += e_joint * e_joint;
      fig.sum_sq_paper[next] += e_paper * e_paper;
      ++next;
    }
  }
  ++fig.runs;
}

struct CampaignStats {
  std::vector<double> mad_raw, mad_cal, per_bearing_rms_cal;
};

/// The paper's campaign: 14 landmarks 3-15 km away around the observer, three bearings each.
void run_campaign(int index, std::uint64_t seed, std::mt19937_64& rng,
                  const std::filesystem::path& dir, CampaignStats& stats) {
  const std::filesystem::path root = dir / ("campaign_" + std::to_string(index));
  std::filesystem::create_directories(root);
  const double obs_lat = 49.0130;
  const double obs_lon = 8.4040;
  std::uniform_real_distribution<double> jitter(-8.0, 8.0);
  std::uniform_real_distribution<double> distance(3000.0, 15000.0);
  const std::string spec = (root / "spec.csv").string();
  {
    std::ofstream f(spec);
    f << "landmark,observer_lat_deg,observer_lon_deg,landmark_lat_deg,landmark_lon_deg,repeats\n";
    for (int k = 0; k < 14; ++k) {
      double lat2 = 0.0;
      double lon2 = 0.0;
      GeographicLib::Geodesic::WGS84().Direct(obs_lat, obs_lon, k * 360.0 / 14.0 + jitter(rng),
                                              distance(rng), lat2, lon2);
      char line[200];
      std::snprintf(line, sizeof line, "L%02d,%.6f,%.6f,%.7f,%.7f,3\n", k + 1, obs_lat, obs_lon,
                    lat2, lon2);
      f << line;
    }
  }
  tools::CampaignSimulation simulation;
  const Biases biases = draw_biases(rng);
  simulation.gyro_bias_deg_h = biases.gyro_deg_h;
  simulation.accel_bias_mg = biases.accel_mg;
  simulation.seed = seed;
  simulation.tube_misalignment_deg = 1.5;
  const tools::SimulatedCampaign files = tools::simulate_campaign(spec, root.string(), simulation);
  const auto cal_source = gyrocompass::hal::open_source("file://" + files.calibration_kvh);
  tools::CalibrationRunOptions cal_options;
  cal_options.latitude_deg = obs_lat;
  const tools::CalibrationRun cal = tools::run_calibration(*cal_source, cal_options);
  if (!cal.result.ok) {
    std::fprintf(stderr, "campaign %d: %s\n", index, cal.refusal().c_str());
    std::exit(1);
  }
  tools::BearingCampaignOptions raw_options;
  tools::BearingCampaignOptions cal_eval;
  cal_eval.calibration =
      tools::calibration_file_from(cal.result, cal.source_description, obs_lat, 0.0);
  const auto raw = tools::evaluate_campaign(files.campaign_csv, raw_options);
  const auto fixed = tools::evaluate_campaign(files.campaign_csv, cal_eval);
  stats.mad_raw.push_back(raw.evaluation.mean_abs_deviation_rad / kDeg);
  stats.mad_cal.push_back(fixed.evaluation.mean_abs_deviation_rad / kDeg);
  stats.per_bearing_rms_cal.push_back(fixed.evaluation.residual_rms_rad / kDeg);
  std::filesystem::remove_all(root);
}

double mean(const std::vector<double>& v) {
  double s = 0.0;
  for (double x : v) s += x;
  return v.empty() ? 0.0 : s / static_cast<double>(v.size());
}

std::string fmt(const char* f, double v) {
  char text[64];
  std::snprintf(text, sizeof text, f, v);
  return text;
}

}  // namespace

int main(int argc, char** argv) {
  std::string out_dir;
  std::string markdown;
  std::string figure = "accuracy_fig3.png";
  int seeds = 50;
  int campaigns = 5;
  std::uint64_t base_seed = 2024;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const auto value = [&]() -> std::string {
      if (i + 1 >= argc) {
        std::fprintf(stderr, "%s needs a value\n", a.c_str());
        std::exit(2);
      }
      return argv[++i];
    };
    if (a == "--out")
      out_dir = value();
    else if (a == "--markdown")
      markdown = value();
    else if (a == "--figure")
      figure = value();
    else if (a == "--seeds")
      seeds = std::stoi(value());
    else if (a == "--campaigns")
      campaigns = std::stoi(value());
    else if (a == "--seed")
      base_seed = std::stoull(value());
    else {
      std::fprintf(stderr,
                   "usage: %s --out DIR [--seeds N] [--campaigns M] [--seed S] "
                   "[--markdown FILE] [--figure NAME]\n",
                   argv[0]);
      return 2;
    }
  }
  if (out_dir.empty()) {
    std::fprintf(stderr, "--out DIR is required\n");
    return 2;
  }
  std::filesystem::create_directories(out_dir);
  const auto t0 = std::chrono::steady_clock::now();
  const est::EarthModel earth(kLatitudeDeg, 0.0);
  std::mt19937_64 rng(base_seed);

  Fig3 fig;
  fig.sum_sq_raw.assign(kAveragingS.size(), 0.0);
  fig.sum_sq_joint.assign(kAveragingS.size(), 0.0);
  fig.sum_sq_paper.assign(kAveragingS.size(), 0.0);
  for (int s = 0; s < seeds; ++s)
    run_imu(base_seed + static_cast<std::uint64_t>(s), rng, earth, fig);

  CampaignStats stats;
  for (int c = 0; c < campaigns; ++c) {
    run_campaign(c, base_seed + 1000 + static_cast<std::uint64_t>(c) * 100, rng,
                 std::filesystem::path(out_dir), stats);
  }

  const double omega = GeographicLib::Constants::WGS84_omega<double>();
  const double arw = est::NoiseModel::from_datasheet(kArwDegSqrtH, 0.12).gyro_arw_rad_sqrt_s;
  const auto floor_deg = [&](double T) {
    return arw / (std::sqrt(T) * omega * std::cos(kLatitudeDeg * kDeg)) / kDeg;
  };
  nlohmann::json j;
  j["seed"] = base_seed;
  j["imus"] = fig.runs;
  j["campaigns"] = campaigns;
  std::ofstream tsv(std::filesystem::path(out_dir) / "fig3.tsv");
  tsv << "# averaging_s\tfloor_deg\tuncalibrated_deg\tcalibrated_joint_deg\tcalibrated_paper_deg\n";
  nlohmann::json curve = nlohmann::json::array();
  std::size_t i30 = 0;
  for (std::size_t k = 0; k < kAveragingS.size(); ++k) {
    const double T = kAveragingS[k];
    const double raw = std::sqrt(fig.sum_sq_raw[k] / fig.runs) / kDeg;
    const double jt = std::sqrt(fig.sum_sq_joint[k] / fig.runs) / kDeg;
    const double pp = std::sqrt(fig.sum_sq_paper[k] / fig.runs) / kDeg;
    if (T == 30.0) i30 = k;
    tsv << T << '\t' << floor_deg(T) << '\t' << raw << '\t' << jt << '\t' << pp << '\n';
    curve.push_back({{"averaging_s", T},
                     {"floor_deg", floor_deg(T)},
                     {"uncalibrated_deg", raw},
                     {"calibrated_joint_deg", jt},
                     {"calibrated_paper_deg", pp}});
  }
  j["fig3"] = curve;
  const double ratio = std::sqrt(fig.bias_err2_joint / fig.bias_err2_paper);
  const double joint_rms_deg_h = std::sqrt(fig.bias_err2_joint / (3.0 * fig.runs)) / kRadSPerDegH;
  const double paper_rms_deg_h = std::sqrt(fig.bias_err2_paper / (3.0 * fig.runs)) / kRadSPerDegH;
  j["gyro_bias_rms_error_joint_deg_h"] = joint_rms_deg_h;
  j["gyro_bias_rms_error_paper_deg_h"] = paper_rms_deg_h;
  j["gyro_bias_error_ratio_joint_to_paper"] = ratio;
  j["gyro_bias_rms_z_joint"] = std::sqrt(fig.gyro_z2 / fig.gyro_z_n);
  j["bearing_mad_uncalibrated_deg"] = mean(stats.mad_raw);
  j["bearing_mad_calibrated_deg"] = mean(stats.mad_cal);
  j["bearing_mad_uncalibrated_each_deg"] = stats.mad_raw;
  j["bearing_mad_calibrated_each_deg"] = stats.mad_cal;
  j["bearing_per_bearing_rms_calibrated_deg"] = mean(stats.per_bearing_rms_cal);
  j["seconds"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::ofstream(std::filesystem::path(out_dir) / "accuracy.json") << j.dump(2) << '\n';
  std::printf("%s\n", j.dump(2).c_str());

  if (!markdown.empty()) {
    const auto& c30 = curve[i30];
    std::ofstream md(markdown);
    md << "# Accuracy: the paper's Fig. 3 and Table I on simulated KVH 1750 data\n\n"
          "Produced by `scripts/accuracy.sh` (fixed seed "
       << base_seed
       << "; it rebuilds this file and the figure). All data is simulated: a KVH 1750-class IMU "
          "(ARW 0.012 deg/sqrt(h), accelerometer 0.12 mg/sqrt(Hz), white noise), each simulated "
          "unit with its own constant biases of about 1 deg/h per gyro axis and 2 mg per "
          "accelerometer axis (random sign, 0.7-1.3 x), at 49 deg N. Calibration: a 12-pose "
          "campaign per unit (60 s holds, 5 s turns) through the static detector and "
          "`calibrate_biases` (docs/calibration.md). North seeking: TRIAD on the mean of the "
          "first T seconds of a still recording at a random heading and +-5 deg tilt.\n\n"
          "## Fig. 3: heading error vs averaging time\n\n"
       << "![RMS heading error vs averaging time](" << figure << ")\n\n"
       << "RMS heading error over " << fig.runs
       << " simulated units (the paper plots the angular deviation of one unit):\n\n"
          "| averaging time [s] | white-noise floor [deg] | uncalibrated [deg] | calibrated, joint "
          "[deg] | calibrated, paper method [deg] |\n|---:|---:|---:|---:|---:|\n";
    for (const auto& p : curve) {
      md << "| " << p["averaging_s"].get<double>() << " | "
         << fmt("%.3f", p["floor_deg"].get<double>()) << " | "
         << fmt("%.2f", p["uncalibrated_deg"].get<double>()) << " | "
         << fmt("%.3f", p["calibrated_joint_deg"].get<double>()) << " | "
         << fmt("%.3f", p["calibrated_paper_deg"].get<double>()) << " |\n";
    }
    md << "\nThe floor is ARW / (sqrt(T) Omega_e cos(lat)) (docs/estimator.md). Uncalibrated, the "
          "east component of the gyro bias sets a heading error of b_E / (Omega_e cos(lat)) "
          "(5.8 deg per deg/h at 49 deg) that no averaging removes. Calibrated, the error "
          "follows the floor until the residual bias error of the calibration (about "
       << fmt("%.3f", joint_rms_deg_h) << " deg/h per axis, i.e. ~"
       << fmt("%.2f",
              joint_rms_deg_h * kRadSPerDegH / (omega * std::cos(kLatitudeDeg * kDeg)) / kDeg)
       << " deg) takes over at a few hundred seconds: a longer calibration campaign pushes "
          "that knee out. As the paper notes, calibration does not change the precision (the "
          "noise part); it removes the bias part.\n\n"
          "## Default (joint) vs the paper's magnitude-only estimator\n\n"
       << "Over the same " << fig.runs << " campaigns the RMS gyro-bias error is "
       << fmt("%.4f", joint_rms_deg_h)
       << " deg/h with the joint estimator (magnitudes + the "
          "vertical earth-rate component) and "
       << fmt("%.4f", paper_rms_deg_h) << " deg/h with `--method paper` (Eq. 7): ratio **"
       << fmt("%.2f", ratio) << "**. The RMS of (error / reported sigma) of the joint estimate is "
       << fmt("%.2f", std::sqrt(fig.gyro_z2 / fig.gyro_z_n))
       << " (1 = honest sigmas). The vertical constraint fixes the earth rate's up component "
          "in every pose, in addition to the magnitude (which fixes the component along the "
          "earth axis); only east, which is what north seeking measures, stays free.\n\n"
          "## Table I\n\n"
          "Landmark-bearing evaluation as in the paper (section III.B): 14 landmarks 3-15 km "
          "around the observer, three 30 s bearings each, a 1.5 deg tube misalignment the "
          "evaluation does not know, mean absolute deviation over all pairs of bearings to "
          "different landmarks (`gyrocompass bearing evaluate`), averaged over "
       << campaigns
       << " simulated units (each with its own biases and calibration campaign).\n\n"
          "| | AHRS (Octans Nano class) | paper (real KVH 1750) | this project (simulated KVH "
          "1750) |\n"
          "|---|---:|---:|---:|\n"
          "| heading accuracy @ lat 49 deg | 0.76 deg | 2.11 deg calibrated, 2.47 deg "
          "uncalibrated (pair deviation) | "
       << fmt("%.2f", mean(stats.mad_cal)) << " deg calibrated, "
       << fmt("%.2f", mean(stats.mad_raw))
       << " deg uncalibrated (pair deviation); RMS heading error at 30 s: "
       << fmt("%.2f", c30["calibrated_joint_deg"].get<double>()) << " deg calibrated, "
       << fmt("%.2f", c30["uncalibrated_deg"].get<double>())
       << " deg uncalibrated |\n"
          "| settling time | < 300 s | 30 s | 30 s |\n"
          "| weight | 9.5 kg | 0.7 kg | 0.7 kg (same IMU) |\n\n"
          "The pair deviation of two bearings with independent errors of sigma has a mean "
          "absolute value of 2 sigma / sqrt(pi) = 1.13 sigma, so the calibrated figure here "
          "corresponds to the 30 s floor of 0.76 deg. The paper's real unit had further error "
          "sources this simulation does not model (bias instability and temperature drift, "
          "the accelerometer's scale and misalignment, the landmarks' own coordinates, "
          "operator pointing). The uncalibrated figure depends on the biases: about 1 deg/h "
          "here, apparently less in the paper's unit.\n\n"
          "Per campaign (calibrated / uncalibrated, deg):";
    for (std::size_t c = 0; c < stats.mad_cal.size(); ++c) {
      md << " " << fmt("%.2f", stats.mad_cal[c]) << " / " << fmt("%.2f", stats.mad_raw[c])
         << (c + 1 < stats.mad_cal.size() ? ";" : ".");
    }
    md << "\n\n## Reproduce\n\n```sh\nscripts/accuracy.sh      # Release build, " << fig.runs
       << " units + " << campaigns
       << " campaigns, about a minute\n```\n\nThe acceptance tests check the same claims on "
          "20 seeds (tests/calibration/calibration_acceptance_test.cpp): sigmas within a factor "
          "2 of the scatter, calibrated 30 s RMS within 1.3x the floor, several degrees "
          "uncalibrated, the joint estimator better than the paper's.\n";
  }
  return 0;
}
