// Copyright (c) 2026 Intrinsic_parameterization contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Progress, stop and time limit (Parameterization_options::progress,
// time_limit_seconds, Optimizer_options::iteration_callback) and the
// never-half-written outputs of IO/file_utils.h: a run asked to stop at the
// k-th callback returns STOPPED with a valid result no worse than its
// start; a callback that never stops changes nothing; files exist only
// under their own name once complete.
#define BOOST_TEST_MODULE test_stop
#include <boost/test/unit_test.hpp>

#include <CGAL/Intrinsic_parameterization/Atlas.h>
#include <CGAL/Intrinsic_parameterization/IO/file_utils.h>
#include <CGAL/Intrinsic_parameterization/energies/ARAP_energy.h>
#include <CGAL/Intrinsic_parameterization/energies/Conformal_energy.h>
#include <CGAL/Intrinsic_parameterization/energies/Harmonic_energy.h>
#include <CGAL/Intrinsic_parameterization/energies/Symmetric_Dirichlet_energy.h>
#include <CGAL/Intrinsic_parameterization/optimizers/ARAP_optimizer.h>
#include <CGAL/Intrinsic_parameterization/optimizers/Newton_optimizer.h>
#include <CGAL/Intrinsic_parameterization/parameterize.h>

#include "test_support.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <set>
#include <string>
#include <vector>

namespace IP = CGAL::Intrinsic_parameterization;
namespace fs = std::filesystem;
using ip_test::Mesh;
using ip_test::Tr;

namespace {

Tr cat() {
  return Tr(ip_test::load(ip_test::repo_mesh("optcuts_cat")));
}

// A valid result: every UV finite, one per vertex, the texture data present.
template <class Result>
void check_valid(const Result& res) {
  BOOST_TEST_REQUIRE(res.has_texture_data());
  for (const Eigen::Vector2d& p : res.uv)
    BOOST_TEST_REQUIRE(p.allFinite());
  BOOST_TEST(std::isfinite(res.energy));
  BOOST_TEST(std::isfinite(res.raw_energy));
}

// Runs `Energy` on the cat with a callback that returns false at its k-th
// call; returns the result and the calls.
template <class Energy>
IP::Parameterization_result<> stopped_at(int k, std::vector<IP::Progress>& calls) {
  Tr tr = cat();
  IP::Parameterization_options o;
  o.set_progress([&calls, k](const IP::Progress& p) {
    calls.push_back(p);
    return int(calls.size()) < k;
  });
  return IP::parameterize(tr, Energy(), IP::UV_map(), o);
}

template <class Energy>
void check_stop_at_kth_call(bool iterative) {
  for (int k : {1, 2, 5, 20}) {
    std::vector<IP::Progress> calls;
    const auto res = stopped_at<Energy>(k, calls);
    BOOST_TEST_CONTEXT(Energy::name() << ", stop at call " << k) {
      if (calls.size() < std::size_t(k) || !res.stopped()) {
        // (a direct solver's run may end before its k-th call, or at it:
        // the call before the common subdivision no longer stops)
        BOOST_TEST(!iterative);
        BOOST_TEST(res.ok());
        continue;
      }
      BOOST_TEST(res.stop_reason == IP::Stop_reason::Requested);
      BOOST_TEST(res.message.find("stopped") != std::string::npos);
      BOOST_TEST(res.alternation.stopped);
      check_valid(res);
      // the energy never increases along a run
      if (std::isfinite(res.start_raw_energy))
        BOOST_TEST(res.raw_energy <= res.start_raw_energy * (1 + 1e-12));
      if (Energy::is_barrier) BOOST_TEST(res.inverted_triangles == 0u);
      // after the stop nothing more was optimized: the optimization calls
      // after call k belong to at most the one iteration that was running
      std::size_t later = 0;
      for (std::size_t i = std::size_t(k); i < calls.size(); ++i)
        later += calls[i].phase == IP::Progress_phase::Optimization;
      BOOST_TEST(later <= 1u);
      // the common subdivision is built even when stopped
      BOOST_TEST(calls.back().phase == IP::Progress_phase::Common_subdivision);
    }
  }
}

} // namespace

BOOST_AUTO_TEST_CASE(stop_at_kth_call_symmetric_Dirichlet) {
  check_stop_at_kth_call<IP::Symmetric_Dirichlet_energy>(true);
}
BOOST_AUTO_TEST_CASE(stop_at_kth_call_ARAP) {
  check_stop_at_kth_call<IP::ARAP_energy>(true);
}
BOOST_AUTO_TEST_CASE(stop_at_kth_call_conformal) {
  check_stop_at_kth_call<IP::Conformal_energy>(false);
}
BOOST_AUTO_TEST_CASE(stop_at_kth_call_harmonic) {
  check_stop_at_kth_call<IP::Harmonic_energy>(false);
}

// A full run reports every phase, in order of time, with flips that only
// grow; a callback that never stops leaves the result bit for bit the same.
BOOST_AUTO_TEST_CASE(progress_of_a_full_run_and_determinism) {
  std::vector<IP::Progress> calls;
  Tr a = cat(), b = cat();
  IP::Parameterization_options o;
  const auto plain = IP::parameterize(a, IP::Symmetric_Dirichlet_energy(), IP::UV_map(), o);
  o.set_progress([&calls](const IP::Progress& p) {
    calls.push_back(p);
    return true;
  });
  const auto watched = IP::parameterize(b, IP::Symmetric_Dirichlet_energy(), IP::UV_map(), o);
  BOOST_TEST_REQUIRE(plain.ok());
  BOOST_TEST_REQUIRE(watched.ok());
  BOOST_TEST(watched.stop_reason == IP::Stop_reason::None);
  BOOST_TEST_REQUIRE(plain.uv.size() == watched.uv.size());
  for (std::size_t i = 0; i < plain.uv.size(); ++i)
    BOOST_TEST_REQUIRE((plain.uv[i].array() == watched.uv[i].array()).all());
  BOOST_TEST(plain.energy == watched.energy);

  std::set<IP::Progress_phase> phases;
  std::size_t optimization_calls = 0;
  for (std::size_t i = 0; i < calls.size(); ++i) {
    phases.insert(calls[i].phase);
    optimization_calls += calls[i].phase == IP::Progress_phase::Optimization;
    BOOST_TEST(calls[i].chart == 0u);
    BOOST_TEST(calls[i].charts == 1u);
    if (i > 0) {
      BOOST_TEST(calls[i].seconds >= calls[i - 1].seconds);
      BOOST_TEST(calls[i].flips >= calls[i - 1].flips);
      BOOST_TEST(calls[i].outer_iteration >= calls[i - 1].outer_iteration);
    }
  }
  BOOST_TEST(calls.front().phase == IP::Progress_phase::Initialization);
  BOOST_TEST(phases.count(IP::Progress_phase::Optimization) == 1u);
  // at least once per optimizer iteration that did not end its step (the
  // last iteration of each converged or paused step reports nothing)
  BOOST_TEST(optimization_calls + 2 * watched.alternation.iterations.size() >=
             watched.position_iterations);
  BOOST_TEST(calls.back().flips == watched.alternation.total_flips);
  if (watched.alternation.total_flips > 0) {
    BOOST_TEST(phases.count(IP::Progress_phase::Flips) == 1u);
    BOOST_TEST(calls.back().phase == IP::Progress_phase::Common_subdivision);
  }
}

BOOST_AUTO_TEST_CASE(time_limit) {
  Tr tr = cat();
  IP::Parameterization_options o;
  o.set_time_limit(1e-9); // reached at the first check
  const auto res = IP::parameterize(tr, IP::Symmetric_Dirichlet_energy(), IP::UV_map(), o);
  BOOST_TEST_REQUIRE(res.stopped());
  BOOST_TEST(res.stop_reason == IP::Stop_reason::Time_limit);
  check_valid(res);
  BOOST_TEST(res.inverted_triangles == 0u);
  BOOST_TEST(res.raw_energy <= res.start_raw_energy);
  // one optimizer iteration, no flip pass
  BOOST_TEST(res.position_iterations == 1u);
  BOOST_TEST(res.alternation.total_flips == 0u);

  for (double bad :
       {-1.0, std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()}) {
    Tr t2 = cat();
    IP::Parameterization_options b;
    b.set_time_limit(bad);
    const auto r = IP::parameterize(t2, IP::Harmonic_energy(), IP::UV_map(), b);
    BOOST_TEST(r.code == IP::Error_code::INVALID_OPTION);
    BOOST_TEST(r.message.find("time_limit_seconds") != std::string::npos);
  }
}

// The optimizers' own hook: stop after the 3rd iteration.
BOOST_AUTO_TEST_CASE(optimizer_iteration_callback) {
  const Tr tr = cat();
  for (int which = 0; which < 2; ++which) {
    IP::Optimizer_options o;
    int calls = 0;
    o.iteration_callback = [&calls](int iteration, double energy) {
      BOOST_TEST(iteration == calls + 1);
      BOOST_TEST(std::isfinite(energy));
      return ++calls < 3;
    };
    IP::UV_map uv;
    const IP::Optimizer_result r =
        which == 0 ? IP::minimize_projected_newton(IP::Symmetric_Dirichlet_energy(), tr, uv, o)
                   : IP::arap_local_global(tr, uv, o);
    BOOST_TEST_CONTEXT((which == 0 ? "newton" : "arap")) {
      BOOST_TEST(r.ok());
      BOOST_TEST(r.stopped);
      BOOST_TEST(!r.converged);
      BOOST_TEST(!r.hit_iteration_cap);
      BOOST_TEST(r.iterations == 3);
      BOOST_TEST(calls == 3);
      BOOST_TEST(r.energy <= r.energy_history.front());
    }
  }
}

// An atlas: chart i of n, one time line; a stop in one chart stops the
// later ones at their first check, and every chart still has a valid map.
BOOST_AUTO_TEST_CASE(atlas_progress_and_stop) {
  const Mesh m = ip_test::load(std::string(IP_TEST_DATA) + "/closed/cgal_double_torus_g2.off");
  IP::Atlas_options o;
  std::vector<IP::Progress> calls;
  o.parameterization.set_progress([&calls](const IP::Progress& p) {
    calls.push_back(p);
    return calls.size() < 4;
  });
  const auto atlas = IP::parameterize_atlas(m, IP::Symmetric_Dirichlet_energy(), o);
  BOOST_TEST_REQUIRE(!atlas.charts.empty());
  BOOST_TEST(atlas.stop_reason == IP::Stop_reason::Requested);
  BOOST_TEST(atlas.failed_charts() == 0u);
  for (const auto& c : atlas.charts) {
    BOOST_TEST(c.packed);
    BOOST_TEST(c.result.stopped());
    BOOST_TEST(c.result.inverted_triangles == 0u);
    check_valid(c.result);
  }
  for (std::size_t i = 0; i < calls.size(); ++i) {
    BOOST_TEST(calls[i].charts == atlas.charts.size());
    BOOST_TEST(calls[i].chart < calls[i].charts);
    if (i > 0) BOOST_TEST(calls[i].seconds >= calls[i - 1].seconds);
  }
  BOOST_TEST(calls.back().phase == IP::Progress_phase::Packing);
}

// Files exist under their own name only once complete; nothing is left
// under a temporary name; remove_outputs() clears an earlier run's files.
BOOST_AUTO_TEST_CASE(outputs_are_never_half_written) {
  const fs::path dir = fs::temp_directory_path() / "ip_test_stop_outputs";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string path = (dir / "uv.obj").string();
  {
    IP::IO::internal::Text_buffer b(path);
    b << "v 0 0 0\n";
    BOOST_TEST(!fs::exists(path)); // not yet complete
    // never finished: abandoned
  }
  BOOST_TEST(!fs::exists(path));
  BOOST_TEST(!fs::exists(IP::IO::internal::temporary_path(path)));
  std::string error;
  BOOST_TEST_REQUIRE(IP::IO::internal::write_text_file(path, "v 0 0 0\n", error), error);
  BOOST_TEST(fs::exists(path));
  BOOST_TEST(!fs::exists(IP::IO::internal::temporary_path(path)));

  // an earlier run's outputs, and a temporary file of a killed one
  for (const std::string& name : IP::IO::output_file_names())
    std::ofstream((dir / name).string()) << "stale\n";
  std::ofstream(IP::IO::internal::temporary_path((dir / "layout.svg").string())) << "partial";
  std::ofstream((dir / "notes.txt").string()) << "the user's own file\n";
  BOOST_TEST_REQUIRE(IP::IO::remove_outputs(dir.string(), error), error);
  std::vector<std::string> left;
  for (const auto& e : fs::directory_iterator(dir))
    left.push_back(e.path().filename().string());
  BOOST_TEST(left == std::vector<std::string>{"notes.txt"}, boost::test_tools::per_element());
  fs::remove_all(dir);
}
