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

#include <algorithm>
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

/// Pixels of the checker tile as 8-bit RGB, row-major, `size_px` rows of
/// `3 * size_px` bytes; row 0 is the top of the image, i.e. texture
/// coordinate v = 1 in OBJ's convention (origin at the bottom left).
inline std::vector<unsigned char> checker_texture_rgb(int size_px, int squares) {
  std::vector<unsigned char> rgb(std::size_t(size_px) * std::size_t(size_px) * 3);
  const double corner[4][3] = {{52, 101, 164}, // (u, v) = (0, 0): blue
                               {204, 0, 0},    // (1, 0): red
                               {78, 154, 6},   // (0, 1): green
                               {220, 170, 0}}; // (1, 1): yellow
  const double square_px = double(size_px) / squares;
  const double half_line_px = 0.5 * std::max(1.0, size_px / 512.0);
  const double notch = 0.3; // notch: fu + fv < notch, in units of the square
  const double tint_den = squares > 1 ? double(squares - 1) : 1.0;
  for (int row = 0; row < size_px; ++row) {
    const double v = 1.0 - (row + 0.5) / size_px;
    const int j = std::min(squares - 1, int(v * squares));
    const double fv = v * squares - j;
    for (int col = 0; col < size_px; ++col) {
      const double u = (col + 0.5) / size_px;
      const int i = std::min(squares - 1, int(u * squares));
      const double fu = u * squares - i;
      const double tu = i / tint_den, tv = j / tint_den;
      double c[3];
      for (int k = 0; k < 3; ++k)
        c[k] = (1 - tu) * (1 - tv) * corner[0][k] + tu * (1 - tv) * corner[1][k] +
               (1 - tu) * tv * corner[2][k] + tu * tv * corner[3][k];
      const bool tinted = ((i + j) % 2) == 0;
      const double dist_line = std::min(std::min(fu, 1 - fu), std::min(fv, 1 - fv)) * square_px;
      unsigned char* p = &rgb[(std::size_t(row) * size_px + col) * 3];
      if (dist_line < half_line_px + 1e-6) { // pixel centres lie at k + 0.5
        p[0] = p[1] = p[2] = 40;
      } else if (tinted || fu + fv < notch) {
        for (int k = 0; k < 3; ++k)
          p[k] = static_cast<unsigned char>(std::lround(c[k]));
      } else {
        p[0] = p[1] = p[2] = 242;
      }
    }
  }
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
inline bool write_png_rgb8(std::FILE* file, int width, int height, unsigned char** rows,
                           Png_error_state* state) {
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
  png_write_info(png, info);
  png_write_image(png, rows);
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
  std::vector<unsigned char> rgb = internal::checker_texture_rgb(size_px, squares);
  std::vector<unsigned char*> rows(static_cast<std::size_t>(size_px));
  for (int r = 0; r < size_px; ++r)
    rows[std::size_t(r)] = &rgb[std::size_t(r) * size_px * 3];
  std::FILE* file = std::fopen(path.c_str(), "wb");
  if (!file) return fail("cannot open '" + path + "' for writing: " + std::strerror(errno));
  internal::Png_error_state state;
  state.message[0] = '\0';
  const bool ok = internal::write_png_rgb8(file, size_px, size_px, rows.data(), &state);
  const bool closed = std::fclose(file) == 0;
  if (!ok) return fail("libpng error while writing '" + path + "': " + state.message);
  if (!closed) return fail("error while closing '" + path + "': " + std::strerror(errno));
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
