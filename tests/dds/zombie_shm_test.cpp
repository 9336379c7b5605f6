// A killed process's shared-memory files are removed whatever its port
// number (Fast DDS's own tool sees only five digits), and the files of a
// live owner, or of a port just being created, are left alone.
#include <gtest/gtest.h>

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "common/dds/zombie_shm.hpp"
#include "tests/support/command_runner.hpp"

namespace lamas::dds {
namespace {

namespace fs = std::filesystem;
using std::chrono::seconds;

void Touch(const fs::path& path) { std::ofstream(path) << "x"; }

void Age(const fs::path& path) { fs::last_write_time(path, fs::file_time_type::clock::now() - std::chrono::hours(1)); }

struct ShmDir {
  testing::TempDir temp;
  fs::path at(const std::string& name) const { return fs::path(temp.path()) / name; }
  void port(const std::string& base) {
    Touch(at(base));
    Touch(at(base + "_el"));
    Touch(at("sem." + base + "_mutex"));
  }
};

TEST(ZombieShm, DeadPortsAndSegmentsOfAnyNumberGoWithTheirLockAndMutex) {
  ShmDir dir;
  dir.port("fastrtps_port1817263541");  // above 65535, as lamas draws them
  dir.port("fastrtps_port7411");
  Touch(dir.at("fastrtps_0123456789abcdef"));
  Touch(dir.at("fastrtps_0123456789abcdef_el"));
  EXPECT_EQ(RemoveZombieShmFiles(dir.temp.path()), 8);
  EXPECT_TRUE(fs::is_empty(dir.temp.path()));
}

TEST(ZombieShm, APortWhoseOwnerHoldsItsLockIsKept) {
  ShmDir dir;
  dir.port("fastrtps_port90000001");
  const int fd = ::open(dir.at("fastrtps_port90000001_el").c_str(), O_RDWR);
  ASSERT_GE(fd, 0);
  ASSERT_EQ(::flock(fd, LOCK_EX | LOCK_NB), 0);
  EXPECT_EQ(RemoveZombieShmFiles(dir.temp.path()), 0);
  EXPECT_TRUE(fs::exists(dir.at("fastrtps_port90000001")));
  ::close(fd);
  EXPECT_EQ(RemoveZombieShmFiles(dir.temp.path()), 3);
}

TEST(ZombieShm, AnOrphanPortOrMutexGoesOnlyOnceItIsOld) {
  ShmDir dir;
  Touch(dir.at("fastrtps_port90000002"));            // re-created by a writer, no owner
  Touch(dir.at("sem.fastrtps_port90000003_mutex"));  // its port removed, or being created
  EXPECT_EQ(RemoveZombieShmFiles(dir.temp.path(), seconds(60)), 0);
  Age(dir.at("fastrtps_port90000002"));
  Age(dir.at("sem.fastrtps_port90000003_mutex"));
  EXPECT_EQ(RemoveZombieShmFiles(dir.temp.path(), seconds(60)), 2);
}

TEST(ZombieShm, OtherFilesAreNotTouched) {
  ShmDir dir;
  Touch(dir.at("someone_else"));
  Touch(dir.at("fastrtps_port12_el_backup"));
  Age(dir.at("someone_else"));
  EXPECT_EQ(RemoveZombieShmFiles(dir.temp.path(), seconds(0)), 0);
  EXPECT_TRUE(fs::exists(dir.at("someone_else")));
}

}  // namespace
}  // namespace lamas::dds
