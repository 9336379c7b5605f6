#include "common/dds/profile.hpp"

#include <unistd.h>

#include <array>
#include <cstdlib>
#include <filesystem>
#include <mutex>
#include <vector>

#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>
#include <fastdds/rtps/attributes/PropertyPolicy.h>

#include "common/dds/dds_error.hpp"

namespace lamas::dds {
namespace {

namespace fs = std::filesystem;
namespace fdds = eprosima::fastdds::dds;

fs::path ExecutableDir() {
  std::array<char, 4096> buffer{};
  const ssize_t n = ::readlink("/proc/self/exe", buffer.data(), buffer.size() - 1);
  if (n <= 0) return {};
  return fs::path(std::string(buffer.data(), static_cast<std::size_t>(n))).parent_path();
}

std::vector<fs::path> DefaultCandidates() {
  std::vector<fs::path> candidates;
  const fs::path exe_dir = ExecutableDir();
  if (!exe_dir.empty()) {
    candidates.push_back(exe_dir / "../share/lamas/profiles" / kDefaultProfileFile);
    candidates.push_back(exe_dir / "profiles" / kDefaultProfileFile);
  }
  return candidates;
}

ProfileSelection Absolute(ProfileSelection selection, std::string_view origin) {
  std::error_code error;
  const fs::path path = fs::canonical(selection.file, error);
  if (error || !fs::is_regular_file(path)) {
    std::string message(origin);  // built with +=: GCC 12 warns falsely (-Wrestrict) on origin + "..."
    message += ": DDS profile file '" + selection.file + "' does not exist";
    throw UsageError(message);
  }
  selection.file = path.string();
  selection.origin = std::string(origin);
  return selection;
}

}  // namespace

ProfileSelection ParseProfileSpec(std::string_view spec) {
  ProfileSelection selection;
  const auto at = spec.find('@');
  if (at == std::string_view::npos) {
    selection.file = std::string(spec);
  } else {
    selection.name = std::string(spec.substr(0, at));
    selection.file = std::string(spec.substr(at + 1));
  }
  if (selection.file.empty() || selection.name.empty()) {
    throw UsageError("--dds-profile '" + std::string(spec) + "': expected FILE or NAME@FILE");
  }
  return selection;
}

ProfileSelection ResolveProfile(std::string_view spec) {
  if (!spec.empty()) return Absolute(ParseProfileSpec(spec), "--dds-profile");
  const std::string env_var(kProfileEnvVar);
  if (const char* env = std::getenv(env_var.c_str()); env != nullptr && *env != '\0') {
    return Absolute(ParseProfileSpec(env), env_var);
  }
  std::string tried;
  for (const fs::path& candidate : DefaultCandidates()) {
    std::error_code error;
    if (fs::is_regular_file(candidate, error)) {
      return Absolute(ProfileSelection{.file = candidate.string()}, "the default location");
    }
    tried += ' ';  // not " " + path: GCC 12 warns falsely (-Wrestrict) on that temporary
    tried += candidate.lexically_normal().string();
  }
  throw UsageError("no DDS profile found: set --dds-profile or " + env_var + "; tried" + tried);
}

void LoadProfile(const ProfileSelection& selection) {
  // Fast DDS caches parsed files by name; the mutex keeps our first-load
  // error reporting race-free when services share a process (tests).
  static std::mutex mutex;
  const std::lock_guard lock(mutex);
  auto* factory = fdds::DomainParticipantFactory::get_instance();
  if (factory->load_XML_profiles_file(selection.file) != ReturnCode::RETCODE_OK) {
    throw UsageError(selection.origin + ": DDS profile file '" + selection.file +
                     "' does not parse (or redefines a profile already loaded from another file)");
  }
  fdds::DomainParticipantQos qos;
  if (factory->get_participant_qos_from_profile(selection.name, qos) !=
      ReturnCode::RETCODE_OK) {
    throw UsageError(selection.origin + ": DDS profile file '" + selection.file + "' has no participant profile '" +
                     selection.name + "'");
  }
  const std::string* required = eprosima::fastrtps::rtps::PropertyPolicyHelper::find_property(
      qos.properties(), std::string(kRequireEnvProperty));
  if (required != nullptr && !required->empty()) {
    const char* value = std::getenv(required->c_str());
    if (value == nullptr || *value == '\0') {
      throw UsageError(selection.origin + ": DDS profile '" + selection.name + "' in " + selection.file + " needs " +
                       *required + " (e.g. " + *required + "=127.0.0.1:11811)");
    }
  }
}

std::string MakeCertsScript() {
  std::vector<fs::path> candidates;
  if (const fs::path exe_dir = ExecutableDir(); !exe_dir.empty()) {
    candidates.push_back(exe_dir / "../share/lamas/make_certs.sh");
  }
  for (const fs::path& candidate : candidates) {
    std::error_code error;
    if (fs::is_regular_file(candidate, error)) return candidate.lexically_normal().string();
  }
  throw UsageError("scripts/make_certs.sh not found; make the keys yourself and pass --security DIR");
}

void AddSecurityProperties(const SecurityFiles& security, fdds::DomainParticipantQos& qos) {
  if (security.dir.empty()) return;
  const fs::path dir = fs::absolute(security.dir);
  const auto file = [&](const fs::path& relative) {
    const fs::path path = (dir / relative).lexically_normal();
    std::error_code error;
    if (!fs::is_regular_file(path, error)) {
      throw UsageError("--security: " + path.string() + " does not exist (make it with scripts/make_certs.sh " +
                     dir.string() + "; role '" + security.role + "')");
    }
    return "file://" + path.string();  // the only URI form the built-in plugins read
  };
  const fs::path role = security.role;
  const std::pair<const char*, std::string> properties[] = {
      {"dds.sec.auth.plugin", "builtin.PKI-DH"},
      {"dds.sec.auth.builtin.PKI-DH.identity_ca", file("identity_ca.pem")},
      {"dds.sec.auth.builtin.PKI-DH.identity_certificate", file(role / "cert.pem")},
      {"dds.sec.auth.builtin.PKI-DH.private_key", file(role / "key.pem")},
      {"dds.sec.access.plugin", "builtin.Access-Permissions"},
      {"dds.sec.access.builtin.Access-Permissions.permissions_ca", file("permissions_ca.pem")},
      {"dds.sec.access.builtin.Access-Permissions.governance", file("governance.p7s")},
      {"dds.sec.access.builtin.Access-Permissions.permissions", file(role / "permissions.p7s")},
      {"dds.sec.crypto.plugin", "builtin.AES-GCM-GMAC"},
  };
  for (const auto& [name, value] : properties) qos.properties().properties().emplace_back(name, value);
}

}  // namespace lamas::dds
