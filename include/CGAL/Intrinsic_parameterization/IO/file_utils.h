// Copyright (c) 2026 Intrinsic_parameterization contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Small file helpers shared by the writers of IO/: joining a directory and a
// file name, and writing a whole text file with an error message instead of
// an exception or a silent failure.

#ifndef CGAL_INTRINSIC_PARAMETERIZATION_IO_FILE_UTILS_H
#define CGAL_INTRINSIC_PARAMETERIZATION_IO_FILE_UTILS_H

#include <fstream>
#include <ios>
#include <string>

namespace CGAL {
namespace Intrinsic_parameterization {
namespace IO {
namespace internal {

inline std::string join_path(const std::string& dir, const std::string& name) {
  if (dir.empty()) return name;
  if (dir.back() == '/') return dir + name;
  return dir + "/" + name;
}

// Writes `content` to `path`; false with a message if it cannot.
inline bool write_text_file(const std::string& path, const std::string& content,
                            std::string& error) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) {
    error = "cannot open '" + path + "' for writing (does the directory exist?)";
    return false;
  }
  out.write(content.data(), std::streamsize(content.size()));
  out.close();
  if (!out) {
    error = "error while writing '" + path + "'";
    return false;
  }
  return true;
}

} // namespace internal
} // namespace IO
} // namespace Intrinsic_parameterization
} // namespace CGAL

#endif // CGAL_INTRINSIC_PARAMETERIZATION_IO_FILE_UTILS_H
