// File: atomic_file.hpp
// Crash-safe replacement of a file (design section 4: "write, fsync, rename"):
// the new content goes to `path.tmp.<pid>`, is fsync'ed, optionally the current
// file is renamed to a backup name, the temporary is renamed over `path` and the
// directory is fsync'ed. At every instant a reader (or a process restarted after
// kill -9 or power loss) finds either the old or the new content under `path`,
// or, in the moment between the two renames, no `path` but the backup: never a
// half-written file.
//
// Example:
//   ReplaceFileAtomically("run/store.ckpt", bytes, /*backup=*/"run/store.ckpt.prev");
#pragma once

#include <optional>
#include <string>
#include <string_view>

namespace lamas {

// Throws UsageError naming `path` and the failing system call when the file
// cannot be written (missing directory, no permission, disk full). `backup`
// empty: the current file is simply replaced. `sync` false skips both fsyncs:
// the replacement is still atomic for every process (a kill -9 included), but
// after a power loss or kernel crash `path` may hold the previous content.
void ReplaceFileAtomically(const std::string& path, std::string_view bytes,
                           const std::string& backup, bool sync = true);

// The temporary name ReplaceFileAtomically uses in this process.
std::string TemporaryPathFor(const std::string& path);

// Removes `path.tmp.*` left behind by processes that died mid-write (not this
// process's own). Returns how many it removed.
int RemoveStaleTemporaries(const std::string& path);

// The whole file, or nullopt when it does not exist; throws UsageError when it
// exists but cannot be read.
std::optional<std::string> ReadWholeFile(const std::string& path);

}  // namespace lamas
