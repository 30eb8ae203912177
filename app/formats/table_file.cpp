#include "app/formats/table_file.hpp"

#include <cstdio>
#include <fstream>
#include <stdexcept>

#include "app/formats/hdf5/easy.hpp"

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
    // Plain (contiguous, variable-length text) for other tools: nothing here is replayed.
    h5::File f = h5::File::create(tmp);
    for (const auto& [k, v] : attributes)
      f.set_attribute(k, v, h5::Mode::Create, h5::Text::Variable);
    h5::Group g = f.create_group(group);
    std::string order;
    for (const TableColumn& col : t.columns) {
      order += (order.empty() ? "" : ",") + col.name;
      h5::Dataset d = col.is_text ? h5::write_texts(g, col.name, col.texts, h5::Mode::Create)
                                  : h5::write(g, col.name, std::span<const double>(col.numbers),
                                              h5::Mode::Create, h5::kContiguous);
      d.set_attribute("unit", col.unit, h5::Mode::Create, h5::Text::Variable);
    }
    g.set_attribute("columns", order, h5::Mode::Create, h5::Text::Variable);
    f.close();
  } catch (const h5::Error& e) {
    throw std::runtime_error("cannot write '" + path + "': " + e.what());
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0)
    throw std::runtime_error("cannot replace '" + path + "'");
}

}  // namespace triax
