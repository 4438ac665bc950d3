// Helpers shared by the benchmark programs: timing (wall and process CPU),
// robust statistics, and listing the OFF meshes of a directory by size.
#ifndef CGAL_INTRINSIC_PARAMETERIZATION_BENCHMARK_BENCH_COMMON_H
#define CGAL_INTRINSIC_PARAMETERIZATION_BENCHMARK_BENCH_COMMON_H

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "../tools/keep_freed_memory.h"

namespace bench {

typedef std::chrono::steady_clock Clock;

const double NaN = std::numeric_limits<double>::quiet_NaN();

inline double seconds_since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

// The benchmarks keep freed memory (ip_tools::keep_freed_memory()) unless
// given --default-malloc: every run but a mesh's first then finds its memory
// already faulted in, whatever the previous run freed. Without it the share
// of a run spent in page faults depended on what glibc had kept before it:
// one harmonic map of optcuts_bimba_f10000 took 10.4 or 25 ms.
using ip_tools::keep_freed_memory;

// CPU seconds of the process (all threads): robust against the load of a shared machine.
inline double cpu_now() {
  timespec ts;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

// q-quantile by linear interpolation between order statistics (NaNs dropped).
inline double quantile(std::vector<double> v, double q) {
  v.erase(std::remove_if(v.begin(), v.end(), [](double x) { return !std::isfinite(x); }), v.end());
  if (v.empty()) return NaN;
  std::sort(v.begin(), v.end());
  const double pos = q * static_cast<double>(v.size() - 1);
  const std::size_t i = static_cast<std::size_t>(std::floor(pos));
  if (i + 1 >= v.size()) return v.back();
  return v[i] + (pos - static_cast<double>(i)) * (v[i + 1] - v[i]);
}
inline double median(const std::vector<double>& v) {
  return quantile(v, 0.5);
}

// Face count from an OFF header (0 if unreadable), to sort and filter cheaply.
inline std::size_t off_face_count(const std::string& path) {
  std::ifstream in(path);
  std::string tok;
  std::vector<std::size_t> n;
  while (n.size() < 2 && in >> tok) {
    if (tok[0] == '#') {
      std::getline(in, tok);
      continue;
    }
    if (tok == "OFF") continue;
    try {
      n.push_back(static_cast<std::size_t>(std::stoul(tok)));
    } catch (...) {
      return 0;
    }
  }
  return n.size() == 2 ? n[1] : 0;
}

struct Mesh_file {
  std::string path, name;
  std::size_t faces;
};

inline std::vector<Mesh_file> list_meshes(const std::string& where, std::size_t max_faces,
                                          const std::vector<std::string>& filters) {
  std::vector<Mesh_file> files;
  auto consider = [&](const std::filesystem::path& p) {
    Mesh_file f{p.string(), p.stem().string(), off_face_count(p.string())};
    if (max_faces > 0 && f.faces > max_faces) return;
    if (!filters.empty() && std::none_of(filters.begin(), filters.end(), [&](const std::string& s) {
          return f.name.find(s) != std::string::npos;
        }))
      return;
    files.push_back(f);
  };
  if (std::filesystem::is_directory(where)) {
    for (const auto& e : std::filesystem::directory_iterator(where))
      if (e.path().extension() == ".off") consider(e.path());
  } else if (std::filesystem::exists(where)) {
    consider(where);
  }
  std::sort(files.begin(), files.end(), [](const Mesh_file& a, const Mesh_file& b) {
    return a.faces != b.faces ? a.faces < b.faces : a.name < b.name;
  });
  return files;
}

inline std::vector<std::string> split_list(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream ss(s);
  std::string item;
  while (std::getline(ss, item, ','))
    if (!item.empty()) out.push_back(item);
  return out;
}

} // namespace bench

#endif
