// The per-face cotan stiffness of a mesh's 3D edge lengths, for the
// benchmarks that time a factorization of the cotan Laplacian by itself
// (bench_cholmod_yardstick, bench_cholmod_modes).
#ifndef CGAL_INTRINSIC_PARAMETERIZATION_BENCH_LAPLACIAN_H
#define CGAL_INTRINSIC_PARAMETERIZATION_BENCH_LAPLACIAN_H

#include <CGAL/Intrinsic_parameterization/energies/triangle_energy.h>
#include <CGAL/Intrinsic_parameterization/optimizers/sparse_assembly.h>

#include <Eigen/Core>

#include <cmath>
#include <cstddef>

namespace bench {

// Calls visit(c, K) for every face of `mesh`: c its three vertex indices in
// order, K the 3x3 cotan stiffness of the triangle with its 3D edge lengths.
template <class Mesh, class Visit>
void for_each_cotan_stiffness(const Mesh& mesh, Visit visit) {
  for (auto f : mesh.faces()) {
    const auto h = mesh.halfedge(f);
    const std::size_t c[3] = {mesh.source(h).idx(), mesh.target(h).idx(),
                              mesh.target(mesh.next(h)).idx()};
    auto len = [&](std::size_t a, std::size_t b) {
      return std::sqrt(CGAL::squared_distance(mesh.point(typename Mesh::Vertex_index(a)),
                                              mesh.point(typename Mesh::Vertex_index(b))));
    };
    const CGAL::Intrinsic_parameterization::Rest_triangle rt(len(c[0], c[1]), len(c[1], c[2]),
                                                             len(c[2], c[0]));
    const Eigen::Matrix3d K = CGAL::Intrinsic_parameterization::internal::cotan_stiffness(rt);
    visit(c, K);
  }
}

} // namespace bench

#endif
