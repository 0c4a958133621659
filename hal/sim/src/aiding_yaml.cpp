#include "gyrocompass/hal/sim/aiding_yaml.hpp"

#include <string>

#include "yaml_reader.hpp"

namespace gyrocompass::hal::sim {

AidingSensors load_aiding_yaml(const std::string& path) {
  const YamlReader reader(path);
  const YAML::Node root = reader.load();
  AidingSensors sensors;
  if (!root || root.IsNull()) return sensors;
  if (!root.IsMap()) reader.fail("the document must be a mapping");
  if (const YAML::Node n = root["dvl"]) {
    DvlModel& d = sensors.dvl;
    reader.check_keys(
        n, "dvl",
        {"rate_hz", "noise_m_s", "scale_error", "mount_rpy_deg", "misalignment_deg", "lever_arm_m",
         "dropouts", "dropout_probability", "outlier_fraction", "outlier_size_m_s"});
    reader.number(n, "rate_hz", "dvl.", d.rate_hz);
    reader.number(n, "noise_m_s", "dvl.", d.noise_m_s);
    reader.number(n, "scale_error", "dvl.", d.scale_error);
    reader.vector3(n, "mount_rpy_deg", "dvl.", d.mount_rpy_deg);
    reader.vector3(n, "misalignment_deg", "dvl.", d.misalignment_deg);
    reader.vector3(n, "lever_arm_m", "dvl.", d.lever_arm_b_m);
    const YAML::Node dropouts = reader.list(n, "dropouts", "dvl.");
    for (std::size_t i = 0; dropouts && i < dropouts.size(); ++i) {
      const std::string at = "dvl.dropouts[" + std::to_string(i) + "]";
      reader.check_keys(dropouts[i], at, {"start_s", "duration_s"});
      DvlDropout dropout;
      reader.number(dropouts[i], "start_s", at + ".", dropout.start_s);
      reader.number(dropouts[i], "duration_s", at + ".", dropout.duration_s);
      d.dropouts.push_back(dropout);
    }
    reader.number(n, "dropout_probability", "dvl.", d.dropout_probability);
    reader.number(n, "outlier_fraction", "dvl.", d.outlier_fraction);
    reader.number(n, "outlier_size_m_s", "dvl.", d.outlier_size_m_s);
  }
  if (const YAML::Node n = root["depth_sensor"]) {
    DepthSensorModel& d = sensors.depth_sensor;
    reader.check_keys(n, "depth_sensor", {"rate_hz", "noise_m", "bias_m", "lever_arm_m"});
    reader.number(n, "rate_hz", "depth_sensor.", d.rate_hz);
    reader.number(n, "noise_m", "depth_sensor.", d.noise_m);
    reader.number(n, "bias_m", "depth_sensor.", d.bias_m);
    reader.vector3(n, "lever_arm_m", "depth_sensor.", d.lever_arm_b_m);
  }
  try {
    validate(sensors.dvl);
    validate(sensors.depth_sensor);
  } catch (const SourceError& e) {
    reader.fail(e.what());
  }
  return sensors;
}

}  // namespace gyrocompass::hal::sim
