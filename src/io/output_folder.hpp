// SPDX-License-Identifier: Apache-2.0
// Output folders: which folders a run may write into or replace, and the lock that keeps two
// runs out of one folder.
#pragma once
#include <filesystem>
#include <initializer_list>
#include <string>
#include <string_view>

namespace shatter {

// Why `name` cannot be one file or folder name (empty when it can), as a problem name must be to
// name runs/<problem>: it must not be empty, "." or "..", nor hold '/', '\' or control
// characters, nor exceed 128 bytes.
std::string whyNotFolderName(std::string_view name);

// An exclusive lock on an output folder: FOLDER/shatter.lock, held with flock() while the run
// lives and holding its pid for messages. The kernel drops the lock when its process dies, so the
// lock of a killed run is stale and taken over. The file is removed when the lock is released.
class FolderLock {
 public:
  static constexpr const char* kFileName = "shatter.lock";

  FolderLock() = default;
  // Locks `folder` (which must exist); throws InputError if another live process holds it.
  explicit FolderLock(const std::filesystem::path& folder);
  FolderLock(FolderLock&& other) noexcept;
  FolderLock& operator=(FolderLock&& other) noexcept;
  FolderLock(const FolderLock&) = delete;
  FolderLock& operator=(const FolderLock&) = delete;
  ~FolderLock();

  // The pid a stale lock named when it was taken over, 0 when there was none.
  long stalePid() const { return stalePid_; }

 private:
  void release() noexcept;
  std::string path_;
  int fd_ = -1;
  long stalePid_ = 0;
};

// Readies `out` for a run once its set-up has passed, and locks it. A file is refused; a folder
// that is not empty is refused unless `force` (or `resume`, which continues in it). With `force`
// only a folder holding a previous run (its summary.json or checkpoint/) is emptied, never the
// current folder or one above it. Every refusal is an InputError thrown before anything is
// deleted.
FolderLock prepareOutputFolder(const std::filesystem::path& out, bool force, bool resume);

// `path` with a trailing separator removed ("DIR/" -> "DIR"), "." for an empty path.
std::filesystem::path folderPath(const std::string& path);

// True when `folder` is the current folder or one above it (or when that cannot be told).
bool isCurrentOrAbove(const std::filesystem::path& folder);

// Refuses (InputError) to replace `out` with --force when it is not a folder, is the current
// folder or one above it, or holds none of `markers` (the files a Shatter run leaves).
void checkReplaceable(const std::filesystem::path& out, std::initializer_list<const char*> markers);

}  // namespace shatter
