// Copyright (c) 2026 Intrinsic_parameterization contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// stats.json, the machine-readable record of one parameterization: input,
// options as run (automatic values resolved), energies in the reporting
// convention of uv_energy.py, iterations, flips and rejections per outer
// iteration, per-phase seconds, what the position steps reused, what the
// export wrote and, when it was run, the positions-only baseline. The
// command-line tool writes exactly this; what parameterize() cannot know
// (the file read, the time spent reading it) comes in `Run_information`.

#ifndef CGAL_INTRINSIC_PARAMETERIZATION_IO_WRITE_STATS_JSON_H
#define CGAL_INTRINSIC_PARAMETERIZATION_IO_WRITE_STATS_JSON_H

#include <CGAL/Intrinsic_parameterization/IO/file_utils.h>
#include <CGAL/Intrinsic_parameterization/IO/json_writer.h>
#include <CGAL/Intrinsic_parameterization/IO/write_parameterization.h>
#include <CGAL/Intrinsic_parameterization/parameterize.h>

#include <cstddef>
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

namespace CGAL {
namespace Intrinsic_parameterization {
namespace IO {

/// What a program knows about a run beyond its `Parameterization_result`,
/// for `stats_json()`.
struct Run_information {
  std::string tool = "intrinsic_parameterize"; ///< the program that ran
  std::string input_path;                      ///< the mesh file ("" if none)
  std::vector<std::string> notices;            ///< e.g. `Validation_result::notices`
  /// The input mesh as it was parameterized (by default: the result's input
  /// triangulation, else its final one).
  std::size_t vertices = 0, edges = 0, faces = 0;
  double surface_area = 0;
  double seconds_load = 0, seconds_validation = 0, seconds_setup = 0, seconds_export = 0,
         seconds_total = 0;
  /// "ok" or a failure: see `stats_status()`; "running" in the file
  /// written before the run (`running_stats_json()`).
  std::string status = "ok";
  std::string message;
  /// With status "stopped": "time limit", "interrupted" (a signal) or
  /// "requested" (a progress callback); written only then.
  std::string stop_reason;
};

/// The status word of stats.json for `result` and, when it was written,
/// `exported`: "ok", "invalid_input", "invalid_option", "optimizer_failed",
/// "inverted_result", "stopped" (time limit or interruption: the best result
/// so far was written), "baseline_failed" or "export_failed", with its
/// message in `message`.
template <class GT>
std::string stats_status(const Parameterization_result<GT>& result, const Export_report* exported,
                         std::string& message) {
  message.clear();
  switch (result.code) {
  case Error_code::OK:
    break;
  case Error_code::INVALID_INPUT:
    message = result.message;
    return "invalid_input";
  case Error_code::INVALID_OPTION:
    message = result.message;
    return "invalid_option";
  case Error_code::OPTIMIZER_FAILED:
    message = result.message;
    return "optimizer_failed";
  case Error_code::INVERTED_RESULT:
    message = result.message;
    return "inverted_result";
  case Error_code::STOPPED:
    message = result.message;
    if (exported && !exported->ok) {
      message = exported->message;
      return "export_failed";
    }
    return "stopped";
  }
  if (result.options.compare_baseline && (!result.baseline || !result.baseline->ok())) {
    message = result.baseline ? result.baseline->message : "the baseline did not run";
    return "baseline_failed";
  }
  if (exported && !exported->ok) {
    message = exported->message;
    return "export_failed";
  }
  return "ok";
}

namespace internal {

inline const char* flip_order_name(Flip_order o) {
  switch (o) {
  case Flip_order::Queue:
    return "queue";
  case Flip_order::Greedy:
    return "greedy";
  case Flip_order::Random:
    return "random";
  }
  return "unknown";
}

inline const char* initial_triangulation_name(Initial_triangulation t) {
  return t == Initial_triangulation::Delaunay ? "delaunay" : "input";
}

template <class GT>
std::size_t non_Delaunay_edges(const Intrinsic_triangulation<GT>& tr) {
  std::size_t n = 0;
  for (auto e : tr.mesh().edges())
    if (!tr.is_locally_delaunay(e)) ++n;
  return n;
}

// The members every stats.json starts with: tool, status, message and the
// input object, left open for the caller's input members.
inline void write_run_header(Json_writer& j, const Run_information& info, double surface_area) {
  j.member("tool", info.tool);
  j.member("status", info.status);
  j.member("message", info.message);
  if (info.status == "stopped") j.member("stop_reason", info.stop_reason);
  j.key("input").begin_object();
  j.member("path", info.input_path);
  j.member("name", std::filesystem::path(info.input_path).filename().string());
  j.member("vertices", info.vertices);
  j.member("edges", info.edges);
  j.member("faces", info.faces);
  j.member("surface_area", surface_area);
  j.key("notices").begin_array();
  for (const std::string& n : info.notices)
    j.value(n);
  j.end_array();
}

inline void write_rejections(Json_writer& j, const Flip_pass_statistics& s) {
  j.key("rejections").begin_object();
  j.member("not_convex", s.rejected_not_convex);
  j.member("uv_not_convex", s.rejected_uv_not_convex);
  j.member("not_simple", s.rejected_not_simple);
  j.member("degree", s.rejected_degree);
  j.member("degenerate", s.rejected_degenerate);
  j.member("no_decrease", s.rejected_no_decrease);
  j.end_object();
}

template <class GT>
void write_options(Json_writer& j, const Parameterization_result<GT>& res) {
  const Parameterization_options& opt = res.options;
  const Alternation_options& alt = res.alternation_options;
  j.key("options").begin_object();
  j.member("flips", opt.alternation.flips);
  j.member("initial_triangulation", initial_triangulation_name(alt.initial));
  j.member("initial_triangulation_from",
           opt.shortcut == Quadratic_shortcut::Off
               ? "option"
               : (alt.initial == Initial_triangulation::Delaunay ? "automatic (quadratic energy)"
                                                                 : "default"));
  j.member("flip_order", flip_order_name(opt.alternation.flip.order));
  j.member("seed", opt.alternation.flip.seed);
  j.member("tau", opt.alternation.flip.tau);
  j.member("flip_every", alt.flip_every);
  j.member("warm_flip_every", alt.warm_flip_every);
  j.member("first_flip_decrease", alt.first_flip_decrease);
  j.member("max_outer", alt.max_outer);
  j.member("min_flip_gain", alt.min_relative_flip_gain);
  j.member("max_iterations", opt.optimizer.max_iterations);
  j.member("tolerance", opt.optimizer.relative_energy_tolerance);
  j.member("injective", opt.optimizer.injective);
  j.member("allow_degenerate", opt.validation.allow_degenerate_faces);
  j.member("strict", opt.validation.strict);
  j.member("mollify", opt.mollify);
  j.member("mollification_margin", opt.mollification_margin);
  j.end_object();
}

template <class GT>
void write_outer_iterations(Json_writer& j, const Parameterization_result<GT>& res) {
  j.key("outer_iterations").begin_array();
  for (const Outer_iteration_record& r : res.alternation.iterations) {
    j.begin_object();
    j.member("raw_energy_after_positions", r.energy_after_positions);
    j.member("raw_energy_after_flips", r.energy_after_flips);
    j.member("position_iterations", r.position_iterations);
    j.member("positions_converged", r.positions_converged);
    j.member("flips", r.flip_pass.flips);
    j.member("candidates", r.flip_pass.candidates);
    write_rejections(j, r.flip_pass);
    j.member("hit_flip_limit", r.flip_pass.hit_flip_limit);
    j.member("seconds_positions", r.seconds_positions);
    j.member("seconds_flips", r.seconds_flips);
    j.end_object();
  }
  j.end_array();
}

// `mollified`: the result's metric is mollified (delta > 0), so uv.obj, in
// the input geometry, does not reproduce its energy exactly
inline void write_export(Json_writer& j, const Export_report& exported, bool mollified) {
  j.member("uv_obj_is_common_subdivision", exported.uv_obj_is_common_subdivision);
  j.member("uv_obj_triangulation",
           exported.uv_obj_is_common_subdivision ? "common subdivision" : "input");
  j.member("uv_obj_energy", exported.uv_obj_energy.reported);
  j.member("uv_obj_raw_energy", exported.uv_obj_energy.raw);
  // vt = uv_obj_scale * (uv - uv_obj_origin): the energies above are those
  // of the UVs before this similarity (the optimizer's scale)
  j.member("uv_obj_scale", exported.uv_transform.scale);
  j.key("uv_obj_origin").begin_array();
  j.value(exported.uv_transform.origin[0]);
  j.value(exported.uv_transform.origin[1]);
  j.end_array();
  j.member("uv_obj_inverted_triangles", exported.uv_obj_inverted_triangles);
  j.member("uv_obj_degenerate_triangles", exported.uv_obj_degenerate_triangles);
  j.member("checker_squares", exported.checker_squares);
  j.member("subdivision_vertices", exported.subdivision.vertices);
  j.member("subdivision_vertex_ratio", exported.subdivision.vertex_ratio);
  j.member("subdivision_seconds", exported.subdivision.seconds);
  j.member("uv_obj_exact", !mollified && (exported.uv_obj_is_common_subdivision ||
                                          !exported.triangulation_changed));
  j.key("files").begin_array();
  for (const std::string& f : exported.files)
    j.value(f);
  j.value("stats.json");
  j.end_array();
  j.key("warnings").begin_array();
  for (const std::string& w : exported.warnings)
    j.value(w);
  j.end_array();
}

template <class GT>
void write_baseline(Json_writer& j, const Parameterization_result<GT>& res) {
  const Parameterization_result<GT>& b = *res.baseline;
  j.key("baseline").begin_object();
  j.member("status", b.ok() ? "ok" : error_code_message(b.code));
  j.member("message", b.message);
  j.member("energy", b.energy);
  j.member("raw_energy", b.raw_energy);
  j.member("inverted_triangles", b.inverted_triangles);
  j.member("seconds", b.seconds_total);
  j.member("iterations", b.position_iterations);
  j.end_object();
  const bool both = b.ok() && res.ok();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  j.member("relative_energy", both ? res.energy / b.energy : nan);
  j.member("relative_time",
           both && b.seconds_total > 0 ? res.seconds_total / b.seconds_total : nan);
}

} // namespace internal

/// \ingroup PkgIntrinsicParameterizationIO
/// The text of stats.json for `result`, the run information `info` and, when
/// the files were written, their report `exported` (null otherwise).
/// Doubles are written with the shortest round-trip digits, non-finite ones
/// as null.
template <class GT>
std::string stats_json(const Parameterization_result<GT>& res, const Run_information& info,
                       const Export_report* exported = nullptr) {
  internal::Json_writer j;
  j.begin_object();
  internal::write_run_header(j, info, info.surface_area);
  j.end_object();
  j.member("V", info.vertices);
  j.member("F", info.faces);

  j.member("energy_name", res.energy_name);
  j.member("energy_convention", res.energy_divided_by_uv_area
                                    ? "sum of area * density, divided by the UV area"
                                    : "sum of area * density");
  internal::write_options(j, res);

  j.member("energy", res.energy);
  j.member("raw_energy", res.raw_energy);
  j.member("start_raw_energy", res.start_raw_energy);
  j.member("uv_area", res.uv_area);
  j.member("inverted_triangles", res.inverted_triangles);
  j.member("degenerate_uv_triangles", res.degenerate_uv_triangles);
  j.member("boundary_self_intersections", res.boundary_self_intersections);

  // intrinsic mollification (Parameterization_options::mollify): with
  // delta > 0 the energies above are those of the mollified metric
  j.key("mollification").begin_object();
  j.member("enabled", res.mollified);
  j.member("delta", res.mollification_delta);
  j.member("margin", res.mollification_margin);
  j.member("energies_measured_on", res.mollification_delta > 0
                                       ? "the mollified metric (every edge length + delta)"
                                       : "the input metric");
  j.end_object();

  j.key("iterations").begin_object();
  j.member("positions", res.position_iterations);
  j.member("outer", res.alternation.iterations.size());
  j.member("hit_max_outer", res.alternation.hit_max_outer);
  j.member("stopped_by_flip_gain", res.alternation.stopped_by_flip_gain);
  j.member("stopped", res.alternation.stopped);
  j.end_object();

  j.key("flips").begin_object();
  j.member("total", res.alternation.total_flips);
  j.member("initial_delaunay", res.alternation.initial_delaunay.flips);
  j.member("initial_delaunay_blocked", res.alternation.initial_delaunay.blocked);
  j.end_object();

  if (res.triangulation) {
    j.key("intrinsic_triangulation").begin_object();
    j.member("edges", res.triangulation->number_of_edges());
    j.member("faces", res.triangulation->number_of_faces());
    j.member("non_delaunay_edges", internal::non_Delaunay_edges(*res.triangulation));
    if (exported) j.member("differs_from_input", exported->triangulation_changed);
    j.end_object();
  }

  j.key("seconds").begin_object();
  j.member("load", info.seconds_load);
  j.member("validation", info.seconds_validation);
  j.member("setup", info.seconds_setup);
  j.member("baseline", res.seconds_baseline);
  j.member("positions", res.seconds_positions);
  j.member("flips", res.seconds_flips);
  j.member("parameterize", res.seconds_total);
  j.member("subdivision", res.seconds_subdivision);
  j.member("export", info.seconds_export);
  j.member("total", info.seconds_total);
  j.end_object();

  j.key("workspace").begin_object(); // work the position steps reused from one another
  j.member("analyses", res.workspace.analyses);
  j.member("reordered_analyses", res.workspace.reordered_analyses);
  j.member("reused_analyses", res.workspace.reused_analyses);
  j.member("reused_factorizations", res.workspace.reused_factorizations);
  j.end_object();

  internal::write_outer_iterations(j, res);
  if (exported) internal::write_export(j, *exported, res.mollification_delta > 0);
  if (res.options.compare_baseline && res.baseline) internal::write_baseline(j, res);
  j.end_object();
  return j.str();
}

/// Fills the input fields of `info` (sizes and area) from `result`'s input
/// triangulation, or its final one.
template <class GT>
void set_input_information(const Parameterization_result<GT>& result, Run_information& info) {
  const auto& t = result.input_triangulation ? result.input_triangulation : result.triangulation;
  if (!t) return;
  info.vertices = t->number_of_vertices();
  info.edges = t->number_of_edges();
  info.faces = t->number_of_faces();
  info.surface_area = t->total_area();
}

/// The stats.json a program writes before it runs: tool, status "running"
/// and the input path, so that a run killed before it writes its outcome
/// does not look like one that never started, nor like a finished one.
inline std::string running_stats_json(const Run_information& info) {
  internal::Json_writer j;
  j.begin_object();
  j.member("tool", info.tool);
  j.member("status", "running");
  j.member("message", "the run has not finished (or was killed)");
  j.key("input").begin_object();
  j.member("path", info.input_path);
  j.member("name", std::filesystem::path(info.input_path).filename().string());
  j.end_object();
  j.end_object();
  return j.str();
}

/// Writes `text` to the file `path` (under a temporary name, renamed when
/// complete); false with a message naming the file if it cannot.
inline bool write_text_file(const std::string& path, const std::string& text, std::string& error) {
  return internal::write_text_file(path, text, error);
}

} // namespace IO
} // namespace Intrinsic_parameterization
} // namespace CGAL

#endif // CGAL_INTRINSIC_PARAMETERIZATION_IO_WRITE_STATS_JSON_H
