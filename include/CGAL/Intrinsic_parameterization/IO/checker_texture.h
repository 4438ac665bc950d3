// Copyright (c) 2026 Intrinsic_parameterization contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// A checker texture for judging a parameterization by eye, written as PNG.
// The tile is seamless under GL_REPEAT (the default wrap mode of MeshLab and
// Blender), so raw UVs can be used as texture coordinates: one tile per UV
// unit. Besides the usual two-tone squares it shows orientation: the coloured
// squares are tinted by their position in the tile (blue at u = v = 0, red
// along +u, green along +v, yellow at u = v = 1) and every light square has a
// notch in its (low u, low v) corner, so mirrored or rotated regions stand out.
// PNG output needs libpng: it is compiled in when CGAL_IP_HAVE_PNG is defined
// (and the program links libpng); otherwise writing fails with a message.

#ifndef CGAL_INTRINSIC_PARAMETERIZATION_IO_CHECKER_TEXTURE_H
#define CGAL_INTRINSIC_PARAMETERIZATION_IO_CHECKER_TEXTURE_H

#include <CGAL/Intrinsic_parameterization/IO/file_utils.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#ifdef CGAL_IP_HAVE_PNG
#include <csetjmp>
#include <png.h>
#endif

namespace CGAL {
namespace Intrinsic_parameterization {
namespace IO {

namespace internal {

/// The checker tile, row by row (so that a writer needs one row of memory):
/// 8-bit RGB rows of `3 * size_px` bytes; row 0 is the top of the image,
/// i.e. texture coordinate v = 1 in OBJ's convention (origin at the bottom
/// left). The tints and the per-column positions are tabulated once.
class Checker_texture {
 public:
  Checker_texture(int size_px, int squares)
      : m_size(size_px), m_squares(squares), m_square_px(double(size_px) / squares),
        m_half_line_px(0.5 * std::max(1.0, size_px / 512.0)),
        m_tint(std::size_t(squares) * std::size_t(squares)),
        m_col_square(static_cast<std::size_t>(size_px)),
        m_col_f(static_cast<std::size_t>(size_px)) {
    const double corner[4][3] = {{52, 101, 164}, // (u, v) = (0, 0): blue
                                 {204, 0, 0},    // (1, 0): red
                                 {78, 154, 6},   // (0, 1): green
                                 {220, 170, 0}}; // (1, 1): yellow
    const double tint_den = squares > 1 ? double(squares - 1) : 1.0;
    // the tint of square (i, j), bilinear in its position in the tile
    for (int j = 0; j < squares; ++j)
      for (int i = 0; i < squares; ++i) {
        const double tu = i / tint_den, tv = j / tint_den;
        for (int k = 0; k < 3; ++k)
          m_tint[std::size_t(j) * squares + i][k] = static_cast<unsigned char>(
              std::lround((1 - tu) * (1 - tv) * corner[0][k] + tu * (1 - tv) * corner[1][k] +
                          (1 - tu) * tv * corner[2][k] + tu * tv * corner[3][k]));
      }
    // square index and position in the square of each column (pixel centres)
    for (int col = 0; col < size_px; ++col) {
      const double u = (col + 0.5) / size_px;
      m_col_square[std::size_t(col)] = std::min(squares - 1, int(u * squares));
      m_col_f[std::size_t(col)] = u * squares - m_col_square[std::size_t(col)];
    }
  }
  int size() const { return m_size; }

  /// Writes row `row` (0 at the top) into `out` (`3 * size()` bytes).
  void row(int row, unsigned char* out) const {
    const double notch = 0.3; // notch: fu + fv < notch, in units of the square
    const double v = 1.0 - (row + 0.5) / m_size;
    const int j = std::min(m_squares - 1, int(v * m_squares));
    const double fv = v * m_squares - j;
    const double dist_v = std::min(fv, 1 - fv);
    unsigned char* p = out;
    for (int col = 0; col < m_size; ++col, p += 3) {
      const int i = m_col_square[std::size_t(col)];
      const double fu = m_col_f[std::size_t(col)];
      const bool tinted = ((i + j) % 2) == 0;
      const double dist_line = std::min(std::min(fu, 1 - fu), dist_v) * m_square_px;
      if (dist_line < m_half_line_px + 1e-6) { // pixel centres lie at k + 0.5
        p[0] = p[1] = p[2] = 40;
      } else if (tinted || fu + fv < notch) {
        const std::array<unsigned char, 3>& c = m_tint[std::size_t(j) * m_squares + i];
        p[0] = c[0];
        p[1] = c[1];
        p[2] = c[2];
      } else {
        p[0] = p[1] = p[2] = 242;
      }
    }
  }

 private:
  int m_size, m_squares;
  double m_square_px, m_half_line_px;
  std::vector<std::array<unsigned char, 3>> m_tint;
  std::vector<int> m_col_square;
  std::vector<double> m_col_f;
};

/// The whole tile (`Checker_texture`'s rows, top first), `size_px` rows of
/// `3 * size_px` bytes.
inline std::vector<unsigned char> checker_texture_rgb(int size_px, int squares) {
  const Checker_texture tex(size_px, squares);
  std::vector<unsigned char> rgb(std::size_t(size_px) * std::size_t(size_px) * 3);
  for (int row = 0; row < size_px; ++row)
    tex.row(row, &rgb[std::size_t(row) * size_px * 3]);
  return rgb;
}

#ifdef CGAL_IP_HAVE_PNG
struct Png_error_state {
  std::jmp_buf jump;
  char message[256];
};

inline void png_error_to_state(png_structp png, png_const_charp message) {
  Png_error_state* state = static_cast<Png_error_state*>(png_get_error_ptr(png));
  std::snprintf(state->message, sizeof(state->message), "%s", message ? message : "?");
  std::longjmp(state->jump, 1);
}

inline void png_ignore_warning(png_structp, png_const_charp) {}

// Only trivially destructible objects live in this frame: longjmp is safe.
// The rows are made one at a time into `row_buffer` (3 * size bytes).
inline bool write_png_rgb8(std::FILE* file, const Checker_texture& tex, unsigned char* row_buffer,
                           Png_error_state* state) {
  const int width = tex.size(), height = tex.size();
  png_structp png =
      png_create_write_struct(PNG_LIBPNG_VER_STRING, state, png_error_to_state, png_ignore_warning);
  if (!png) {
    std::snprintf(state->message, sizeof(state->message), "png_create_write_struct failed");
    return false;
  }
  png_infop info = png_create_info_struct(png);
  if (!info) {
    png_destroy_write_struct(&png, nullptr);
    std::snprintf(state->message, sizeof(state->message), "png_create_info_struct failed");
    return false;
  }
  if (setjmp(state->jump)) {
    png_destroy_write_struct(&png, &info);
    return false;
  }
  png_init_io(png, file);
  png_set_IHDR(png, info, png_uint_32(width), png_uint_32(height), 8, PNG_COLOR_TYPE_RGB,
               PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  // The "up" filter alone and zlib level 3: a texture whose rows mostly
  // repeat the row above compresses well with it, several times faster than
  // with libpng's adaptive filters (measurements: benchmark/README.md,
  // section "IO: reading and writing").
  png_set_filter(png, PNG_FILTER_TYPE_BASE, PNG_FILTER_UP);
  png_set_compression_level(png, 3);
  png_write_info(png, info);
  for (int r = 0; r < height; ++r) {
    tex.row(r, row_buffer);
    png_write_row(png, row_buffer);
  }
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  return true;
}
#endif

} // namespace internal

/// `true` when this build can write PNG files (`CGAL_IP_HAVE_PNG` defined and
/// libpng linked); `write_checker_png()` fails otherwise.
inline constexpr bool checker_png_supported() {
#ifdef CGAL_IP_HAVE_PNG
  return true;
#else
  return false;
#endif
}

/// Writes the checker tile described at the top of this header as an RGB PNG
/// of `size_px` × `size_px` pixels with `squares` × `squares` squares.
/// `squares` should be even for the checker to alternate across tile seams.
/// \param path      file to create (overwritten if it exists)
/// \param size_px   image side in pixels, in [8, 16384]
/// \param squares   squares per side, in [1, size_px / 4]
/// \param error     if not null, receives a message on failure
/// \return `false` (with a message) if the arguments are out of range, the
///         file cannot be written, or the build has no libpng.
inline bool write_checker_png(const std::string& path, int size_px = 1024, int squares = 16,
                              std::string* error = nullptr) {
  auto fail = [&](const std::string& message) {
    if (error) *error = "write_checker_png: " + message;
    return false;
  };
  if (size_px < 8 || size_px > 16384)
    return fail("size_px = " + std::to_string(size_px) + " is not in [8, 16384]");
  if (squares < 1 || squares > size_px / 4)
    return fail("squares = " + std::to_string(squares) +
                " is not in [1, size_px / 4 = " + std::to_string(size_px / 4) + "]");
#ifdef CGAL_IP_HAVE_PNG
  const internal::Checker_texture tex(size_px, squares);
  std::vector<unsigned char> row(std::size_t(size_px) * 3);
  // (under its temporary name until complete, see file_utils.h)
  std::FILE* file = std::fopen(internal::temporary_path(path).c_str(), "wb");
  if (!file) return fail("cannot open '" + path + "' for writing: " + std::strerror(errno));
  internal::Png_error_state state;
  state.message[0] = '\0';
  const bool ok = internal::write_png_rgb8(file, tex, row.data(), &state);
  const bool closed = std::fclose(file) == 0;
  if (!ok || !closed) internal::discard_temporary(path);
  if (!ok) return fail("libpng error while writing '" + path + "': " + state.message);
  if (!closed) return fail("error while closing '" + path + "': " + std::strerror(errno));
  std::string message;
  if (!internal::commit_temporary(path, message)) return fail(message);
  return true;
#else
  return fail("built without libpng: cannot write '" + path +
              "' (define CGAL_IP_HAVE_PNG and link libpng, e.g. PNG::PNG)");
#endif
}

} // namespace IO
} // namespace Intrinsic_parameterization
} // namespace CGAL

#endif // CGAL_INTRINSIC_PARAMETERIZATION_IO_CHECKER_TEXTURE_H
