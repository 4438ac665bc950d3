// Parameterizing a mesh file with flips and writing a textured OBJ, with the
// public API only: what the command-line tool intrinsic_parameterize does.
// read_disk_mesh() reads and validates the mesh (errors name the element),
// parameterize() runs Algorithm 1 and extracts the common subdivision of the
// input and the intrinsic triangulation (the default), and
// IO::write_parameterization() writes uv.obj (+ uv.mtl, checker.png),
// intrinsic.obj + intrinsic_lengths.txt and layout.svg; IO::stats_json() is
// the tool's stats.json. uv.obj renders the flipped map exactly with
// ordinary per-vertex UVs. Like the tool, zero-length edges and zero-area
// faces are accepted and parameterized on the intrinsically mollified metric
// (Parameterization_options::mollify; the library's default is off).
//
// Usage: textured_mesh_export [MESH [OUTPUT_DIR [ENERGY]]]
//   (defaults: data/nefertiti.off, textured_mesh_export_output, symmetric-dirichlet;
//    ENERGY: harmonic, conformal, symmetric-dirichlet or arap)

#include <CGAL/Intrinsic_parameterization/IO/read_mesh.h>
#include <CGAL/Intrinsic_parameterization/IO/write_parameterization.h>
#include <CGAL/Intrinsic_parameterization/IO/write_stats_json.h>
#include <CGAL/Intrinsic_parameterization/energies/ARAP_energy.h>
#include <CGAL/Intrinsic_parameterization/energies/Conformal_energy.h>
#include <CGAL/Intrinsic_parameterization/energies/Harmonic_energy.h>
#include <CGAL/Intrinsic_parameterization/energies/Symmetric_Dirichlet_energy.h>
#include <CGAL/Intrinsic_parameterization/parameterize.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <string>

namespace IP = CGAL::Intrinsic_parameterization;

typedef CGAL::Exact_predicates_inexact_constructions_kernel Kernel;
typedef CGAL::Surface_mesh<Kernel::Point_3> Mesh;

template <class Energy>
int parameterize_and_write(const std::string& path, Mesh& mesh,
                           const IP::Validation_result& validation, const std::string& dir) {
  // 1. Algorithm 1 with the default options and mollification; the result
  //    keeps the common subdivision.
  auto uv = mesh.add_property_map<Mesh::Vertex_index, Kernel::Point_2>("v:uv").first;
  const auto result =
      IP::parameterize(mesh, Energy(), uv, IP::Parameterization_options().set_mollify(true));
  if (result.code != IP::Error_code::OK && result.code != IP::Error_code::INVERTED_RESULT) {
    std::cerr << path << ": " << result.code << ": " << result.message << "\n";
    return EXIT_FAILURE;
  }
  // 2. The files: uv.obj (the common subdivision once flipped), intrinsic.obj, layout.svg.
  std::filesystem::create_directories(dir);
  const IP::IO::Export_report report = IP::IO::write_parameterization(dir, result);
  for (const std::string& w : report.warnings)
    std::cerr << "warning: " << w << "\n";
  // 3. stats.json: what parameterize() cannot know comes in Run_information.
  IP::IO::Run_information info;
  info.tool = "textured_mesh_export";
  info.input_path = path;
  info.notices = validation.notices;
  IP::IO::set_input_information(result, info);
  info.status = IP::IO::stats_status(result, &report, info.message);
  std::string error;
  if (!IP::IO::write_text_file(dir + "/stats.json", IP::IO::stats_json(result, info, &report),
                               error) ||
      !report.ok) {
    std::cerr << (report.ok ? error : report.message) << "\n";
    return EXIT_FAILURE;
  }
  std::cout << path << ": " << result.energy_name << " energy " << result.energy << " ("
            << result.alternation.total_flips << " flips, " << result.inverted_triangles
            << " inverted triangles); " << dir << "/uv.obj is "
            << (report.uv_obj_is_common_subdivision ? "the common subdivision" : "the input mesh")
            << " with " << report.subdivision.vertices << " vertices, energy "
            << report.uv_obj_energy.reported << "\n";
  return info.status == "ok" ? EXIT_SUCCESS : EXIT_FAILURE;
}

int main(int argc, char** argv) {
  const std::string path = argc > 1 ? argv[1] : IP_EXAMPLE_DATA "/nefertiti.off";
  const std::string dir = argc > 2 ? argv[2] : "textured_mesh_export_output";
  const std::string energy = argc > 3 ? argv[3] : "symmetric-dirichlet";

  Mesh mesh;
  IP::Validation_options read_options; // degenerate faces: mollified below
  read_options.allow_degenerate_faces = true;
  const IP::Validation_result v = IP::read_disk_mesh(path, mesh, read_options);
  if (!v.ok()) {
    std::cerr << path << ": " << IP::validation_code_name(v.code) << ": " << v.message << "\n";
    return EXIT_FAILURE;
  }
  if (energy == "harmonic") return parameterize_and_write<IP::Harmonic_energy>(path, mesh, v, dir);
  if (energy == "conformal")
    return parameterize_and_write<IP::Conformal_energy>(path, mesh, v, dir);
  if (energy == "arap") return parameterize_and_write<IP::ARAP_energy>(path, mesh, v, dir);
  if (energy == "symmetric-dirichlet")
    return parameterize_and_write<IP::Symmetric_Dirichlet_energy>(path, mesh, v, dir);
  std::cerr << "unknown energy '" << energy << "'\n";
  return EXIT_FAILURE;
}
