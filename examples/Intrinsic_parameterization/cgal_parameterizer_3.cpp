// The CGAL way: Intrinsic_parameterizer_3 is a model of CGAL's
// Parameterizer_3 concept, so CGAL::Surface_mesh_parameterization::parameterize()
// runs it like any CGAL parameterizer (longest border halfedge, UV property
// map, Error_code). The parameterizer keeps the last run's statistics and
// intrinsic triangulation. The second part warm-starts the symmetric
// Dirichlet optimization from the result of CGAL's own Mean Value
// Coordinates parameterizer (one-to-one by construction) instead of the
// default Tutte start.
//
// Usage: cgal_parameterizer_3 [MESH.off]   (default: data/nefertiti.off)

#include <CGAL/Intrinsic_parameterization/Intrinsic_parameterizer_3.h>
#include <CGAL/Intrinsic_parameterization/energies/Symmetric_Dirichlet_energy.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh_parameterization/Mean_value_coordinates_parameterizer_3.h>
#include <CGAL/Surface_mesh_parameterization/parameterize.h>

#include <cstdlib>
#include <fstream>
#include <iostream>
#include <string>

namespace IP = CGAL::Intrinsic_parameterization;
namespace SMP = CGAL::Surface_mesh_parameterization;

typedef CGAL::Exact_predicates_inexact_constructions_kernel Kernel;
typedef CGAL::Surface_mesh<Kernel::Point_3> Mesh;
typedef boost::graph_traits<Mesh>::halfedge_descriptor halfedge_descriptor;
typedef Mesh::Property_map<Mesh::Vertex_index, Kernel::Point_2> UV_pmap;

int main(int argc, char** argv) {
  const std::string path = argc > 1 ? argv[1] : IP_EXAMPLE_DATA "/nefertiti.off";
  Mesh mesh;
  std::ifstream in(path);
  if (!in || !(in >> mesh) || mesh.is_empty()) {
    std::cerr << "cannot read a mesh from '" << path << "'\n";
    return EXIT_FAILURE;
  }

  // The border halfedge and the UV map, exactly as for any CGAL parameterizer.
  const halfedge_descriptor bhd = CGAL::Polygon_mesh_processing::longest_border(mesh).first;
  if (bhd == boost::graph_traits<Mesh>::null_halfedge()) {
    std::cerr << "the mesh has no border\n";
    return EXIT_FAILURE;
  }
  UV_pmap uvmap = mesh.add_property_map<Mesh::Vertex_index, Kernel::Point_2>("v:uv").first;

  // 1. Symmetric Dirichlet (the default energy) with intrinsic flips.
  typedef IP::Intrinsic_parameterizer_3<Mesh> Parameterizer;
  Parameterizer parameterizer; // copies share the record of the last run
  SMP::Error_code err = SMP::parameterize(mesh, parameterizer, bhd, uvmap);
  if (err != SMP::OK) {
    std::cerr << "Intrinsic_parameterizer_3: " << IP::parameterizer_error_message(err) << ": "
              << parameterizer.error_message() << "\n";
    return EXIT_FAILURE;
  }
  const Parameterizer::Result& r = parameterizer.result();
  std::cout << "from Tutte: symmetric Dirichlet " << r.energy << " after "
            << r.alternation.iterations.size() << " outer iterations, " << r.alternation.total_flips
            << " flips, " << r.inverted_triangles << " inverted triangles, " << r.seconds_total
            << " s\n"
            << "  intrinsic triangulation: " << parameterizer.triangulation()->number_of_edges()
            << " edges; uv of vertex 0: " << uvmap[*mesh.vertices().begin()] << "\n";

  // 2. Warm start from CGAL's Mean Value Coordinates parameterization.
  SMP::Mean_value_coordinates_parameterizer_3<Mesh> mvc;
  err = SMP::parameterize(mesh, mvc, bhd, uvmap);
  if (err != SMP::OK) {
    std::cerr << "Mean_value_coordinates_parameterizer_3: " << IP::parameterizer_error_message(err)
              << "\n";
    return EXIT_FAILURE;
  }
  Parameterizer warm; // default options: flips on
  warm.set_initial_uv_from_uvmap(true);
  err = SMP::parameterize(mesh, warm, bhd, uvmap);
  if (err != SMP::OK) {
    std::cerr << "Intrinsic_parameterizer_3 from MVC: " << IP::parameterizer_error_message(err)
              << ": " << warm.error_message() << "\n";
    return EXIT_FAILURE;
  }
  std::cout << "from MVC:   symmetric Dirichlet " << warm.result().energy << " after "
            << warm.result().alternation.iterations.size() << " outer iterations, "
            << warm.result().alternation.total_flips << " flips, "
            << warm.result().inverted_triangles << " inverted triangles, "
            << warm.result().seconds_total << " s\n";
  return EXIT_SUCCESS;
}
