#include "app/formats/xdmf_file.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>

namespace triax {

namespace {

std::string item(const std::string& h5, const std::string& path, const std::string& dims,
                 const char* type, int precision) {
  return "<DataItem Dimensions=\"" + dims + "\" NumberType=\"" + type + "\" Precision=\"" +
         std::to_string(precision) + "\" Format=\"HDF\">" + h5 + ":" + path + "</DataItem>";
}

std::string attribute(const std::string& name, const char* kind, const char* centre,
                      const std::string& data) {
  return "        <Attribute Name=\"" + name + "\" AttributeType=\"" + kind + "\" Center=\"" +
         centre + "\">\n          " + data + "\n        </Attribute>\n";
}

std::string fmt_time(double t) {
  char b[40];
  std::snprintf(b, sizeof b, "%.17g", t);
  return b;
}

}  // namespace

XdmfIndex::XdmfIndex(std::string xdmf_path, std::string h5_name)
    : path_(std::move(xdmf_path)), h5_(std::move(h5_name)) {}

void XdmfIndex::add(const Snapshot& s) {
  char name[32];
  std::snprintf(name, sizeof name, "/snapshots/%06zu", entries_.size());
  add(XdmfSnapshotEntry{name, s.time, s.step, s.test.stage, s.positions.size(), s.contacts.size()});
}

void XdmfIndex::add(const XdmfSnapshotEntry& e) {
  entries_.push_back(e);
  write();
}

std::string XdmfIndex::document() const {
  std::string d =
      "<?xml version=\"1.0\" ?>\n"
      "<!DOCTYPE Xdmf SYSTEM \"Xdmf.dtd\" []>\n"
      "<!-- Written by Triax Studio beside " +
      h5_ +
      ": the snapshots' datasets, not copied. Open in ParaView (XDMF reader);\n"
      "     spheres: Glyph (Sphere, scale by radius, factor 2); contacts: Tube (radius by fn). "
      "-->\n"
      "<Xdmf Version=\"2.0\">\n  <Domain>\n";
  // Spheres: one uniform grid of points per snapshot, in time order.
  d += "    <Grid Name=\"spheres\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
  for (const auto& e : entries_) {
    const std::string n = std::to_string(e.spheres), g = e.group;
    d += "      <Grid Name=\"spheres " + g.substr(g.rfind('/') + 1) + "\" GridType=\"Uniform\">\n";
    d += "        <Time Value=\"" + fmt_time(e.time) + "\"/>\n";
    d += "        <Topology TopologyType=\"Polyvertex\" NumberOfElements=\"" + n +
         "\" NodesPerElement=\"1\"/>\n";
    d += "        <Geometry GeometryType=\"XYZ\">\n          " +
         item(h5_, g + "/positions", n + " 3", "Float", 8) + "\n        </Geometry>\n";
    d += attribute("radius", "Scalar", "Node", item(h5_, g + "/radii", n, "Float", 8));
    d +=
        attribute("velocity", "Vector", "Node", item(h5_, g + "/velocities", n + " 3", "Float", 8));
    d += attribute("angular_velocity", "Vector", "Node",
                   item(h5_, g + "/angular_velocities", n + " 3", "Float", 8));
    d += attribute("displacement", "Vector", "Node",
                   item(h5_, g + "/displacement", n + " 3", "Float", 8));
    d += attribute("rotation_rad", "Scalar", "Node", item(h5_, g + "/rotation_rad", n, "Float", 8));
    d += attribute("rolling_mobilisation", "Scalar", "Node",
                   item(h5_, g + "/rolling_mobilisation", n, "Float", 8));
    d += "      </Grid>\n";
  }
  d += "    </Grid>\n";
  // Contacts: lines between the two spheres' centres (a snapshot without any is left out:
  // an empty topology is not valid XDMF).
  d += "    <Grid Name=\"contacts\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
  for (const auto& e : entries_) {
    if (e.contacts == 0) continue;
    const std::string n = std::to_string(e.spheres), nc = std::to_string(e.contacts), g = e.group;
    d += "      <Grid Name=\"contacts " + g.substr(g.rfind('/') + 1) + "\" GridType=\"Uniform\">\n";
    d += "        <Time Value=\"" + fmt_time(e.time) + "\"/>\n";
    d += "        <Topology TopologyType=\"Polyline\" NumberOfElements=\"" + nc +
         "\" NodesPerElement=\"2\">\n          " +
         item(h5_, g + "/contacts/pairs", nc + " 2", "UInt", 4) + "\n        </Topology>\n";
    d += "        <Geometry GeometryType=\"XYZ\">\n          " +
         item(h5_, g + "/positions", n + " 3", "Float", 8) + "\n        </Geometry>\n";
    d += attribute("fn", "Scalar", "Cell", item(h5_, g + "/contacts/fn", nc, "Float", 8));
    d += attribute("rolling_ratio", "Scalar", "Cell",
                   item(h5_, g + "/contacts/rolling_ratio", nc, "Float", 8));
    d += attribute("sliding", "Scalar", "Cell", item(h5_, g + "/contacts/sliding", nc, "UChar", 1));
    d += "      </Grid>\n";
  }
  d += "    </Grid>\n  </Domain>\n</Xdmf>\n";
  return d;
}

void XdmfIndex::write() const {
  // Written aside and renamed: a reader never sees half a file.
  const std::string tmp = path_ + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error(path_ + ": cannot write: " + std::strerror(errno));
    const std::string doc = document();
    out.write(doc.data(), static_cast<std::streamsize>(doc.size()));
    if (!out) throw std::runtime_error(path_ + ": write failed: " + std::strerror(errno));
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path_, ec);
  if (ec) throw std::runtime_error(path_ + ": cannot replace: " + ec.message());
}

}  // namespace triax
