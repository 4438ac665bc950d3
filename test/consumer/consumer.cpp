// Builds against the *installed* package: loads a mesh, builds its intrinsic
// triangulation and flips it to the planar intrinsic Delaunay triangulation.
#include <CGAL/Intrinsic_parameterization/Intrinsic_triangulation.h>
#include <CGAL/Intrinsic_parameterization/planar_intrinsic_Delaunay.h>

#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/io.h>

#include <iostream>

int main(int argc, char** argv) {
  if (argc < 2) return 2;
  CGAL::Surface_mesh<CGAL::Epick::Point_3> mesh;
  if (!CGAL::IO::read_polygon_mesh(argv[1], mesh)) return 1;
  CGAL::Intrinsic_parameterization::Intrinsic_triangulation<> tr(mesh);
  if (!tr.is_valid()) return 1;
  const auto st = CGAL::Intrinsic_parameterization::make_planar_intrinsic_Delaunay(tr);
  std::cout << "consumer: installed package works (" << tr.number_of_faces() << " faces, "
            << st.flips << " Delaunay flips)\n";
  return 0;
}
