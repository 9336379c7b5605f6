// `cmake --install build --prefix P` gives a self-contained tree (cmake/install.cmake):
// P/bin/lamas launch, started from an unrelated directory, finds the services
// beside itself and the DDS profile in P/share/lamas/profiles, ends with the
// in-process table, and leaves no process, file or /dev/shm entry behind.
#include <dirent.h>

#include <filesystem>
#include <set>
#include <string>

#include <gtest/gtest.h>

#include "tests/dds/support.hpp"
#include "tests/support/command_runner.hpp"

namespace lamas::testing {
namespace {

namespace fs = std::filesystem;

const std::string kPrograms[] = {"lamas", "lamas-store", "lamas-referee", "lamas-agent", "lamas-walker"};

std::set<std::string> Entries(const fs::path& dir) {
  std::set<std::string> names;
  std::error_code error;
  for (const auto& entry : fs::directory_iterator(dir, error)) names.insert(entry.path().filename().string());
  return names;
}

// Pids whose executable lies under `prefix`.
std::set<std::string> ProcessesUnder(const std::string& prefix) {
  std::set<std::string> pids;
  std::error_code error;
  for (const auto& entry : fs::directory_iterator("/proc", error)) {
    std::error_code ignored;
    const std::string exe = fs::read_symlink(entry.path() / "exe", ignored).string();
    if (exe.rfind(prefix + "/", 0) == 0) pids.insert(entry.path().filename().string());
  }
  return pids;
}

// /dev/shm names some live process has mapped.
std::set<std::string> MappedByAnyProcess() {
  std::set<std::string> names;
  std::error_code error;
  for (const auto& entry : fs::directory_iterator("/proc", error)) {
    const std::string maps = ReadText((entry.path() / "maps").string());
    for (std::size_t at = maps.find("/dev/shm/"); at != std::string::npos; at = maps.find("/dev/shm/", at + 1)) {
      const std::size_t end = maps.find('\n', at);
      names.insert(maps.substr(at + 9, end == std::string::npos ? std::string::npos : end - at - 9));
    }
  }
  return names;
}

// "cd DIR && env -u LAMAS_DDS_PROFILE COMMAND": nothing points the installed
// binaries at the sources.
CommandResult RunIn(const std::string& dir, const std::string& command) {
  return RunCommand("cd '" + dir + "' && env -u LAMAS_DDS_PROFILE " + command);
}

class InstalledTree : public ::testing::Test {
 protected:
  void SetUp() override {
    const CommandResult install = RunCommand(std::string(LAMAS_CMAKE_COMMAND) + " --install " +
                                             LAMAS_BUILD_DIR + " --prefix " + prefix());
    ASSERT_EQ(install.exit_code, 0) << install.out << install.err;
  }
  std::string prefix() const { return root_.path() + "/prefix"; }
  std::string bin(const std::string& program) const { return prefix() + "/bin/" + program; }

  TempDir root_;  // the prefix and the working directory; removed at the end
};

TEST_F(InstalledTree, HoldsTheFiveProgramsProfilesSecurityTemplatesAndGames) {
  for (const std::string& program : kPrograms) {
    EXPECT_EQ(::access(bin(program).c_str(), X_OK), 0) << program;
  }
  const std::string share = prefix() + "/share/lamas/";
  for (const char* file : {"profiles/loopback.xml", "profiles/discovery-server.xml", "profiles/cross-host.xml",
                           "security/roles.conf", "security/governance.xml", "games/gg1.textproto",
                           "games/corridor5x5.grid", "make_certs.sh"}) {
    EXPECT_TRUE(fs::is_regular_file(share + file)) << file;
  }
  // Nothing but bin/ and share/ (no libraries, headers or test programs).
  EXPECT_EQ(Entries(prefix()), (std::set<std::string>{"bin", "share"}));
  EXPECT_EQ(Entries(prefix() + "/bin").size(), std::size(kPrograms));
}

TEST_F(InstalledTree, LaunchFromAnotherDirectoryEndsWithTheInProcessTableAndLeavesNothingBehind) {
  const std::string work = root_.path() + "/elsewhere";
  fs::create_directories(work);
  const std::string flags = "--game gg1 --algorithm proposed --episodes 20 --seed 21";
  const std::set<std::string> shm_before = Entries("/dev/shm");

  const CommandResult launch =
      RunIn(work, bin("lamas") + " launch --json --quiet --mode lockstep --walkers 2 --domain " +
                      std::to_string(dds::testing::ProcessDomain()) + " --out run " + flags);
  ASSERT_EQ(launch.exit_code, 0) << launch.err;
  const CommandResult train = RunIn(work, bin("lamas") + " train --runs 1 --json " + flags);
  ASSERT_EQ(train.exit_code, 0) << train.err;
  ASSERT_FALSE(JsonField(train.out, "table_sha256").empty());
  EXPECT_EQ(JsonField(launch.out, "table_sha256"), JsonField(train.out, "table_sha256"));

  EXPECT_TRUE(ProcessesUnder(prefix()).empty());
  EXPECT_EQ(Entries(work), (std::set<std::string>{"run"}));  // only the --out directory
  // No Fast DDS file in /dev/shm that appeared during the run and that no live
  // process maps (other tests' live segments may come and go meanwhile).
  const std::set<std::string> mapped = MappedByAnyProcess();
  std::set<std::string> left;
  for (const std::string& name : Entries("/dev/shm")) {
    if (shm_before.contains(name) || name.find("fast") == std::string::npos) continue;
    std::string base = name;  // a segment's "_el"/"_sl" lock files go with it
    if (base.ends_with("_el") || base.ends_with("_sl")) base.resize(base.size() - 3);
    if (!mapped.contains(name) && !mapped.contains(base)) left.insert(name);
  }
  EXPECT_TRUE(left.empty()) << *left.begin();
}

// The profile comes from the installed tree and nowhere else: without
// P/share/lamas/profiles/loopback.xml a service names exactly that place.
TEST_F(InstalledTree, ServicesLookForTheirProfileOnlyInTheInstalledShareDirectory) {
  fs::remove(prefix() + "/share/lamas/profiles/loopback.xml");
  const CommandResult store = RunIn(root_.path(), bin("lamas-store") + " --domain " +
                                                      std::to_string(dds::testing::ProcessDomain()));
  EXPECT_NE(store.exit_code, 0);
  EXPECT_NE(store.err.find(prefix() + "/share/lamas/profiles/loopback.xml"), std::string::npos) << store.err;
  EXPECT_EQ(store.err.find(LAMAS_BUILD_DIR), std::string::npos) << store.err;
  EXPECT_TRUE(ProcessesUnder(prefix()).empty());
}

}  // namespace
}  // namespace lamas::testing
