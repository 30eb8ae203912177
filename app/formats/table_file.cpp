#include "app/formats/table_file.hpp"

#include <H5Cpp.h>

#include <cstdio>
#include <fstream>
#include <stdexcept>

namespace triax {

size_t Table::rows() const {
  if (columns.empty()) return 0;
  const TableColumn& c = columns.front();
  return c.is_text ? c.texts.size() : c.numbers.size();
}

namespace {
std::string csv_cell(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}
}  // namespace

void write_table_csv(const std::string& path, const Table& t) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp);
    if (!out) throw std::runtime_error("cannot write '" + path + "'");
    for (size_t c = 0; c < t.columns.size(); ++c)
      out << (c ? "," : "") << csv_cell(t.columns[c].name);
    out << "\n";
    char b[64];
    for (size_t r = 0; r < t.rows(); ++r) {
      for (size_t c = 0; c < t.columns.size(); ++c) {
        const TableColumn& col = t.columns[c];
        if (c) out << ',';
        if (col.is_text) {
          out << csv_cell(col.texts[r]);
        } else if (col.numbers[r] == col.numbers[r]) {
          std::snprintf(b, sizeof b, "%.10g", col.numbers[r]);
          out << b;
        }
      }
      out << "\n";
    }
    if (!out) throw std::runtime_error("error while writing '" + path + "'");
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0)
    throw std::runtime_error("cannot replace '" + path + "'");
}

void write_table_h5(const std::string& path, const std::string& group, const Table& t,
                    const std::vector<std::pair<std::string, std::string>>& attributes) {
  const std::string tmp = path + ".tmp";
  try {
    H5::Exception::dontPrint();
    H5::H5File f(tmp, H5F_ACC_TRUNC);
    H5::StrType text(H5::PredType::C_S1, H5T_VARIABLE);
    const H5::DataSpace scalar(H5S_SCALAR);
    for (const auto& [k, v] : attributes) {
      H5::Attribute a = f.openGroup("/").createAttribute(k, text, scalar);
      a.write(text, v);
    }
    H5::Group g = f.createGroup(group);
    std::string order;
    const hsize_t n = t.rows();
    for (const TableColumn& col : t.columns) {
      order += (order.empty() ? "" : ",") + col.name;
      const H5::DataSpace space(1, &n);
      H5::DataSet d;
      if (col.is_text) {
        d = g.createDataSet(col.name, text, space);
        std::vector<const char*> p;
        for (const std::string& s : col.texts) p.push_back(s.c_str());
        if (n) d.write(p.data(), text);
      } else {
        d = g.createDataSet(col.name, H5::PredType::NATIVE_DOUBLE, space);
        if (n) d.write(col.numbers.data(), H5::PredType::NATIVE_DOUBLE);
      }
      H5::Attribute u = d.createAttribute("unit", text, scalar);
      u.write(text, col.unit);
    }
    H5::Attribute a = g.createAttribute("columns", text, scalar);
    a.write(text, order);
  } catch (const H5::Exception& e) {
    throw std::runtime_error("cannot write '" + path + "': " + e.getDetailMsg());
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0)
    throw std::runtime_error("cannot replace '" + path + "'");
}

}  // namespace triax
