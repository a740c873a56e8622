// SPDX-License-Identifier: Apache-2.0
#include "io/output_folder.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <string>

#include "core/error.hpp"

namespace shatter {

namespace fs = std::filesystem;

namespace {

// The pid written in an open lock file, 0 when it holds none.
long readPid(int fd) {
  char text[32] = {};
  const ssize_t n = ::pread(fd, text, sizeof text - 1, 0);
  if (n <= 0) return 0;
  char* end = nullptr;
  const long pid = std::strtol(text, &end, 10);
  return end != text && pid > 0 ? pid : 0;
}

// True when `folder` holds nothing but (perhaps) a lock file.
bool emptyBesideLock(const fs::path& folder) {
  for (const auto& entry : fs::directory_iterator(folder))
    if (entry.path().filename() != FolderLock::kFileName) return false;
  return true;
}

}  // namespace

std::string whyNotFolderName(std::string_view name) {
  if (name.empty() || name == "." || name == "..") {
    std::string message = "'";
    message.append(name).append("' is not a file or folder name");
    return message;
  }
  if (name.size() > 128) return "a name of more than 128 characters is refused";
  for (const char c : name) {
    if (c == '/' || c == '\\') {
      std::string message = "a file or folder name cannot hold '";
      message.append(1, c).append("'");
      return message;
    }
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f)
      return "a file or folder name cannot hold control characters";
  }
  return {};
}

fs::path folderPath(const std::string& path) {
  std::string p = path;
  while (p.size() > 1 && p.back() == '/') p.pop_back();
  return p.empty() ? fs::path(".") : fs::path(p);
}

bool isCurrentOrAbove(const fs::path& folder) {
  std::error_code ec;
  const fs::path here = fs::weakly_canonical(fs::current_path(ec), ec);
  if (ec) return true;  // unknown: assume the worst
  const fs::path target = fs::weakly_canonical(folder, ec);
  if (ec) return true;
  // Every component of `target` is the start of the current folder's path.
  const auto [t, h] = std::mismatch(target.begin(), target.end(), here.begin(), here.end());
  return t == target.end();
}

void checkReplaceable(const fs::path& out, std::initializer_list<const char*> markers) {
  std::string name = out.string();
  name.insert(name.begin(), '\'');
  name.push_back('\'');
  if (!fs::is_directory(out))
    throw InputError(name +
                     " is a file, not a folder: --force replaces only the folder of a "
                     "previous run; choose another --out");
  if (isCurrentOrAbove(out))
    throw InputError("--force will not replace " + name +
                     ": it is the current folder or holds it; choose another --out");
  std::string list;
  for (const char* m : markers) {
    if (fs::exists(out / m)) return;
    list += std::string(list.empty() ? "" : " or ") + m;
  }
  throw InputError("--force replaces only the folder of a previous run, and " + name +
                   " holds no " + list + "; choose another --out or remove it yourself");
}

FolderLock::FolderLock(const fs::path& folder) : path_((folder / kFileName).string()) {
  // A few tries: the lock file may be removed by its ending run between open() and flock().
  for (int attempt = 0; attempt < 5; ++attempt) {
    const int fd = ::open(path_.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd < 0)
      throw InputError("cannot create the lock file " + path_ + ": " + std::strerror(errno));
    const long owner = readPid(fd);
    if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
      ::close(fd);
      throw InputError("output folder '" + folder.string() + "' is in use by another shatter run" +
                       (owner > 0 ? " (pid " + std::to_string(owner) + ")" : std::string()) +
                       "; wait for it to end or choose another --out");
    }
    struct stat held = {};
    struct stat named = {};
    if (::fstat(fd, &held) != 0 || ::stat(path_.c_str(), &named) != 0 ||
        held.st_ino != named.st_ino || held.st_dev != named.st_dev) {
      ::close(fd);
      continue;
    }
    stalePid_ = owner;  // a pid left in an unlocked file: its run was killed
    const std::string pid = std::to_string(::getpid()) + '\n';
    if (::ftruncate(fd, 0) != 0 ||
        ::pwrite(fd, pid.data(), pid.size(), 0) != static_cast<ssize_t>(pid.size())) {
      ::close(fd);
      throw InputError("cannot write the lock file " + path_ + ": " + std::strerror(errno));
    }
    fd_ = fd;
    return;
  }
  throw InputError("cannot lock output folder '" + folder.string() + "': its lock file keeps " +
                   "changing");
}

FolderLock::FolderLock(FolderLock&& other) noexcept
    : path_(std::move(other.path_)), fd_(other.fd_), stalePid_(other.stalePid_) {
  other.fd_ = -1;
}

FolderLock& FolderLock::operator=(FolderLock&& other) noexcept {
  if (this != &other) {
    release();
    path_ = std::move(other.path_);
    fd_ = other.fd_;
    stalePid_ = other.stalePid_;
    other.fd_ = -1;
  }
  return *this;
}

FolderLock::~FolderLock() {
  release();
}

void FolderLock::release() noexcept {
  if (fd_ < 0) return;
  ::unlink(path_.c_str());  // before close: no other run can lock a file that is no longer named
  ::close(fd_);
  fd_ = -1;
}

FolderLock prepareOutputFolder(const fs::path& requested, bool force, bool resume) {
  const fs::path out = folderPath(requested.string());
  if (fs::exists(out) && !fs::is_directory(out))
    throw InputError("output folder '" + out.string() + "' is a file; choose another --out");
  const bool occupied = fs::exists(out) && !emptyBesideLock(out);
  if (occupied && !resume) {
    if (!force)
      throw InputError(
          "output folder '" + out.string() +
          "' exists and is not empty; choose another --out or add --force to replace it");
    checkReplaceable(out, {"summary.json", "checkpoint"});
  }
  std::error_code ec;
  fs::create_directories(out, ec);
  if (ec) throw InputError("cannot create output folder '" + out.string() + "': " + ec.message());
  FolderLock lock(out);
  if (occupied && !resume)
    for (const auto& entry : fs::directory_iterator(out))
      if (entry.path().filename() != FolderLock::kFileName) fs::remove_all(entry.path());
  return lock;
}

}  // namespace shatter
