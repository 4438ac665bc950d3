// Benchmark (not a test): throughput of the restricted planar intrinsic
// Delaunay flipping, in flips per second, on the largest mesh of a directory
// (default: the shared corpus) or on a given mesh. Median of several runs,
// each on a fresh copy of the same intrinsic triangulation.
#include <CGAL/Intrinsic_parameterization/Intrinsic_triangulation.h>
#include <CGAL/Intrinsic_parameterization/planar_intrinsic_Delaunay.h>

#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/io.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

namespace IP = CGAL::Intrinsic_parameterization;
typedef CGAL::Surface_mesh<CGAL::Epick::Point_3> Mesh;

int main(int argc, char** argv) {
  std::string path = argc > 1 ? argv[1] : IP_SHARED_MESHES;
  const int runs = argc > 2 ? std::max(1, std::atoi(argv[2])) : 7;
  if (std::filesystem::is_directory(path)) { // pick the largest mesh
    std::uintmax_t best = 0;
    std::string best_path;
    for (const auto& e : std::filesystem::directory_iterator(path))
      if (e.path().extension() == ".off" && e.file_size() > best) {
        best = e.file_size();
        best_path = e.path().string();
      }
    path = best_path;
  }
  Mesh mesh;
  if (path.empty() || !CGAL::IO::read_polygon_mesh(path, mesh)) {
    std::cerr << "cannot read a mesh from " << (argc > 1 ? argv[1] : IP_SHARED_MESHES) << "\n";
    return 1;
  }
  const IP::Intrinsic_triangulation<> base(mesh);
  if (!base.is_valid()) {
    std::cerr << base.error() << "\n";
    return 1;
  }
  std::vector<double> secs;
  IP::Delaunay_flip_statistics st;
  for (int r = 0; r < runs; ++r) {
    IP::Intrinsic_triangulation<> tr = base;
    const auto t0 = std::chrono::steady_clock::now();
    st = IP::make_planar_intrinsic_Delaunay(tr);
    secs.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  }
  std::sort(secs.begin(), secs.end());
  const double med = secs[secs.size() / 2];
  std::cout << "mesh " << path << "\nfaces " << mesh.number_of_faces() << "  flips " << st.flips
            << "  blocked " << st.blocked << "  rounding ties " << st.rounding_ties
            << "  candidates " << st.candidates << "\nmedian of " << runs << " runs: " << med * 1e3
            << " ms  =>  " << st.flips / med / 1e6 << " M flips/s, " << st.candidates / med / 1e6
            << " M candidate edges/s\n";
  return 0;
}
