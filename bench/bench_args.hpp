// SPDX-License-Identifier: Apache-2.0
// Command line of the whole-problem benchmarks: up to two positional arguments and
// `--threads N[,M...]` (default 1,2). `--help` prints the usage; anything else that is not
// understood prints it with the reason and exits with 2.
#pragma once
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

namespace shatter::bench {

struct Args {
  std::vector<std::string> positional;
  std::vector<int> threads{1, 2};
};

[[noreturn]] inline void usageError(const char* usage, const std::string& why) {
  std::fprintf(stderr, "%s\nusage: %s\n", why.c_str(), usage);
  std::exit(2);
}

inline Args parseArgs(int argc, char** argv, const char* usage, std::size_t maxPositional) {
  Args a;
  for (int i = 1; i < argc; ++i) {
    const std::string s = argv[i];
    if (s == "-h" || s == "--help") {
      std::printf("usage: %s\n", usage);
      std::exit(0);
    }
    if (s == "--threads") {
      if (i + 1 == argc) usageError(usage, "--threads needs a list such as 1,2");
      a.threads.clear();
      std::string list = argv[++i];
      for (std::size_t p = 0; p <= list.size();) {
        const std::size_t q = std::min(list.find(',', p), list.size());
        const std::string item = list.substr(p, q - p);
        char* end = nullptr;
        const long t = std::strtol(item.c_str(), &end, 10);
        if (item.empty() || *end != '\0' || t < 1 || t > 256)
          usageError(usage, "--threads: '" + item + "' is not a thread count in [1, 256]");
        a.threads.push_back(static_cast<int>(t));
        p = q + 1;
      }
    } else if (s.size() > 1 && s[0] == '-' && !(s[1] >= '0' && s[1] <= '9') && s[1] != '.') {
      usageError(usage, "unknown option '" + s + "'");
    } else {
      a.positional.push_back(s);
    }
  }
  if (a.positional.size() > maxPositional) usageError(usage, "too many arguments");
  return a;
}

// Positional argument k as a number in (lo, hi], or `fallback` when it is absent.
inline double number(const Args& a, std::size_t k, double fallback, double lo, double hi,
                     const char* what, const char* usage) {
  if (k >= a.positional.size()) return fallback;
  const std::string& s = a.positional[k];
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (s.empty() || *end != '\0' || !(v > lo && v <= hi)) {
    char range[64];
    std::snprintf(range, sizeof range, "(%g, %g]", lo, hi);
    usageError(usage, std::string(what) + ": '" + s + "' is not a number in " + range);
  }
  return v;
}

// A thread-count comparison line when both 1 and 2 threads ran.
template <class Results>
void printSpeedUp(const Results& results) {
  const typename Results::value_type *one = nullptr, *two = nullptr;
  for (const auto& r : results) {
    if (r.threads == 1) one = &r;
    if (r.threads == 2) two = &r;
  }
  if (one && two) std::printf("speed-up 2 threads / 1 thread: %.2f\n", two->rate / one->rate);
}

}  // namespace shatter::bench
