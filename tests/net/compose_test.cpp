// deploy/docker-compose.yml is valid for Debian's docker-compose (no engine
// runs here, so `docker-compose config` is the check), and every lamas service
// runs exactly the command line `lamas launch` gives that role, so the compose
// topology is the launched one (issue 4, Deployment).
#include <gtest/gtest.h>

#include <map>
#include <set>
#include <sstream>

#include "tests/net/net_support.hpp"

namespace lamas::protocol {}
namespace lamas::net::testing {
using namespace lamas::protocol;  // NOLINT: the roles are built on the protocol core
namespace {

using lamas::testing::ReadText;
using lamas::testing::RunCommand;

const std::string kCompose = std::string(LAMAS_SOURCE_DIR) + "/deploy/docker-compose.yml";
const std::string kProfile = "/usr/local/share/lamas/profiles/discovery-server.xml";

struct ComposeService {
  std::string command;  // the list form joined by spaces
  std::string restart;
  bool fixed_name_or_ports = false;
};

std::string Unquote(std::string value) {
  if (value.size() >= 2 && (value.front() == '\'' || value.front() == '"') && value.back() == value.front()) {
    value = value.substr(1, value.size() - 2);
  }
  return value;
}

// The services of `docker-compose config`'s normalised output: two-space
// service keys, list-form commands.
std::map<std::string, ComposeService> ParseConfig(const std::string& yaml) {
  std::map<std::string, ComposeService> services;
  std::istringstream in(yaml);
  std::string line, section, service;
  bool in_command = false;
  while (std::getline(in, line)) {
    if (!line.empty() && line[0] != ' ') section = line;
    if (section != "services:") continue;
    if (line.rfind("  ", 0) == 0 && line.size() > 2 && line[2] != ' ' && line.back() == ':') {
      service = line.substr(2, line.size() - 3);
      services[service];
      in_command = false;
      continue;
    }
    if (line.rfind("    command:", 0) == 0) {
      in_command = true;
      continue;
    }
    if (in_command && line.rfind("    - ", 0) == 0) {
      std::string& command = services[service].command;
      command += (command.empty() ? "" : " ") + Unquote(line.substr(6));
      continue;
    }
    in_command = false;
    if (line.rfind("    restart: ", 0) == 0) services[service].restart = line.substr(13);
    if (line.rfind("    container_name:", 0) == 0 || line.rfind("    ports:", 0) == 0) {
      services[service].fixed_name_or_ports = true;
    }
  }
  return services;
}

std::map<std::string, ComposeService> ComposeConfig(const std::string& file = kCompose) {
  const auto r = RunCommand("docker-compose -f " + file + " config");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return ParseConfig(r.out);
}

// The walkers' metrics port in the compose file: every walker container has
// its own network namespace, so all take the first walker's port of the launch.
constexpr int kMetricsPort = 9464;

// `line` with a walker's --metrics-port replaced by the compose walkers' one
// (after the stores, the referee and two agents).
std::string AsComposeWalker(std::string line, int stores) {
  const int kWalkerMetricsPort = kMetricsPort + stores + 3;
  const std::string flag = " --metrics-port ";
  const auto at = line.find(flag);
  if (line.rfind("lamas-walker ", 0) != 0 || at == std::string::npos) return line;
  const auto end = line.find(' ', at + flag.size());
  return line.replace(at + flag.size(), end == std::string::npos ? std::string::npos : end - at - flag.size(),
                      std::to_string(kWalkerMetricsPort));
}

// The command lines of `lamas launch` for the compose run, one per role (the
// walkers' metrics ports as in compose).
std::set<std::string> LaunchCommands(int stores = 1) {
  const auto r = RunCommand(Bin("lamas") + " launch --dry-run --domain 0 --run gg1 --walkers 8 --episodes 1000 "
                            "--out /data/out --profile " + kProfile + " --metrics-port " + std::to_string(kMetricsPort) +
                            " --metrics-address 0.0.0.0" + (stores > 1 ? " --stores " + std::to_string(stores) : ""));
  EXPECT_EQ(r.exit_code, 0) << r.err;
  std::set<std::string> lines;
  std::istringstream in(r.out);
  for (std::string line; std::getline(in, line);) lines.insert(AsComposeWalker(line, stores));
  return lines;
}

TEST(Compose, DockerComposeConfigAcceptsTheFileWithTheWholeTopology) {
  const auto services = ComposeConfig();
  std::set<std::string> names;
  for (const auto& [name, s] : services) names.insert(name);
  EXPECT_EQ(names, (std::set<std::string>{"agent-0", "agent-1", "discovery", "referee", "store", "walker"}));
  for (const auto& [name, s] : services) EXPECT_EQ(s.restart, "on-failure") << name;
  EXPECT_EQ(services.at("discovery").command.rfind("fastdds discovery -i 0", 0), 0u);
  // `--scale walker=8` needs a walker without a fixed container name or ports.
  EXPECT_FALSE(services.at("walker").fixed_name_or_ports);
}

TEST(Compose, EveryLamasServiceRunsExactlyTheCommandLamasLaunchUses) {
  const std::set<std::string> launch = LaunchCommands();
  ASSERT_EQ(launch.size(), 5u) << "store, referee, two agents and one walker command line";
  std::set<std::string> compose;
  for (const auto& [name, s] : ComposeConfig()) {
    if (name != "discovery") compose.insert(s.command);
  }
  EXPECT_EQ(compose, launch);
}

// Issue 14: scripts/compose_stores.sh K gives each store partition its own
// service (a fixed --partition P/K), and every service still runs exactly the
// command line of `lamas launch --stores K`.
TEST(Compose, GeneratedPartitionedFileRunsExactlyTheCommandsOfLamasLaunchWithStores) {
  for (int stores : {2, 3}) {
    lamas::testing::TempDir dir;
    const std::string file = dir.path() + "/deploy/docker-compose.stores.yml";  // the build context is ..
    const auto made = RunCommand("mkdir -p " + dir.path() + "/deploy && " + std::string(LAMAS_SOURCE_DIR) +
                                 "/scripts/compose_stores.sh " + std::to_string(stores) + " > " + file);
    ASSERT_EQ(made.exit_code, 0) << made.err;
    const auto services = ComposeConfig(file);
    std::set<std::string> names, compose;
    for (const auto& [name, s] : services) {
      names.insert(name);
      if (name != "discovery") compose.insert(s.command);
    }
    for (int p = 0; p < stores; ++p) EXPECT_EQ(names.count("store-" + std::to_string(p)), 1u) << p;
    EXPECT_EQ(names.count("store"), 0u);
    EXPECT_EQ(compose, LaunchCommands(stores)) << stores << " partitions";
    EXPECT_EQ(services.at("referee").restart, services.at("store-1").restart)
        << "a partitioned run's referee is restarted as the one of a single store is";
    EXPECT_EQ(services.at("store-1").restart, "on-failure");
  }
  EXPECT_NE(RunCommand(std::string(LAMAS_SOURCE_DIR) + "/scripts/compose_stores.sh 0").exit_code, 0);
}

TEST(Compose, EveryServiceUsesTheDiscoveryServerProfile) {
  const std::string yaml = RunCommand("docker-compose -f " + kCompose + " config").out;
  const auto services = ComposeConfig();
  for (const auto& [name, s] : services) {
    if (name == "discovery") continue;
    EXPECT_NE(s.command.find("--dds-profile " + kProfile), std::string::npos) << name;
  }
  std::size_t env = 0;
  for (std::size_t at = yaml.find("ROS_DISCOVERY_SERVER: discovery:11811"); at != std::string::npos;
       at = yaml.find("ROS_DISCOVERY_SERVER: discovery:11811", at + 1)) {
    ++env;
  }
  EXPECT_EQ(env, services.size());
}

// The image is two stages (issue 10): the build stage installs what
// scripts/setup.sh installs and `cmake --install`s the project into a prefix;
// the runtime stage holds runtime packages and that prefix in /usr/local, where
// the compose file's profile paths point.
TEST(Compose, TheDockerfileBuildsThroughScriptsSetupShAndRunsOnlyTheInstalledTree) {
  const std::string dockerfile = ReadText(std::string(LAMAS_SOURCE_DIR) + "/deploy/Dockerfile");
  const std::size_t build = dockerfile.find("\nFROM debian:12 AS build\n");
  const std::size_t runtime = dockerfile.find("\nFROM debian:12 AS runtime\n");
  ASSERT_NE(build, std::string::npos);
  ASSERT_NE(runtime, std::string::npos);
  ASSERT_LT(build, runtime);
  const std::string build_stage = dockerfile.substr(build, runtime - build);
  const std::string runtime_stage = dockerfile.substr(runtime);
  EXPECT_NE(build_stage.find("scripts/setup.sh"), std::string::npos);
  EXPECT_NE(build_stage.find("cmake --install /tmp/build --prefix /opt/lamas"), std::string::npos);
  EXPECT_NE(runtime_stage.find("COPY --from=build /opt/lamas/ /usr/local/"), std::string::npos);
  EXPECT_NE(runtime_stage.find("/usr/local/share/lamas/profiles"), std::string::npos);
  for (const char* build_only : {"setup.sh", "build-essential", "cmake", "-dev"}) {
    EXPECT_EQ(runtime_stage.find(build_only), std::string::npos) << build_only;
  }
}

}  // namespace
}  // namespace lamas::net::testing
