// SPDX-License-Identifier: Apache-2.0
// The Gmsh SDK keeps one global model: a GmshLock serialises its users and initialises the SDK
// (quiet) for the lifetime of the lock.
#pragma once
#include <gmsh.h>

#include <mutex>

namespace shatter {

inline std::mutex& gmshMutex() {
  static std::mutex m;
  return m;
}

class GmshLock {
 public:
  GmshLock() : lock_(gmshMutex()) {
    gmsh::initialize();
    gmsh::option::setNumber("General.Terminal", 0);
    gmsh::option::setNumber("General.Verbosity", 1);
  }
  ~GmshLock() { gmsh::finalize(); }
  GmshLock(const GmshLock&) = delete;
  GmshLock& operator=(const GmshLock&) = delete;

 private:
  std::lock_guard<std::mutex> lock_;
};

}  // namespace shatter
