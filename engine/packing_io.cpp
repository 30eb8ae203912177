#include "engine/packing_io.hpp"

#include <cmath>
#include <fstream>
#include <iomanip>
#include <sstream>

namespace triax {

Packing read_packing(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw PackingError("cannot open packing file '" + path + "'");
  Packing p;
  bool have_box = false;
  std::string line;
  int lineno = 0;
  auto fail = [&](const std::string& why) {
    throw PackingError(path + ":" + std::to_string(lineno) + ": " + why + " (line: '" + line +
                       "')");
  };
  while (std::getline(in, line)) {
    ++lineno;
    const auto first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos || line[first] == '#') continue;
    std::istringstream ls(line);
    if (line.compare(first, 3, "box") == 0) {
      std::string word;
      ls >> word;
      double v[6];
      for (double& x : v)
        if (!(ls >> x)) fail("expected 'box xmin xmax ymin ymax zmin zmax'");
      p.box_lo = Vec3(v[0], v[2], v[4]);
      p.box_hi = Vec3(v[1], v[3], v[5]);
      if (!(p.box_lo.array() < p.box_hi.array()).all()) fail("box has min >= max");
      have_box = true;
      continue;
    }
    double x, y, z, r;
    if (!(ls >> x >> y >> z >> r)) fail("expected 'x y z r'");
    std::string extra;
    if (ls >> extra) fail("unexpected text after 'x y z r'");
    if (!(r > 0) || !std::isfinite(x + y + z + r)) fail("radius must be > 0 and values finite");
    p.centers.emplace_back(x, y, z);
    p.radii.push_back(r);
  }
  if (!have_box) throw PackingError(path + ": no 'box xmin xmax ymin ymax zmin zmax' line");
  if (p.centers.empty()) throw PackingError(path + ": no spheres");
  return p;
}

void write_packing(const std::string& path, const Packing& p, const std::string& comment) {
  std::ofstream out(path);
  if (!out) throw PackingError("cannot write packing file '" + path + "'");
  out << "# " << comment << "\n# box xmin xmax ymin ymax zmin zmax\n" << std::setprecision(17);
  out << "box " << p.box_lo.x() << ' ' << p.box_hi.x() << ' ' << p.box_lo.y() << ' ' << p.box_hi.y()
      << ' ' << p.box_lo.z() << ' ' << p.box_hi.z() << "\n# x y z r\n";
  for (size_t k = 0; k < p.centers.size(); ++k)
    out << p.centers[k].x() << ' ' << p.centers[k].y() << ' ' << p.centers[k].z() << ' '
        << p.radii[k] << '\n';
  if (!out) throw PackingError("error while writing '" + path + "'");
}

}  // namespace triax
