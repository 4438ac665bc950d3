// Copyright (c) 2026 Intrinsic_parameterization contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Any orientable triangle mesh to a texture atlas: the mesh is cut along a
// cut graph (cut_graph.h) or the user's seams into charts, one topological
// disk per connected component; every chart is parameterized by
// parameterize() with the same energy and options (its boundary is the
// seams and the original boundary, so no intrinsic flip crosses a seam); the
// charts are scaled to one texel density (UV area = surface area) and packed
// without overlap into the unit square, with a gutter of a stated number of
// texels at a stated texture size. A chart that fails is reported with its
// index and the others still finish.
//
// Packing: shelf packing of the charts' bounding boxes, tallest first
// ("next-fit decreasing height", Coffman et al. 1980), on a shelf width that
// makes the layout about square. Neither CGAL nor Boost has a rectangle
// packer; charts whose boxes do not overlap cannot overlap.

#ifndef CGAL_INTRINSIC_PARAMETERIZATION_ATLAS_H
#define CGAL_INTRINSIC_PARAMETERIZATION_ATLAS_H

#include <CGAL/Intrinsic_parameterization/cut_graph.h>
#include <CGAL/Intrinsic_parameterization/parameterize.h>
#include <CGAL/Intrinsic_parameterization/validate_mesh.h>

#include <CGAL/Polygon_mesh_processing/border.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/Seam_mesh.h>
#include <CGAL/number_utils.h>

#include <Eigen/Core>

#include <algorithm>
#include <array>
#include <chrono>
#include <iterator>
#include <cmath>
#include <cstddef>
#include <memory>
#include <numeric>
#include <string>
#include <vector>

namespace CGAL {
namespace Intrinsic_parameterization {

/// A chart: a part of the input mesh that is one topological disk, with its
/// own vertices (a vertex on a seam has one copy per side).
template <class Point_3>
struct Chart {
  CGAL::Surface_mesh<Point_3> mesh;
  std::vector<std::size_t> input_vertex; ///< chart vertex index -> input vertex index
  std::vector<std::size_t> input_face;   ///< chart face index -> input face index
  std::size_t component = 0;             ///< the input component it comes from
};

/// Cuts `tm` along the edges with `is_cut[e]` (by edge index) into one chart
/// per connected component: the faces around a vertex are split into fans
/// at cut and boundary edges, and each fan gets its own chart vertex.
template <class Point_3>
std::vector<Chart<Point_3>>
cut_into_charts(const CGAL::Surface_mesh<Point_3>& tm, const std::vector<bool>& is_cut,
                const std::vector<std::size_t>& face_component, std::size_t number_of_components) {
  typedef CGAL::Surface_mesh<Point_3> Mesh;
  typedef typename Mesh::Halfedge_index Halfedge;
  // the corners (halfedges with a face, by their target) that share a chart vertex
  std::vector<std::size_t> fan(tm.number_of_halfedges());
  std::iota(fan.begin(), fan.end(), std::size_t(0));
  auto find = [&](std::size_t h) {
    while (fan[h] != h)
      h = fan[h] = fan[fan[h]];
    return h;
  };
  for (Halfedge h : tm.halfedges()) {
    // h and opposite(next(h)) are consecutive corners at target(h), across edge(next(h))
    if (tm.is_border(h)) continue;
    const Halfedge n = tm.next(h);
    if (tm.is_border(tm.edge(n)) || is_cut[tm.edge(n)]) continue;
    fan[find(h)] = find(tm.opposite(n));
  }
  std::vector<Chart<Point_3>> charts(number_of_components);
  for (std::size_t c = 0; c < number_of_components; ++c)
    charts[c].component = c;
  std::vector<std::size_t> chart_vertex(tm.number_of_halfedges(), std::size_t(-1));
  for (auto f : tm.faces()) {
    Chart<Point_3>& chart = charts[face_component[f]];
    std::array<typename Mesh::Vertex_index, 3> corners;
    int k = 0;
    for (Halfedge h : CGAL::halfedges_around_face(tm.halfedge(f), tm)) {
      const std::size_t root = find(h);
      if (chart_vertex[root] == std::size_t(-1)) {
        chart_vertex[root] = chart.mesh.add_vertex(tm.point(tm.target(h)));
        chart.input_vertex.push_back(tm.target(h));
      }
      corners[k++] = typename Mesh::Vertex_index(typename Mesh::size_type(chart_vertex[root]));
    }
    chart.mesh.add_face(corners[0], corners[1], corners[2]);
    chart.input_face.push_back(f);
  }
  return charts;
}

/// Marks the edge between the vertices `a` and `b` of `tm` (indices) in the
/// seam mask `seams` (by edge index, sized to the edges of `tm`); false with
/// the reason in `error` (an index out of range, or no such edge).
template <class Point_3>
bool add_seam(const CGAL::Surface_mesh<Point_3>& tm, long long a, long long b,
              std::vector<bool>& seams, std::string& error) {
  typedef CGAL::Surface_mesh<Point_3> Mesh;
  const long long n = static_cast<long long>(tm.number_of_vertices());
  if (a < 0 || b < 0 || a >= n || b >= n) {
    error = "vertex index out of range [0, " + std::to_string(n) + ")";
    return false;
  }
  const auto h = tm.halfedge(typename Mesh::Vertex_index(typename Mesh::size_type(a)),
                             typename Mesh::Vertex_index(typename Mesh::size_type(b)));
  if (h == Mesh::null_halfedge()) {
    error = "vertices " + std::to_string(a) + " and " + std::to_string(b) +
            " are not joined by an edge";
    return false;
  }
  seams[tm.edge(h)] = true;
  return true;
}

/// Options of `parameterize_atlas()`.
struct Atlas_options {
  Parameterization_options parameterization; ///< for every chart
  Cut_graph_options cut;
  int texture_size_px = 1024; ///< the texture the gutter is stated for
  double gutter_px = 2;       ///< free texels between charts and around them
  /// Scale the packed layout into [0,1]² (longest side 1, aspect kept);
  /// `false`: the charts keep the optimizer's scale and are only translated.
  bool fit_unit_square = true;
};

/// One chart of an atlas and its parameterization.
template <class Point_3>
struct Atlas_chart {
  Chart<Point_3> chart;
  Parameterization_result<typename CGAL::Kernel_traits<Point_3>::Kernel> result;
  /// Whether the chart is in the atlas (a failed chart is not packed).
  bool packed = false;
  /// The chart's UVs in the atlas: packed_uv = offset + scale * result.uv.
  double scale = 1;
  Eigen::Vector2d offset = Eigen::Vector2d::Zero();
  double surface_area = 0;
  std::string error; ///< why the chart failed (empty on success)
};

/// The result of `parameterize_atlas()`.
template <class Point_3>
struct Atlas_result {
  bool ok = false;     ///< every chart succeeded
  std::string message; ///< the first problem, naming the chart or the component
  std::vector<Component_topology> components;
  std::vector<Atlas_chart<Point_3>> charts;
  std::size_t seam_edges = 0;
  double seam_length = 0;  ///< total length of the seams (each seam edge once)
  double surface_area = 0; ///< of the input mesh
  /// The factor from the optimizers' scale (after the common texel density)
  /// to the atlas: energies are reported in the optimizers' scale.
  double uv_scale = 1;
  double seconds_cut = 0, seconds_parameterize = 0, seconds_pack = 0;
  /// Some chart was stopped (`Error_code::STOPPED`, see
  /// `Parameterization_options::progress` and `time_limit_seconds`, which
  /// apply to the whole atlas): why, else `Stop_reason::None`. The charts
  /// after it stop at their first check, so the atlas is complete but not
  /// converged; `ok` stays true when every chart has a map.
  Stop_reason stop_reason = Stop_reason::None;
  bool stopped_by_request = false;
  std::size_t failed_charts() const {
    std::size_t n = 0;
    for (const auto& c : charts)
      n += !c.packed;
    return n;
  }
};

namespace internal {

// Packs the boxes (width, height) tallest first on shelves of width about
// sqrt(total area), `gap` apart and `gap` from the border; returns each
// box's lower-left corner and the layout's extent.
inline std::vector<Eigen::Vector2d> shelf_pack(const std::vector<Eigen::Vector2d>& box, double gap,
                                               Eigen::Vector2d& extent) {
  std::vector<std::size_t> order(box.size());
  std::iota(order.begin(), order.end(), std::size_t(0));
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return box[a].y() > box[b].y(); });
  double area = 0, widest = 0;
  for (const Eigen::Vector2d& b : box) {
    area += (b.x() + gap) * (b.y() + gap);
    widest = (std::max)(widest, b.x());
  }
  const double width = (std::max)(widest, std::sqrt(area));
  std::vector<Eigen::Vector2d> corner(box.size());
  double x = gap, y = gap, shelf = 0, right = 0;
  for (std::size_t i : order) {
    if (x > gap && x + box[i].x() > gap + width) { // next shelf
      y += shelf + gap;
      x = gap;
      shelf = 0;
    }
    corner[i] = Eigen::Vector2d(x, y);
    x += box[i].x() + gap;
    right = (std::max)(right, x);
    shelf = (std::max)(shelf, box[i].y());
  }
  extent = Eigen::Vector2d(right, y + shelf + gap);
  return corner;
}

} // namespace internal

/// \ingroup PkgIntrinsicParameterizationRef
/// Parameterizes any orientable 2-manifold triangle mesh `tm` (several
/// components, boundary loops and handles allowed; validate it with
/// `validate_disk_triangle_mesh()` and `Validation_options::require_disk`
/// false) for `energy` as a packed texture atlas: `tm` is cut along
/// `seams` (by edge index; interior edges only count) when given, else
/// along `compute_cut_graph()`; each chart must then be a disk (else the
/// atlas is refused, naming the chart and its topology) and is
/// parameterized by `parameterize()`; the charts that succeed are packed.
template <class Point_3, class DistortionEnergy>
Atlas_result<Point_3> parameterize_atlas(const CGAL::Surface_mesh<Point_3>& tm,
                                         const DistortionEnergy& energy,
                                         const Atlas_options& options = Atlas_options(),
                                         const std::vector<bool>* seams = nullptr) {
  const internal::Default_subnormals_guard ieee_subnormals; // (internal/float_environment.h)
  const internal::Thread_scope threads(options.parameterization.optimizer.threads,
                                       options.parameterization.optimizer.blas_threads);
  typedef std::chrono::steady_clock Clock;
  auto seconds_since = [](Clock::time_point t) {
    return std::chrono::duration<double>(Clock::now() - t).count();
  };
  Atlas_result<Point_3> atlas;
  auto t = Clock::now();
  const auto t_start = t;
  Cut_graph cut = compute_cut_graph(tm, options.cut);
  if (seams) {
    if (seams->size() != tm.number_of_edges()) {
      atlas.message = "the seams are given for " + std::to_string(seams->size()) +
                      " edges, the mesh has " + std::to_string(tm.number_of_edges());
      return atlas;
    }
    for (auto e : tm.edges())
      cut.is_cut[e] = (*seams)[e] && !tm.is_border(e);
  }
  atlas.components = cut.components;
  for (auto e : tm.edges())
    if (cut.is_cut[e]) {
      ++atlas.seam_edges;
      const auto h = tm.halfedge(e);
      atlas.seam_length += std::sqrt(
          CGAL::to_double(CGAL::squared_distance(tm.point(tm.source(h)), tm.point(tm.target(h)))));
    }
  std::vector<Chart<Point_3>> charts =
      cut_into_charts(tm, cut.is_cut, cut.face_component, cut.components.size());
  atlas.seconds_cut = seconds_since(t);

  // every chart must be a disk
  Validation_options disk;
  disk.allow_degenerate_faces =
      options.parameterization.effective_validation().allow_degenerate_faces;
  for (std::size_t c = 0; c < charts.size(); ++c) {
    const Validation_result v = validate_disk_triangle_mesh(charts[c].mesh, disk);
    if (!v.ok()) {
      const auto& m = charts[c].mesh;
      Component_topology t;
      std::vector<typename CGAL::Surface_mesh<Point_3>::Halfedge_index> loops;
      CGAL::Polygon_mesh_processing::extract_boundary_cycles(m, std::back_inserter(loops));
      t.boundary_loops = loops.size();
      t.genus =
          (2 -
           (long(m.number_of_vertices()) - long(m.number_of_edges()) + long(m.number_of_faces())) -
           long(t.boundary_loops)) /
          2;
      atlas.message = "chart " + std::to_string(c) + " (component " +
                      std::to_string(charts[c].component) + ", " +
                      std::to_string(m.number_of_faces()) + " faces, " + t.description() +
                      ") is not a disk after cutting: " + v.message;
      return atlas;
    }
  }

  t = Clock::now();
  atlas.charts.resize(charts.size());
  for (std::size_t c = 0; c < charts.size(); ++c) {
    Atlas_chart<Point_3>& ac = atlas.charts[c];
    ac.chart = std::move(charts[c]);
    auto uv = ac.chart.mesh
                  .template add_property_map<typename CGAL::Surface_mesh<Point_3>::Vertex_index,
                                             Eigen::Vector2d>("v:uv", Eigen::Vector2d::Zero())
                  .first; // (an explicit default: -Wmaybe-uninitialized)
    Parameterization_options po = options.parameterization;
    po.validate_input = false; // checked above
    // progress: chart c of n, time since the atlas started; the time limit
    // is the atlas's (what is left of it; once stopped, every later chart
    // stops at its first check and still gives a valid map)
    const Progress_callback& user = options.parameterization.progress;
    const double offset = seconds_since(t_start);
    const std::size_t n = charts.size();
    po.progress = [&user, offset, c, n, &atlas](const Progress& p) {
      Progress q = p;
      q.chart = c;
      q.charts = n;
      q.seconds += offset;
      const bool go_on = !user || user(q);
      return go_on && !atlas.stopped_by_request;
    };
    if (po.time_limit_seconds > 0)
      po.time_limit_seconds = (std::max)(po.time_limit_seconds - offset, 1e-9);
    ac.result = parameterize(ac.chart.mesh, energy, uv, po);
    // the options as given (the wrapper above refers to locals of this call)
    ac.result.options.progress = options.parameterization.progress;
    ac.result.options.time_limit_seconds = options.parameterization.time_limit_seconds;
    if (ac.result.code == Error_code::STOPPED) {
      atlas.stop_reason = ac.result.stop_reason;
      atlas.stopped_by_request = ac.result.stop_reason == Stop_reason::Requested;
    }
    ac.chart.mesh.remove_property_map(uv);
    ac.packed = ac.result.code == Error_code::OK || ac.result.code == Error_code::INVERTED_RESULT ||
                ac.result.code == Error_code::STOPPED;
    if (!ac.packed) {
      ac.error = ac.result.message;
      if (atlas.message.empty())
        atlas.message = "chart " + std::to_string(c) + ": " + error_code_message(ac.result.code) +
                        ": " + ac.result.message;
    }
    ac.surface_area = ac.result.triangulation ? ac.result.triangulation->total_area() : 0;
  }
  atlas.seconds_parameterize = seconds_since(t);
  if (options.parameterization.progress) {
    Progress q;
    q.phase = Progress_phase::Packing;
    q.chart = charts.empty() ? 0 : charts.size() - 1;
    q.charts = charts.size();
    q.seconds = seconds_since(t_start);
    options.parameterization.progress(q); // (packing is not interrupted)
  }

  // one texel density, then the shelves
  t = Clock::now();
  std::vector<std::size_t> packed;
  std::vector<Eigen::Vector2d> box, low;
  for (std::size_t c = 0; c < atlas.charts.size(); ++c) {
    Atlas_chart<Point_3>& ac = atlas.charts[c];
    atlas.surface_area += ac.surface_area;
    if (!ac.packed) continue;
    // (the signed UV area the last position step measured on the final triangulation)
    const double uv_area = ac.result.uv_area;
    ac.scale = uv_area > 0 && ac.surface_area > 0 ? std::sqrt(ac.surface_area / uv_area) : 1.0;
    Eigen::Vector2d lo = ac.result.uv[0], hi = ac.result.uv[0];
    for (const Eigen::Vector2d& p : ac.result.uv) {
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
    packed.push_back(c);
    box.push_back(ac.scale * (hi - lo));
    low.push_back(ac.scale * lo);
  }
  // the gutter is stated in texels of the final layout, whose scale depends
  // on the packing: a few rounds converge (the gap only grows the extent)
  double gap = 0, fit = 1;
  Eigen::Vector2d extent(0, 0);
  std::vector<Eigen::Vector2d> corner;
  const double gutter = options.gutter_px / (std::max)(1, options.texture_size_px);
  for (int round = 0; round < 50 && !packed.empty(); ++round) {
    corner = internal::shelf_pack(box, gap, extent);
    fit = options.fit_unit_square ? 1.0 / (std::max)(extent.x(), extent.y()) : 1.0;
    if (gap * fit >= gutter) break;
    // a little more than needed, so that the fixed point is reached from above
    gap = (std::max)(gap * (1 + 1e-12), gutter / fit * (1 + 1e-12));
  }
  atlas.uv_scale = fit;
  for (std::size_t i = 0; i < packed.size(); ++i) {
    Atlas_chart<Point_3>& ac = atlas.charts[packed[i]];
    ac.offset = fit * (corner[i] - low[i]);
    ac.scale *= fit;
  }
  atlas.seconds_pack = seconds_since(t);
  atlas.ok = atlas.message.empty();
  return atlas;
}

/// \ingroup PkgIntrinsicParameterizationRef
/// The same for a `CGAL::Seam_mesh` over a `Surface_mesh`, CGAL's
/// representation of seams (e.g. read from a selection file as in the
/// examples of `Surface_mesh_parameterization`): its seam edges are the
/// atlas's seams on the underlying mesh `sm.mesh()`, which the result's
/// charts refer to.
template <class Point_3, class SeamEdgeMap, class SeamVertexMap, class DistortionEnergy>
Atlas_result<Point_3> parameterize_atlas(
    const CGAL::Seam_mesh<CGAL::Surface_mesh<Point_3>, SeamEdgeMap, SeamVertexMap>& sm,
    const DistortionEnergy& energy, const Atlas_options& options = Atlas_options()) {
  const CGAL::Surface_mesh<Point_3>& tm = sm.mesh();
  std::vector<bool> seams(tm.number_of_edges(), false);
  for (auto e : tm.edges())
    seams[std::size_t(e)] = sm.has_on_seam(e);
  return parameterize_atlas(tm, energy, options, &seams);
}

/// The packed UV of chart vertex `v` of `chart`.
template <class Point_3>
Eigen::Vector2d packed_uv(const Atlas_chart<Point_3>& chart, std::size_t v) {
  return chart.offset + chart.scale * chart.result.uv[v];
}

} // namespace Intrinsic_parameterization
} // namespace CGAL

#endif // CGAL_INTRINSIC_PARAMETERIZATION_ATLAS_H
