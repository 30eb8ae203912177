// A plain column table (numbers and strings) written as CSV and as HDF5 (one 1-D dataset
// per column under a group, with a "unit" attribute each and the column order in the
// group's "columns" attribute). Used for the calibration's evaluation table.
#pragma once
#include <string>
#include <vector>

namespace triax {

struct TableColumn {
  std::string name;
  std::string unit;  // "" for none
  bool is_text = false;
  std::vector<double> numbers;  // NaN where there is no value (written as empty in CSV)
  std::vector<std::string> texts;
};

struct Table {
  std::vector<TableColumn> columns;
  size_t rows() const;
};

// Throws std::runtime_error naming the file.
void write_table_csv(const std::string& path, const Table& t);
// Creates (truncates) `path` and writes the table under `group` ("/evaluations");
// `attributes` are text attributes of the root group (key, value).
void write_table_h5(const std::string& path, const std::string& group, const Table& t,
                    const std::vector<std::pair<std::string, std::string>>& attributes);

}  // namespace triax
