#include "common/dds/zombie_shm.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <set>

namespace lamas::dds {
namespace {

namespace fs = std::filesystem;

const std::regex kLockFile("fastrtps_(port[0-9]+|[0-9a-z]{16})_el");
const std::regex kPortFile("fastrtps_port[0-9]+");
const std::regex kPortMutex("sem\\.(fastrtps_port[0-9]+)_mutex");

// True when some process holds the flock on `path` (as Fast DDS's owner does).
bool Locked(const fs::path& path) {
  const int fd = ::open(path.c_str(), O_RDWR | O_CLOEXEC);
  if (fd < 0) return true;  // cannot tell: leave it
  const bool locked = ::flock(fd, LOCK_EX | LOCK_NB) != 0;
  ::close(fd);
  return locked;
}

// Every /dev/shm path some process has mapped.
std::set<std::string> MappedFiles() {
  std::set<std::string> mapped;
  std::error_code error;
  for (const fs::directory_entry& entry : fs::directory_iterator("/proc", error)) {
    std::ifstream maps(entry.path() / "maps");
    std::string line;
    while (std::getline(maps, line)) {
      const auto at = line.find("/dev/shm/");
      if (at != std::string::npos) mapped.insert(fs::path(line.substr(at)).filename().string());
    }
  }
  return mapped;
}

bool OlderThan(const fs::path& path, std::chrono::seconds age) {
  std::error_code error;
  const auto written = fs::last_write_time(path, error);
  return !error && fs::file_time_type::clock::now() - written >= age;
}

}  // namespace

int RemoveZombieShmFiles(const std::string& dir, std::chrono::seconds min_age) {
  std::set<std::string> names;
  std::error_code error;
  for (const fs::directory_entry& entry : fs::directory_iterator(dir, error)) {
    names.insert(entry.path().filename().string());
  }
  int removed = 0;
  const auto remove = [&](const std::string& name) {
    std::error_code ignored;
    removed += fs::remove(fs::path(dir) / name, ignored) ? 1 : 0;
  };
  std::smatch match;
  for (const std::string& name : names) {
    if (!std::regex_match(name, match, kLockFile) || Locked(fs::path(dir) / name)) continue;
    const std::string owner = "fastrtps_" + match[1].str();
    remove(owner);
    remove(name);
    remove("sem." + owner + "_mutex");
  }
  const std::set<std::string> mapped = MappedFiles();
  for (const std::string& name : names) {
    const fs::path path = fs::path(dir) / name;
    if (std::regex_match(name, kPortFile) && !names.count(name + "_el") && !mapped.count(name) &&
        OlderThan(path, min_age)) {
      remove(name);
      remove("sem." + name + "_mutex");
    } else if (std::regex_match(name, match, kPortMutex) && !names.count(match[1].str()) &&
               OlderThan(path, min_age)) {
      remove(name);
    }
  }
  return removed;
}

}  // namespace lamas::dds
