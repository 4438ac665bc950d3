// Parameterizing a mesh file with the package's own entry point: read and
// validate a disk-topology triangle mesh with read_disk_mesh() (errors name
// the offending element), then minimize the symmetric Dirichlet energy twice
// with parameterize(): once on the input triangulation only (the baseline),
// once alternating with intrinsic flips (Algorithm 1), and compare.
//
// Usage: parameterize_mesh [MESH]   (default: data/nefertiti.off)

#include <CGAL/Intrinsic_parameterization/IO/read_mesh.h>
#include <CGAL/Intrinsic_parameterization/energies/Symmetric_Dirichlet_energy.h>
#include <CGAL/Intrinsic_parameterization/parameterize.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <cstdlib>
#include <iostream>
#include <string>

namespace IP = CGAL::Intrinsic_parameterization;

typedef CGAL::Exact_predicates_inexact_constructions_kernel Kernel;
typedef CGAL::Surface_mesh<Kernel::Point_3> Mesh;

int main(int argc, char** argv) {
  const std::string path = argc > 1 ? argv[1] : IP_EXAMPLE_DATA "/nefertiti.off";

  // 1. Read and validate: one connected triangulated disk, no degenerate triangle.
  Mesh mesh;
  const IP::Validation_result v = IP::read_disk_mesh(path, mesh);
  if (!v.ok()) {
    std::cerr << path << ": " << IP::validation_code_name(v.code) << ": " << v.message << "\n";
    return EXIT_FAILURE;
  }
  for (const std::string& notice : v.notices)
    std::cerr << "note: " << notice << "\n";

  // 2. A UV property map on the mesh, filled by parameterize().
  Mesh::Property_map<Mesh::Vertex_index, Kernel::Point_2> uv =
      mesh.add_property_map<Mesh::Vertex_index, Kernel::Point_2>("v:uv").first;

  // 3. The baseline: positions only, on the input triangulation.
  const IP::Symmetric_Dirichlet_energy energy;
  const IP::Parameterization_result<> baseline =
      IP::parameterize(mesh, energy, uv, IP::Parameterization_options().set_flips(false));
  if (!baseline.ok()) {
    std::cerr << "positions only: " << IP::error_code_message(baseline.code) << ": "
              << baseline.message << "\n";
    return EXIT_FAILURE;
  }

  // 4. Alternating UV optimization and intrinsic flips (the default options).
  const IP::Parameterization_result<> flipped = IP::parameterize(mesh, energy, uv);
  if (!flipped.ok()) {
    std::cerr << "with flips: " << IP::error_code_message(flipped.code) << ": " << flipped.message
              << "\n";
    return EXIT_FAILURE;
  }

  // 5. Energies are sums of (surface area x density); an isometry would give
  //    2 x area. The flipped UVs live on `flipped.triangulation`, not on the
  //    input faces (export its common subdivision to render them).
  std::cout << path << ": " << mesh.number_of_vertices() << " vertices, " << mesh.number_of_faces()
            << " faces, surface area " << flipped.triangulation->total_area() << "\n"
            << "symmetric Dirichlet, positions only: " << baseline.energy << " ("
            << baseline.position_iterations << " Newton iterations, " << baseline.seconds_total
            << " s)\n"
            << "symmetric Dirichlet, with flips:     " << flipped.energy << " ("
            << flipped.alternation.iterations.size() << " outer iterations, "
            << flipped.alternation.total_flips << " flips, " << flipped.seconds_total << " s)\n"
            << "relative energy " << flipped.energy / baseline.energy << ", inverted triangles "
            << flipped.inverted_triangles << "\n";
  for (std::size_t k = 0; k < flipped.alternation.iterations.size(); ++k) {
    const IP::Outer_iteration_record& r = flipped.alternation.iterations[k];
    std::cout << "  outer iteration " << k << ": " << r.energy_after_positions
              << " after positions, " << r.energy_after_flips << " after " << r.flip_pass.flips
              << " flips\n";
  }
  return flipped.energy <= baseline.energy ? EXIT_SUCCESS : EXIT_FAILURE;
}
