// The checks of the libFuzzer target fuzz_pipeline on one input, for the whole pipeline on small
// inputs: the bytes choose an energy, the alternation and optimizer options (iteration caps keep
// one input well under a second) and a grid disk of up to 6 x 6 vertices whose positions, heights
// and diagonals they perturb, from mild noise to near-coincident points (which stress the exact
// predicates). The mesh goes through validation, then parameterize() with flips and
// Normal_coordinates attached, then make_common_subdivision(). Checked: no crash or hang, the
// normal coordinates stay consistent, and a successful run returns finite
// UVs and energies and a valid, finite common subdivision. Two bits of the shape byte instead
// wrap the grid into a cylinder (two boundary loops) or a torus (closed, genus 1), which go
// through parameterize_atlas(): the cut to charts, each chart's alternation and the packing;
// checked: a successful atlas has finite chart UVs and energies, and its packed UVs lie in [0,1]².
#ifndef CGAL_INTRINSIC_PARAMETERIZATION_FUZZ_PIPELINE_H
#define CGAL_INTRINSIC_PARAMETERIZATION_FUZZ_PIPELINE_H

#include "fuzz_support.h"

#include <CGAL/Intrinsic_parameterization/Atlas.h>
#include <CGAL/Intrinsic_parameterization/Common_subdivision.h>
#include <CGAL/Intrinsic_parameterization/Intrinsic_triangulation.h>
#include <CGAL/Intrinsic_parameterization/Normal_coordinates.h>
#include <CGAL/Intrinsic_parameterization/energies/ARAP_energy.h>
#include <CGAL/Intrinsic_parameterization/energies/Conformal_energy.h>
#include <CGAL/Intrinsic_parameterization/energies/Harmonic_energy.h>
#include <CGAL/Intrinsic_parameterization/energies/Symmetric_Dirichlet_energy.h>
#include <CGAL/Intrinsic_parameterization/parameterize.h>
#include <CGAL/Intrinsic_parameterization/validate_mesh.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/helpers.h>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace ip_fuzz {

namespace IP = CGAL::Intrinsic_parameterization;
typedef CGAL::Surface_mesh<CGAL::Epick::Point_3> Fuzz_mesh;

namespace internal {

inline bool finite(double x) {
  return std::isfinite(x);
}

// The surface the grid is made into.
enum class Grid_topology { Disk, Cylinder, Torus };

// A grid of (n+1) x (n+1) vertices with spacing 1, each vertex moved by
// the bytes: in the plane by up to 0.45 (mild mode) or by a random power of
// two down to 2^-52 (near-coincident mode), and in height by up to `relief`.
// Bits 6 and 7 of the shape byte (for n >= 3) wrap the columns around a
// cylinder of circumference n, or the columns and the rows around a torus
// (the grid's last column and row are then its first), with the same
// perturbations applied in the cylinder's or torus's local frame.
inline Fuzz_mesh make_grid(Byte_reader& in, Grid_topology& topology) {
  const std::uint8_t shape = in.byte();
  const int n = 1 + shape % 5;
  const bool tiny = (shape & 0x20) != 0;
  const double relief = ((shape >> 3) & 3) * 0.5;
  const int wrap = n >= 3 ? (shape >> 6) - 1 : 0; // 0 or less: disk, 1: cylinder, 2: torus
  topology = wrap == 1 ? Grid_topology::Cylinder
                       : (wrap == 2 ? Grid_topology::Torus : Grid_topology::Disk);
  const bool wrap_i = wrap >= 1, wrap_j = wrap == 2;
  const double two_pi = 6.283185307179586, r = n / two_pi, R = 2 * r + 1;
  Fuzz_mesh m;
  std::vector<Fuzz_mesh::Vertex_index> v;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) {
      double d[3];
      for (double& c : d) {
        const std::uint8_t b = in.byte();
        if (tiny)
          c = (b & 0x80 ? -1.0 : 1.0) * (b & 0x40 ? std::ldexp(1.0, -int(b & 0x3f) % 53) : 0.0);
        else
          c = static_cast<std::int8_t>(b) / 128.0;
      }
      if ((wrap_i && i == n) || (wrap_j && j == n)) { // the same vertex as column / row 0
        v.push_back(v[(wrap_j && j == n ? 0 : j) * (n + 1) + (wrap_i && i == n ? 0 : i)]);
        continue;
      }
      const double x = i + 0.45 * d[0], y = j + 0.45 * d[1], h = relief * d[2];
      const double a = two_pi * x / n, b = two_pi * y / n;
      CGAL::Epick::Point_3 p(x, y, h);
      if (topology == Grid_topology::Cylinder)
        p = CGAL::Epick::Point_3((r + h) * std::cos(a), (r + h) * std::sin(a), y);
      else if (topology == Grid_topology::Torus)
        p = CGAL::Epick::Point_3((R + (r + h) * std::cos(b)) * std::cos(a),
                                 (R + (r + h) * std::cos(b)) * std::sin(a), (r + h) * std::sin(b));
      v.push_back(m.add_vertex(p));
    }
  std::uint8_t diagonals = 0;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const int k = j * n + i;
      if (k % 8 == 0) diagonals = in.byte();
      const Fuzz_mesh::Vertex_index a = v[j * (n + 1) + i], b = v[j * (n + 1) + i + 1],
                                    c = v[(j + 1) * (n + 1) + i + 1], d = v[(j + 1) * (n + 1) + i];
      if (diagonals >> (k % 8) & 1) {
        m.add_face(a, b, c);
        m.add_face(a, c, d);
      } else {
        m.add_face(a, b, d);
        m.add_face(b, c, d);
      }
    }
  return m;
}

inline IP::Parameterization_options make_options(Byte_reader& in) {
  IP::Parameterization_options opt;
  const std::uint8_t a = in.byte(), b = in.byte(), c = in.byte();
  opt.set_flip_order(static_cast<IP::Flip_order>(a % 3));
  opt.set_seed(b);
  if (a & 0x04) opt.set_initial_triangulation(IP::Initial_triangulation::Delaunay);
  if (a & 0x08) opt.set_flip_every(0);
  if (a & 0x10) opt.set_flip_every(1 + b % 4);
  if (a & 0x20) opt.set_warm_flip_every(1 + c % 4);
  if (a & 0x40) opt.set_min_relative_flip_gain(0);
  if (a & 0x80) opt.set_shortcut(IP::Quadratic_shortcut::Off);
  opt.set_max_outer_iterations(1 + c % 8);
  opt.optimizer.max_iterations = 1 + (c >> 3) % 32;
  opt.validation.allow_degenerate_faces = (b & 0x80) != 0;
  return opt;
}

template <class Energy>
std::string run_energy(const Fuzz_mesh& mesh, const IP::Parameterization_options& opt) {
  IP::Intrinsic_triangulation<> tr(mesh);
  if (!tr.is_valid()) return std::string();
  IP::Normal_coordinates<> nc(tr); // before any flip: it follows them
  IP_FUZZ_CHECK(nc.is_valid());
  const IP::Parameterization_result<> res = IP::parameterize(tr, Energy(), IP::UV_map(), opt);
  IP_FUZZ_CHECK(res.code != IP::Error_code::INVALID_OPTION);
  IP_FUZZ_CHECK(nc.is_valid());
  if (!res.ok()) {
    IP_FUZZ_CHECK(!res.message.empty());
    return std::string();
  }
  IP_FUZZ_CHECK(res.uv.size() == tr.number_of_vertices());
  for (const auto& p : res.uv)
    IP_FUZZ_CHECK(finite(p.x()) && finite(p.y()));
  IP_FUZZ_CHECK(finite(res.energy) && finite(res.raw_energy) && finite(res.uv_area));
  for (const auto& r : res.alternation.iterations)
    IP_FUZZ_CHECK(finite(r.energy_after_positions) && finite(r.energy_after_flips));

  const IP::Common_subdivision sub = IP::make_common_subdivision(mesh, tr, nc, res.uv);
  if (!sub.is_valid() && !opt.validation.allow_degenerate_faces)
    return failure(__FILE__, __LINE__, ("common subdivision failed: " + sub.error()).c_str());
  if (!sub.is_valid()) return std::string();
  const IP::Common_subdivision::Mesh& s = sub.mesh();
  IP_FUZZ_CHECK(CGAL::is_valid_polygon_mesh(s) && CGAL::is_triangle_mesh(s));
  for (auto v : vertices(s)) {
    const auto& p = s.point(v);
    IP_FUZZ_CHECK(finite(p.x()) && finite(p.y()) && finite(p.z()));
    const auto& w = get(sub.uv_map(), v);
    IP_FUZZ_CHECK(finite(w.x()) && finite(w.y()));
  }
  return std::string();
}

// A cylinder or a torus through parameterize_atlas().
template <class Energy>
std::string run_atlas(const Fuzz_mesh& mesh, const IP::Parameterization_options& opt) {
  IP::Atlas_options options;
  options.parameterization = opt;
  const IP::Atlas_result<Fuzz_mesh::Point> atlas = IP::parameterize_atlas(mesh, Energy(), options);
  IP_FUZZ_CHECK(atlas.ok || !atlas.message.empty());
  for (const auto& c : atlas.charts) {
    if (!c.packed) {
      IP_FUZZ_CHECK(!c.error.empty());
      continue;
    }
    IP_FUZZ_CHECK(c.result.ok());
    IP_FUZZ_CHECK(finite(c.result.energy) && finite(c.result.raw_energy));
    IP_FUZZ_CHECK(finite(c.scale) && c.scale > 0 && finite(c.offset.x()) && finite(c.offset.y()));
    for (const auto& p : c.result.uv) {
      IP_FUZZ_CHECK(finite(p.x()) && finite(p.y()));
      const Eigen::Vector2d q = c.offset + c.scale * Eigen::Vector2d(p.x(), p.y());
      const double slack = 1e-9;
      IP_FUZZ_CHECK(q.x() >= -slack && q.y() >= -slack && q.x() <= 1 + slack && q.y() <= 1 + slack);
    }
  }
  return std::string();
}

} // namespace internal

inline std::string check_pipeline(const std::uint8_t* data, std::size_t size) {
  Byte_reader in(data, size);
  const std::uint8_t energy = in.byte();
  const IP::Parameterization_options opt = internal::make_options(in);
  internal::Grid_topology topology;
  const Fuzz_mesh mesh = internal::make_grid(in, topology);
  if (topology != internal::Grid_topology::Disk) {
    IP::Validation_options surface = opt.validation;
    surface.require_disk = false;
    if (!IP::validate_disk_triangle_mesh(mesh, surface).ok()) return std::string();
    switch (energy % 4) {
    case 0:
      return internal::run_atlas<IP::Harmonic_energy>(mesh, opt);
    case 1:
      return internal::run_atlas<IP::Conformal_energy>(mesh, opt);
    case 2:
      return internal::run_atlas<IP::Symmetric_Dirichlet_energy>(mesh, opt);
    default:
      return internal::run_atlas<IP::ARAP_energy>(mesh, opt);
    }
  }
  if (!IP::validate_disk_triangle_mesh(mesh, opt.validation).ok()) return std::string();
  switch (energy % 4) {
  case 0:
    return internal::run_energy<IP::Harmonic_energy>(mesh, opt);
  case 1:
    return internal::run_energy<IP::Conformal_energy>(mesh, opt);
  case 2:
    return internal::run_energy<IP::Symmetric_Dirichlet_energy>(mesh, opt);
  default:
    return internal::run_energy<IP::ARAP_energy>(mesh, opt);
  }
}

} // namespace ip_fuzz

#endif
