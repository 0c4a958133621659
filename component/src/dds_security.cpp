#include "gyrocompass/component/dds_security.hpp"

#include <cstdlib>
#include <filesystem>
#include <stdexcept>
#include <string_view>

namespace gyrocompass::component {

namespace {

// "file:" URI of the file named by config key security.<key>.
std::string file_uri(std::string_view key, const std::string& path) {
  const std::string name = "security." + std::string(key);
  if (path.empty()) {
    throw config::ConfigError(name +
                              " is empty: security.enabled = true needs every security "
                              "file (scripts/make-security.sh writes them)");
  }
  if (path.find_first_of(",<>&") != std::string::npos) {
    throw config::ConfigError(name + " = \"" + path +
                              "\": the path must not contain ',', '<', '>' or '&'");
  }
  std::error_code error;
  if (!std::filesystem::is_regular_file(path, error)) {
    throw config::ConfigError(name + " = \"" + path + "\": no such file");
  }
  return "file:" + std::filesystem::absolute(path, error).string();
}

}  // namespace

std::string security_fragment(const config::SecurityConfig& s) {
  std::string xml = "<CycloneDDS><Domain id=\"any\"><Security><Authentication>";
  xml += "<IdentityCA>" + file_uri("identity_ca", s.identity_ca) + "</IdentityCA>";
  xml += "<IdentityCertificate>" + file_uri("identity_certificate", s.identity_certificate) +
         "</IdentityCertificate>";
  xml += "<PrivateKey>" + file_uri("private_key", s.private_key) + "</PrivateKey>";
  xml += "</Authentication><AccessControl>";
  xml += "<PermissionsCA>" + file_uri("permissions_ca", s.permissions_ca) + "</PermissionsCA>";
  xml += "<Governance>" + file_uri("governance", s.governance) + "</Governance>";
  xml += "<Permissions>" + file_uri("permissions", s.permissions) + "</Permissions>";
  xml += "</AccessControl></Security></Domain></CycloneDDS>";
  return xml;
}

void select_dds_security(const config::SecurityConfig& security) {
  if (!security.enabled) return;
  const std::string fragment = security_fragment(security);
  const char* current = std::getenv("CYCLONEDDS_URI");
  const std::string uri =
      (current != nullptr && *current != '\0') ? std::string(current) + "," + fragment : fragment;
  if (::setenv("CYCLONEDDS_URI", uri.c_str(), 1) != 0) {
    throw std::runtime_error("cannot set CYCLONEDDS_URI for DDS Security");
  }
}

}  // namespace gyrocompass::component
