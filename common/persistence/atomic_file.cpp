#include "common/persistence/atomic_file.hpp"
#include "common/persistence/file_io.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <utility>

#include "common/core/error.hpp"

namespace lamas {
namespace {

std::string DirectoryOf(const std::string& path) {
  const std::filesystem::path parent = std::filesystem::path(path).parent_path();
  return parent.empty() ? "." : parent.string();
}

// Makes the renames durable: a rename is a change to the directory.
void SyncDirectory(const std::string& path) {
  const std::string dir = DirectoryOf(path);
  Fd fd(::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC));
  if (fd.get() < 0) FailSystem(dir, "open");
  if (::fsync(fd.get()) != 0) FailSystem(dir, "fsync");
}

}  // namespace

std::string TemporaryPathFor(const std::string& path) {
  return path + ".tmp." + std::to_string(::getpid());
}

void ReplaceFileAtomically(const std::string& path, std::string_view bytes,
                           const std::string& backup, bool sync) {
  const std::string tmp = TemporaryPathFor(path);
  try {
    Fd fd(::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644));
    if (fd.get() < 0) FailSystem(tmp, "open");
    WriteAll(fd.get(), bytes, tmp);
    if (sync && ::fsync(fd.get()) != 0) FailSystem(tmp, "fsync");
    if (::close(fd.release()) != 0) FailSystem(tmp, "close");
    // Unsynced: no rename over an existing file, for which ext4 starts writing
    // the renamed file's data back at once (auto_da_alloc), a disk round trip
    // on every step. The moment without `backup` still has `path`.
    if (!sync && !backup.empty() && ::unlink(backup.c_str()) != 0 && errno != ENOENT) {
      FailSystem(backup, "unlink");
    }
    if (!backup.empty() && ::rename(path.c_str(), backup.c_str()) != 0 && errno != ENOENT) {
      FailSystem(path, "rename to backup");
    }
    if (::rename(tmp.c_str(), path.c_str()) != 0) FailSystem(path, "rename");
  } catch (...) {
    ::unlink(tmp.c_str());
    throw;
  }
  if (sync) SyncDirectory(path);
}

int RemoveStaleTemporaries(const std::string& path) {
  const std::filesystem::path target(path);
  const std::string prefix = target.filename().string() + ".tmp.";
  const std::string own = std::filesystem::path(TemporaryPathFor(path)).filename().string();
  std::error_code ec;
  std::filesystem::directory_iterator it(DirectoryOf(path), ec);
  int removed = 0;
  for (; !ec && it != std::filesystem::directory_iterator(); it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (name.rfind(prefix, 0) == 0 && name != own && std::filesystem::remove(it->path(), ec)) {
      ++removed;
    }
  }
  return removed;
}

std::optional<std::string> ReadWholeFile(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) return std::nullopt;
  std::ifstream in(path, std::ios::binary);
  if (!in) throw UsageError("file '" + path + "': cannot be opened");
  std::ostringstream bytes;
  bytes << in.rdbuf();
  if (in.bad()) throw UsageError("file '" + path + "': cannot be read");
  return std::move(bytes).str();
}

}  // namespace lamas
