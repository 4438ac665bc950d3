// Copyright (c) 2026 Intrinsic_parameterization contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// An SVG picture of a UV layout: the intrinsic triangles shaded by a per-face
// scalar (typically the distortion) with a viridis-like colormap, the
// intrinsic edges, the images of the input edges, and a legend (colour bar
// with its range, line key, count of faces with a non-finite scalar).
//
// Built to stay usable for 10^5 faces: coordinates are normalised to the
// viewport and written as integers in tenths of a pixel (a viewBox ten times
// the pixel size), relative within a face or polyline; faces are grouped into
// colour bins, one <path> per bin with one "M..z" subpath per face (each bin
// path is also stroked in its own colour, thinly, to hide anti-aliasing seams
// between neighbouring faces); each kind of edge is one <path>, shared
// intrinsic edges drawn once. The colour range is clamped to robust
// percentiles (2nd to 98th by default) so a few extreme faces do not wash
// out the picture; the legend gives both the clamped and the full range.
// Inverted and degenerate UV triangles (exact orientation) are drawn on top
// in a colour of their own and counted in the legend.

#ifndef CGAL_INTRINSIC_PARAMETERIZATION_IO_WRITE_LAYOUT_SVG_H
#define CGAL_INTRINSIC_PARAMETERIZATION_IO_WRITE_LAYOUT_SVG_H

#include <CGAL/Intrinsic_parameterization/IO/file_utils.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Intrinsic_parameterization {
namespace IO {

/// Options of `write_layout_svg()`.
struct Svg_layout_options {
  /// Width of the intrinsic edges in pixels; 0 (default): automatic, 5% of
  /// the median intrinsic edge length on screen, clamped to [0.25, 2.5].
  double stroke_px = 0;
  /// Side of the (square) plot area in pixels; the legend is added on the right.
  int size_px = 2048;
  /// Colour of the intrinsic edges (any SVG colour).
  std::string intrinsic_color = "#d62728";
  /// Colour of the input edges (any SVG colour).
  std::string input_color = "#1f77b4";
  /// Draw the input-edge polylines.
  bool draw_input_edges = true;
  /// Title of the colour bar.
  std::string colormap_label = "distortion";
  /// Width of the input edges in pixels; 0 (default): 3/4 of the intrinsic
  /// edge width.
  double input_stroke_px = 0;
  /// Draw the intrinsic edges.
  bool draw_intrinsic_edges = true;
  /// Percentiles (in [0, 100]) of the finite scalars mapped to the ends of
  /// the colormap; values outside are clamped.
  double lower_percentile = 2.0, upper_percentile = 98.0;
  /// Number of colour bins (one SVG `path` element each), in [1, 1024].
  int color_bins = 64;
  /// Fill of the inverted and degenerate UV triangles (drawn on top).
  std::string inverted_color = "#ff00ff";
};

namespace internal {

// Viridis sampled at 10 evenly spaced points, interpolated linearly in sRGB.
inline std::array<int, 3> svg_colormap(double t) {
  static const int table[10][3] = {{68, 1, 84},    {72, 40, 120},  {62, 73, 137},  {49, 104, 142},
                                   {38, 130, 142}, {31, 158, 137}, {53, 183, 121}, {110, 206, 88},
                                   {181, 222, 43}, {253, 231, 37}};
  t = std::min(1.0, std::max(0.0, t)) * 9.0;
  const int k = std::min(8, int(t));
  const double s = t - k;
  std::array<int, 3> c;
  for (int i = 0; i < 3; ++i)
    c[i] = int(std::lround((1 - s) * table[k][i] + s * table[k + 1][i]));
  return c;
}

inline std::string svg_hex_color(const std::array<int, 3>& c) {
  char buffer[8];
  std::snprintf(buffer, sizeof(buffer), "#%02x%02x%02x", c[0], c[1], c[2]);
  return buffer;
}

inline std::string xml_escape(const std::string& s) {
  std::string r;
  r.reserve(s.size());
  for (char ch : s) {
    switch (ch) {
    case '&':
      r += "&amp;";
      break;
    case '<':
      r += "&lt;";
      break;
    case '>':
      r += "&gt;";
      break;
    case '"':
      r += "&quot;";
      break;
    case '\'':
      r += "&apos;";
      break;
    default:
      r += ch;
    }
  }
  return r;
}

// Compact number for the legend: 4 significant digits.
inline std::string svg_label_number(double x) {
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%.4g", x);
  return buffer;
}

// Appends an integer; a blank first when `separate` and the number does not
// start with '-' (which separates by itself in SVG path data).
inline void svg_append_int(Text_buffer& out, long long x, bool separate) {
  if (separate && x >= 0) out << ' ';
  out << x;
}

// A length in file units, at most two decimals, no exponent, no trailing zeros.
inline std::string svg_units(double units) {
  char buffer[48];
  std::snprintf(buffer, sizeof(buffer), "%.2f", units);
  std::string s = buffer;
  if (s.find('.') != std::string::npos) {
    while (s.back() == '0')
      s.pop_back();
    if (s.back() == '.') s.pop_back();
  }
  if (s == "-0") s = "0";
  return s;
}

} // namespace internal

/// Writes an SVG picture of the layout `uvs` / `faces` to `path`.
///
/// \param uvs                  vertex positions in the plane (v is drawn upwards)
/// \param faces                intrinsic faces, 0-based indices into `uvs`
/// \param face_scalar          one value per face (e.g. distortion) shading the
///                             faces, or empty (faces drawn in light grey);
///                             non-finite values are drawn in mid grey and
///                             counted in the legend
/// \param input_edge_polylines the images of the input edges in UV, drawn if
///                             `options.draw_input_edges`
/// \param error                receives a message on failure
/// \param options              see `Svg_layout_options`
/// \return `false` with a message if a UV or polyline point is not finite
///         (naming it), a face index is out of range, `face_scalar` has the
///         wrong size, an option is out of range, or the file cannot be written.
inline bool
write_layout_svg(const std::string& path, const std::vector<std::array<double, 2>>& uvs,
                 const std::vector<std::array<std::size_t, 3>>& faces,
                 const std::vector<double>& face_scalar,
                 const std::vector<std::vector<std::array<double, 2>>>& input_edge_polylines,
                 std::string& error, const Svg_layout_options& options = Svg_layout_options()) {
  error.clear();
  auto fail = [&](const std::string& message) {
    error = "write_layout_svg: " + message;
    return false;
  };
  // ---- validation
  if (options.size_px < 16 || options.size_px > 65536)
    return fail("size_px = " + std::to_string(options.size_px) + " is not in [16, 65536]");
  if (!(options.stroke_px >= 0) || !std::isfinite(options.stroke_px) ||
      !(options.input_stroke_px >= 0) || !std::isfinite(options.input_stroke_px))
    return fail("stroke widths must be finite and non-negative (0: automatic)");
  if (!(options.lower_percentile >= 0 && options.lower_percentile <= options.upper_percentile &&
        options.upper_percentile <= 100))
    return fail("percentiles must satisfy 0 <= lower <= upper <= 100");
  if (options.color_bins < 1 || options.color_bins > 1024)
    return fail("color_bins = " + std::to_string(options.color_bins) + " is not in [1, 1024]");
  for (std::size_t v = 0; v < uvs.size(); ++v)
    if (!std::isfinite(uvs[v][0]) || !std::isfinite(uvs[v][1]))
      return fail("vertex " + std::to_string(v) + " has a non-finite UV");
  for (std::size_t f = 0; f < faces.size(); ++f)
    for (int c = 0; c < 3; ++c)
      if (faces[f][c] >= uvs.size())
        return fail("face " + std::to_string(f) + " references vertex " +
                    std::to_string(faces[f][c]) + " but there are " + std::to_string(uvs.size()) +
                    " UVs");
  if (!face_scalar.empty() && face_scalar.size() != faces.size())
    return fail(std::to_string(face_scalar.size()) + " face scalars for " +
                std::to_string(faces.size()) + " faces");
  const bool draw_input = options.draw_input_edges && !input_edge_polylines.empty();
  if (draw_input)
    for (std::size_t k = 0; k < input_edge_polylines.size(); ++k)
      for (std::size_t i = 0; i < input_edge_polylines[k].size(); ++i)
        if (!std::isfinite(input_edge_polylines[k][i][0]) ||
            !std::isfinite(input_edge_polylines[k][i][1]))
          return fail("point " + std::to_string(i) + " of input-edge polyline " +
                      std::to_string(k) + " is not finite");

  // ---- viewport: plot square [0, S]^2 in pixels, 10 file units per pixel
  const double S = options.size_px;
  const double U = 10.0;
  const double font = std::max(10.0, S / 64.0);
  const double legend_w = 16.0 * font;
  const double W = S + legend_w, H = S;
  double lo[2] = {0, 0}, hi[2] = {1, 1};
  bool any = false;
  auto extend = [&](const std::array<double, 2>& p) {
    if (!any) {
      lo[0] = hi[0] = p[0];
      lo[1] = hi[1] = p[1];
      any = true;
      return;
    }
    for (int c = 0; c < 2; ++c) {
      lo[c] = std::min(lo[c], p[c]);
      hi[c] = std::max(hi[c], p[c]);
    }
  };
  for (const auto& p : uvs)
    extend(p);
  if (draw_input)
    for (const auto& line : input_edge_polylines)
      for (const auto& p : line)
        extend(p);
  const double margin = 0.02 * S, avail = S - 2 * margin;
  double extent = std::max(hi[0] - lo[0], hi[1] - lo[1]);
  if (!(extent > 0)) extent = 1;
  const double scale = avail / extent;
  const double ox = margin + 0.5 * (avail - (hi[0] - lo[0]) * scale);
  const double oy = margin + 0.5 * (avail - (hi[1] - lo[1]) * scale);
  auto to_units = [&](const std::array<double, 2>& p) {
    const double x = ox + (p[0] - lo[0]) * scale;
    const double y = S - (oy + (p[1] - lo[1]) * scale);
    return std::array<long long, 2>{{std::llround(x * U), std::llround(y * U)}};
  };
  std::vector<std::array<long long, 2>> q(uvs.size());
  for (std::size_t v = 0; v < uvs.size(); ++v)
    q[v] = to_units(uvs[v]);

  // ---- stroke widths (pixels)
  double stroke_px = options.stroke_px;
  if (stroke_px == 0) {
    std::vector<double> sample; // edge lengths in pixels of at most ~2000 faces
    const std::size_t step = std::max<std::size_t>(1, faces.size() / 2000);
    for (std::size_t f = 0; f < faces.size(); f += step)
      for (int c = 0; c < 3; ++c) {
        const auto &a = uvs[faces[f][c]], &b = uvs[faces[f][(c + 1) % 3]];
        sample.push_back(std::hypot(a[0] - b[0], a[1] - b[1]) * scale);
      }
    double median = 0;
    if (!sample.empty()) {
      std::nth_element(sample.begin(), sample.begin() + long(sample.size() / 2), sample.end());
      median = sample[sample.size() / 2];
    }
    stroke_px = std::min(2.5, std::max(0.25, 0.05 * median));
  }
  const double input_stroke_px =
      options.input_stroke_px == 0 ? 0.75 * stroke_px : options.input_stroke_px;

  // ---- scalar range and bins; bin `nb` is "non-finite", bin 0 is used for
  // all faces when there is no scalar
  const int nb = options.color_bins;
  const bool shaded = !face_scalar.empty();
  std::vector<double> finite;
  std::size_t non_finite = 0;
  double s_lo = 0, s_hi = 0, s_min = 0, s_max = 0;
  if (shaded) {
    finite.reserve(face_scalar.size());
    for (double s : face_scalar)
      if (std::isfinite(s))
        finite.push_back(s);
      else
        ++non_finite;
    if (!finite.empty()) {
      const auto mm = std::minmax_element(finite.begin(), finite.end());
      s_min = *mm.first;
      s_max = *mm.second;
      const std::size_t n = finite.size();
      auto rank = [&](double p) {
        return std::min(n - 1, std::size_t(std::floor(p / 100.0 * double(n - 1) + 0.5)));
      };
      const std::size_t r_lo = rank(options.lower_percentile);
      const std::size_t r_hi = rank(options.upper_percentile);
      std::nth_element(finite.begin(), finite.begin() + r_lo, finite.end());
      s_lo = finite[r_lo];
      std::nth_element(finite.begin(), finite.begin() + r_hi, finite.end());
      s_hi = finite[r_hi];
    }
  }
  // inverted / degenerate faces: bin nb + 1, drawn last
  std::vector<char> inverted(faces.size(), 0);
  std::size_t inverted_count = 0;
  for (std::size_t f = 0; f < faces.size(); ++f) {
    typedef CGAL::Epick::Point_2 P;
    const auto &a = uvs[faces[f][0]], &b = uvs[faces[f][1]], &c = uvs[faces[f][2]];
    if (CGAL::orientation(P(a[0], a[1]), P(b[0], b[1]), P(c[0], c[1])) != CGAL::POSITIVE) {
      inverted[f] = 1;
      ++inverted_count;
    }
  }
  auto bin_of = [&](std::size_t f) -> int {
    if (inverted[f]) return nb + 1;
    if (!shaded) return 0;
    const double s = face_scalar[f];
    if (!std::isfinite(s)) return nb;
    if (!(s_hi > s_lo)) return nb / 2;
    const double t = (s - s_lo) / (s_hi - s_lo);
    if (!(t > 0)) return 0;
    return std::min(nb - 1, int(t * nb));
  };
  // counting sort of the faces by bin
  std::vector<std::size_t> bin_start(std::size_t(nb) + 3, 0);
  for (std::size_t f = 0; f < faces.size(); ++f)
    ++bin_start[std::size_t(bin_of(f)) + 1];
  for (std::size_t b = 1; b < bin_start.size(); ++b)
    bin_start[b] += bin_start[b - 1];
  std::vector<std::size_t> order(faces.size());
  {
    std::vector<std::size_t> next(bin_start.begin(), bin_start.end() - 1);
    for (std::size_t f = 0; f < faces.size(); ++f)
      order[next[std::size_t(bin_of(f))]++] = f;
  }
  auto bin_color = [&](int b) -> std::string {
    if (b == nb + 1) return internal::xml_escape(options.inverted_color);
    if (!shaded) return "#e6e6e6";
    if (b == nb) return "#9a9a9a";
    return internal::svg_hex_color(internal::svg_colormap((b + 0.5) / nb));
  };

  // ---- output
  internal::Text_buffer out(path);
  if (!out.is_open()) return fail(out.open_error());
  auto num = [&](double px) { return internal::svg_units(px * U); }; // px -> file units
  out << "<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\" width=\"" +
             std::to_string(long(std::lround(W))) + "\" height=\"" +
             std::to_string(long(std::lround(H))) + "\" viewBox=\"0 0 " + num(W) + " " + num(H) +
             "\">\n";
  out << "<!-- Intrinsic_parameterization UV layout: " + std::to_string(uvs.size()) +
             " vertices, " + std::to_string(faces.size()) +
             " intrinsic faces; coordinates in tenths of a pixel -->\n";
  out << "<rect x=\"0\" y=\"0\" width=\"" + num(W) + "\" height=\"" + num(H) +
             "\" fill=\"#ffffff\"/>\n";
  const std::string seam = num(0.5);
  out << "<g id=\"faces\" stroke-linejoin=\"round\" stroke-width=\"" + seam + "\">\n";
  for (int b = 0; b <= nb + 1; ++b) {
    const std::size_t begin = bin_start[std::size_t(b)], end = bin_start[std::size_t(b) + 1];
    if (begin == end) continue;
    const std::string color = bin_color(b);
    out << "<path fill=\"" + color + "\" stroke=\"" + color + "\" d=\"";
    for (std::size_t k = begin; k < end; ++k) {
      const auto& t = faces[order[k]];
      const auto &a = q[t[0]], &p1 = q[t[1]], &p2 = q[t[2]];
      out << 'M';
      internal::svg_append_int(out, a[0], false);
      internal::svg_append_int(out, a[1], true);
      out << 'l';
      internal::svg_append_int(out, p1[0] - a[0], false);
      internal::svg_append_int(out, p1[1] - a[1], true);
      internal::svg_append_int(out, p2[0] - p1[0], true);
      internal::svg_append_int(out, p2[1] - p1[1], true);
      out << 'z';
    }
    out << "\"/>\n";
  }
  out << "</g>\n";

  std::size_t input_count = 0;
  if (draw_input) {
    out << "<path id=\"input_edges\" fill=\"none\" stroke=\"" +
               internal::xml_escape(options.input_color) + "\" stroke-width=\"" +
               num(input_stroke_px) + "\" stroke-linecap=\"round\" stroke-linejoin=\"round\" d=\"";
    for (const auto& line : input_edge_polylines) {
      if (line.size() < 2) continue;
      ++input_count;
      std::array<long long, 2> prev = to_units(line[0]);
      out << 'M';
      internal::svg_append_int(out, prev[0], false);
      internal::svg_append_int(out, prev[1], true);
      bool any_segment = false;
      for (std::size_t i = 1; i < line.size(); ++i) {
        const std::array<long long, 2> cur = to_units(line[i]);
        if (cur == prev) continue;
        if (!any_segment) out << 'l';
        internal::svg_append_int(out, cur[0] - prev[0], any_segment);
        internal::svg_append_int(out, cur[1] - prev[1], true);
        prev = cur;
        any_segment = true;
      }
      if (!any_segment) out << "l0 0";
    }
    out << "\"/>\n";
  }

  std::size_t edge_count = 0;
  if (options.draw_intrinsic_edges && !faces.empty()) {
    std::vector<std::pair<std::size_t, std::size_t>> edges;
    edges.reserve(3 * faces.size());
    for (const auto& t : faces)
      for (int c = 0; c < 3; ++c) {
        const std::size_t i = t[c], j = t[(c + 1) % 3];
        edges.emplace_back(std::min(i, j), std::max(i, j));
      }
    std::sort(edges.begin(), edges.end());
    edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
    edge_count = edges.size();
    out << "<path id=\"intrinsic_edges\" fill=\"none\" stroke=\"" +
               internal::xml_escape(options.intrinsic_color) + "\" stroke-width=\"" +
               num(stroke_px) + "\" stroke-linecap=\"round\" d=\"";
    for (const auto& e : edges) {
      const auto &a = q[e.first], &b = q[e.second];
      out << 'M';
      internal::svg_append_int(out, a[0], false);
      internal::svg_append_int(out, a[1], true);
      out << 'l';
      internal::svg_append_int(out, b[0] - a[0], false);
      internal::svg_append_int(out, b[1] - a[1], true);
    }
    out << "\"/>\n";
  }

  // ---- legend
  const double lx = S + font; // left of the legend column
  double y = 2.0 * font;
  auto text = [&](double x, double yy, const std::string& s, const char* extra = "") {
    out << "<text x=\"" + num(x) + "\" y=\"" + num(yy) + "\"" + extra + ">" +
               internal::xml_escape(s) + "</text>\n";
  };
  out << "<g id=\"legend\" font-family=\"sans-serif\" font-size=\"" + num(font) +
             "\" fill=\"#000000\">\n";
  out << "<line x1=\"" + num(S) + "\" y1=\"0\" x2=\"" + num(S) + "\" y2=\"" + num(H) +
             "\" stroke=\"#bbbbbb\" stroke-width=\"" + num(1) + "\"/>\n";
  text(lx, y, options.colormap_label, " font-weight=\"bold\"");
  y += font;
  const double bar_w = 1.5 * font, bar_h = 0.45 * H;
  const std::string p_lo = internal::svg_label_number(options.lower_percentile);
  const std::string p_hi = internal::svg_label_number(options.upper_percentile);
  if (shaded && !finite.empty()) {
    const double cell = bar_h / nb;
    out << "<g id=\"colorbar\">\n";
    for (int b = 0; b < nb; ++b) // b = 0 at the bottom
      out << "<rect x=\"" + num(lx) + "\" y=\"" + num(y + bar_h - (b + 1) * cell) + "\" width=\"" +
                 num(bar_w) + "\" height=\"" + num(cell * 1.02) + "\" fill=\"" + bin_color(b) +
                 "\"/>\n";
    out << "<rect x=\"" + num(lx) + "\" y=\"" + num(y) + "\" width=\"" + num(bar_w) +
               "\" height=\"" + num(bar_h) + "\" fill=\"none\" stroke=\"#333333\" stroke-width=\"" +
               num(1) + "\"/>\n";
    out << "</g>\n";
    const double tx = lx + bar_w + 0.4 * font;
    if (s_hi > s_lo) {
      text(tx, y + 0.8 * font, internal::svg_label_number(s_hi) + " (p" + p_hi + ")");
      text(tx, y + 0.5 * bar_h + 0.35 * font, internal::svg_label_number(0.5 * (s_lo + s_hi)));
      text(tx, y + bar_h, internal::svg_label_number(s_lo) + " (p" + p_lo + ")");
    } else {
      text(tx, y + 0.5 * bar_h + 0.35 * font, "all " + internal::svg_label_number(s_lo));
    }
    y += bar_h + 1.5 * font;
    text(lx, y, "clamped to p" + p_lo + "-p" + p_hi);
    y += 1.3 * font;
    text(lx, y,
         "full range " + internal::svg_label_number(s_min) + " .. " +
             internal::svg_label_number(s_max));
    y += 1.3 * font;
  } else {
    text(lx, y + font, shaded ? "no finite values" : "no per-face values");
    y += 2.5 * font;
  }
  if (non_finite > 0) {
    out << "<rect x=\"" + num(lx) + "\" y=\"" + num(y - 0.8 * font) + "\" width=\"" + num(font) +
               "\" height=\"" + num(font) + "\" fill=\"" + bin_color(nb) + "\"/>\n";
    text(lx + 1.4 * font, y,
         "non-finite: " + std::to_string(non_finite) + (non_finite == 1 ? " face" : " faces"));
    y += 1.3 * font;
  }
  if (inverted_count > 0) {
    out << "<rect x=\"" + num(lx) + "\" y=\"" + num(y - 0.8 * font) + "\" width=\"" + num(font) +
               "\" height=\"" + num(font) + "\" fill=\"" + bin_color(nb + 1) + "\"/>\n";
    text(lx + 1.4 * font, y,
         "inverted/degenerate: " + std::to_string(inverted_count) +
             (inverted_count == 1 ? " face" : " faces"));
    y += 1.3 * font;
  }
  y += 0.7 * font;
  auto line_key = [&](const std::string& color, double width_px, const std::string& label) {
    out << "<line x1=\"" + num(lx) + "\" y1=\"" + num(y - 0.35 * font) + "\" x2=\"" +
               num(lx + 2 * font) + "\" y2=\"" + num(y - 0.35 * font) + "\" stroke=\"" +
               internal::xml_escape(color) + "\" stroke-width=\"" +
               num(std::max(2.0, 3 * width_px)) + "\"/>\n";
    text(lx + 2.5 * font, y, label);
    y += 1.3 * font;
  };
  if (options.draw_intrinsic_edges)
    line_key(options.intrinsic_color, stroke_px,
             "intrinsic edges (" + std::to_string(edge_count) + ")");
  if (draw_input)
    line_key(options.input_color, input_stroke_px,
             "input edges (" + std::to_string(input_count) + ")");
  text(lx, y, std::to_string(faces.size()) + " faces");
  out << "</g>\n</svg>\n";

  std::string message;
  if (!out.finish(message)) return fail(message);
  return true;
}

} // namespace IO
} // namespace Intrinsic_parameterization
} // namespace CGAL

#endif // CGAL_INTRINSIC_PARAMETERIZATION_IO_WRITE_LAYOUT_SVG_H
