// File: profile.hpp
// Which Fast DDS XML participant profile a lamas process uses (design.md
// section 3). Every file in deploy/profiles/ defines one participant profile
// named "lamas_participant", so switching networks means switching the file:
//
//   loopback.xml          the default: UDPv4 on 127.0.0.1 only, no multicast
//   loopback-shm.xml      the same plus shared memory (not safe against kill -9)
//   discovery-server.xml  CLIENT of a `fastdds discovery` server
//   cross-host.xml        unicast discovery with explicit peers (a template)
//
// Resolution order of ResolveProfile(spec):
//   1. `spec` (a `--dds-profile` flag), if not empty;
//   2. the environment variable LAMAS_DDS_PROFILE;
//   3. loopback.xml next to the executable: <exe dir>/../share/lamas/profiles/
//      (the installed layout, cmake/install.cmake; the build tree mirrors it
//      with a link build/share/lamas/profiles -> deploy/profiles), then
//      <exe dir>/profiles/. No source path is compiled in.
// A profile may list an environment variable it cannot work without in the
// participant property "lamas.require_env" (discovery-server.xml needs
// ROS_DISCOVERY_SERVER); LoadProfile refuses to go on without it.
// A spec is "FILE" or "NAME@FILE" (the syntax of `fastdds discovery -x`).
// One process loads one profile file: Fast DDS keeps profiles in a process-wide
// registry, and two files defining "lamas_participant" would collide.
//
//   lamas::dds::Participant participant(/*domain=*/0, lamas::dds::ResolveProfile(flag));
#pragma once

#include <string>
#include <string_view>

#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>

namespace lamas::dds {

inline constexpr std::string_view kProfileName = "lamas_participant";
inline constexpr std::string_view kProfileEnvVar = "LAMAS_DDS_PROFILE";
inline constexpr std::string_view kDefaultProfileFile = "loopback.xml";
inline constexpr std::string_view kRequireEnvProperty = "lamas.require_env";

struct ProfileSelection {
  std::string file;  // an XML profiles file; absolute after ResolveProfile
  std::string name = std::string(kProfileName);
  std::string origin = "--dds-profile";  // where `file` came from, for messages
};

// Parses "FILE" or "NAME@FILE"; throws UsageError on an empty part.
ProfileSelection ParseProfileSpec(std::string_view spec);

// Applies the resolution order above; throws UsageError naming every place it
// looked when no file exists.
ProfileSelection ResolveProfile(std::string_view spec = {});

// Loads `selection.file` into the process-wide Fast DDS profile registry (once
// per process), checks that it defines `selection.name` and that the
// variable named by its lamas.require_env property is set, before any entity
// is created. Throws UsageError naming where the file came from (--dds-profile).
void LoadProfile(const ProfileSelection& selection);

// DDS Security with Fast DDS's built-in plugins (deploy/security/README.md):
// DDS:Auth:PKI-DH, DDS:Access:Permissions, DDS:Crypto:AES-GCM-GMAC. `dir` is
// what scripts/make_certs.sh wrote: identity_ca.pem, permissions_ca.pem,
// governance.p7s and <role>/{cert.pem,key.pem,permissions.p7s}. An empty dir
// means no security.
struct SecurityFiles {
  std::string dir;
  std::string role;  // referee, store, agent, walker or monitor
};

// The secure profile's roles, as scripts/make_certs.sh names them.
inline constexpr std::string_view kSecurityRoles[] = {"referee", "store", "agent", "walker", "monitor"};

// scripts/make_certs.sh as <exe dir>/../share/lamas/make_certs.sh (installed,
// or the build tree's link to it). Throws UsageError when it does not exist.
std::string MakeCertsScript();

// Adds the plugins' properties for `security` to `qos` (nothing when its dir
// is empty). Throws UsageError (--security) naming the first file that does not exist.
void AddSecurityProperties(const SecurityFiles& security,
                           eprosima::fastdds::dds::DomainParticipantQos& qos);

}  // namespace lamas::dds
