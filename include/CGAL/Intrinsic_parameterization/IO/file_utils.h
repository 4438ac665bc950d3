// Copyright (c) 2026 Intrinsic_parameterization contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Small file helpers shared by the writers of IO/: joining a directory and a
// file name, a text buffer for numbers (in memory or streamed to a file),
// and writing a whole text file, with an error message instead of an
// exception or a silent failure. Every file is written under a temporary
// name in its own folder (`temporary_path()`) and renamed to its name only
// once complete (`commit_temporary()`; a rename within one file system is
// atomic on POSIX), so that a killed or failed run never leaves a file that
// looks finished but is not; `remove_outputs()` clears what an earlier run
// left.

#ifndef CGAL_INTRINSIC_PARAMETERIZATION_IO_FILE_UTILS_H
#define CGAL_INTRINSIC_PARAMETERIZATION_IO_FILE_UTILS_H

#include <charconv>
#include <cstddef>
#include <filesystem>
#include <fstream>
#include <ios>
#include <string>
#include <system_error>
#include <type_traits>
#include <vector>

namespace CGAL {
namespace Intrinsic_parameterization {
namespace IO {
namespace internal {

inline std::string join_path(const std::string& dir, const std::string& name) {
  if (dir.empty()) return name;
  if (dir.back() == '/') return dir + name;
  return dir + "/" + name;
}

// The name `path` is written under until it is complete: same folder (so
// the rename stays within one file system), ".tmp" appended.
inline std::string temporary_path(const std::string& path) {
  return path + ".tmp";
}

// Renames the complete temporary file of `path` to `path` (replacing it);
// false with a message (and the temporary removed) if it cannot.
inline bool commit_temporary(const std::string& path, std::string& error) {
  std::error_code ec;
  std::filesystem::rename(temporary_path(path), path, ec);
  if (!ec) return true;
  error = "cannot rename '" + temporary_path(path) + "' to '" + path + "': " + ec.message();
  std::filesystem::remove(temporary_path(path), ec);
  return false;
}

// Removes the temporary file of `path` (a write that failed or was abandoned).
inline void discard_temporary(const std::string& path) {
  std::error_code ec;
  std::filesystem::remove(temporary_path(path), ec);
}

// Text of a file being written, with `<<` for strings, characters and
// numbers: a double is written in the shortest form that reads back to the
// same double (std::to_chars; at most 17 significant digits), an integer
// exactly, both independently of the locale, and faster than an
// ostringstream with setprecision(17).
// Kept in memory (`str()`), or, constructed with a path, streamed to that
// file in pieces of about 1 MB (`finish()` writes the rest): a file of
// several MB is then never held whole, whose growing string costs a first
// touch of every page, twice over with the copies (measurements:
// benchmark/README.md, section "IO: reading and writing").
class Text_buffer {
 public:
  Text_buffer() = default;
  /// Streams to the temporary name of `path`; `finish()` renames it.
  explicit Text_buffer(const std::string& path)
      : m_path(path), m_file(temporary_path(path), std::ios::binary | std::ios::trunc),
        m_streaming(true) {
    m_text.reserve(piece + 64);
  }
  Text_buffer(const Text_buffer&) = delete;
  Text_buffer& operator=(const Text_buffer&) = delete;
  /// A file never finished is removed (only its temporary name existed).
  ~Text_buffer() {
    if (m_streaming && !m_finished) {
      m_file.close();
      discard_temporary(m_path);
    }
  }
  /// Whether the file could be opened (a buffer in memory: always).
  bool is_open() const { return !m_streaming || m_file.is_open(); }
  /// The message for a file that could not be opened.
  std::string open_error() const {
    return "cannot open '" + m_path + "' for writing (does the directory exist?)";
  }
  /// Writes what is left, closes the file and gives it its name; false with
  /// a message (and nothing left under either name) when the file could not
  /// be opened, written or renamed.
  bool finish(std::string& error) {
    if (!m_streaming) return true;
    m_finished = true;
    if (!m_file.is_open()) {
      error = open_error();
      return false;
    }
    write_out();
    m_file.close();
    if (!m_file) {
      error = "error while writing '" + m_path + "'";
      discard_temporary(m_path);
      return false;
    }
    return commit_temporary(m_path, error);
  }

  Text_buffer& operator<<(const std::string& s) {
    m_text += s;
    return written();
  }
  Text_buffer& operator<<(const char* s) {
    m_text += s;
    return written();
  }
  Text_buffer& operator<<(char c) {
    m_text += c;
    return written();
  }
  Text_buffer& operator<<(double x) { return append(x); }
  template <class Int, class = std::enable_if_t<std::is_integral<Int>::value>>
  Text_buffer& operator<<(Int x) {
    return append(x);
  }
  const std::string& str() const { return m_text; }

 private:
  static constexpr std::size_t piece = std::size_t(1) << 20;
  template <class T>
  Text_buffer& append(T x) {
    char buffer[32]; // (a double needs at most 24)
    const std::to_chars_result r = std::to_chars(buffer, buffer + sizeof(buffer), x);
    m_text.append(buffer, r.ptr);
    return written();
  }
  Text_buffer& written() {
    if (m_streaming && m_text.size() >= piece) write_out();
    return *this;
  }
  void write_out() {
    if (m_file.is_open()) m_file.write(m_text.data(), std::streamsize(m_text.size()));
    m_text.clear();
  }
  std::string m_text;
  std::string m_path;
  std::ofstream m_file;
  bool m_streaming = false;
  bool m_finished = false;
};

// Writes `content` to `path`; false with a message if it cannot.
inline bool write_text_file(const std::string& path, const std::string& content,
                            std::string& error) {
  Text_buffer file(path);
  file << content;
  return file.finish(error);
}

} // namespace internal

/// The files the writers of IO/ put in an output folder
/// (`write_parameterization()`, `write_atlas()`, the stats.json of the
/// tool), with the checker texture's default name.
inline std::vector<std::string> output_file_names() {
  return {"uv.obj",     "uv.mtl",    "checker.png", "intrinsic.obj", "intrinsic_lengths.txt",
          "layout.svg", "stats.json"};
}

/// Removes from `dir` the outputs of an earlier run (`output_file_names()`
/// and their temporary names), so that a run that fails or is killed leaves
/// no file of another run beside its own. Returns false, naming the file,
/// if one exists and cannot be removed.
inline bool remove_outputs(const std::string& dir, std::string& error) {
  for (const std::string& name : output_file_names()) {
    const std::string path = internal::join_path(dir, name);
    for (const std::string& p : {path, internal::temporary_path(path)}) {
      std::error_code ec;
      std::filesystem::remove(p, ec);
      if (ec) {
        error = "cannot remove '" + p + "' left by an earlier run: " + ec.message();
        return false;
      }
    }
  }
  return true;
}

} // namespace IO
} // namespace Intrinsic_parameterization
} // namespace CGAL

#endif // CGAL_INTRINSIC_PARAMETERIZATION_IO_FILE_UTILS_H
