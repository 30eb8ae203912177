// The CSV dialect of the calibration's target files (target_table, target_curves): comma
// separated, fields trimmed of blanks and CR, no quoting; and the "file:LINE: column C
// (NAME): " prefix their errors start with.
#pragma once
#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace triax::studies::csv {

inline std::string trim(const std::string& s) {
  size_t a = 0, b = s.size();
  while (a < b && (s[a] == ' ' || s[a] == '\t' || s[a] == '\r')) ++a;
  while (b > a && (s[b - 1] == ' ' || s[b - 1] == '\t' || s[b - 1] == '\r')) --b;
  return s.substr(a, b - a);
}

inline std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> f;
  std::string cur;
  for (char c : line) {
    if (c == ',') {
      f.push_back(trim(cur));
      cur.clear();
    } else {
      cur += c;
    }
  }
  f.push_back(trim(cur));
  return f;
}

inline std::string at(const std::string& origin, int line, int col, const std::string& name) {
  std::ostringstream m;
  m << origin << ":" << line << ": column " << col << " (" << name << "): ";
  return m.str();
}

// "", or the message for a row whose field count is not the header's.
inline std::string ragged(const std::string& origin, int line, size_t fields, int header_line,
                          size_t header_fields) {
  if (fields == header_fields) return "";
  std::ostringstream m;
  m << origin << ":" << line << ": column " << std::min(fields, header_fields) + 1 << ": " << fields
    << " fields, but the header (line " << header_line << ") has " << header_fields;
  return m.str();
}

// The whole file as text; false when it cannot be read.
inline bool read_file(const std::string& path, std::string& text) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return false;
  std::ostringstream s;
  s << in.rdbuf();
  text = s.str();
  return true;
}

// A finite number filling the whole cell.
inline bool number(const std::string& cell, double& v) {
  errno = 0;
  char* end = nullptr;
  v = std::strtod(cell.c_str(), &end);
  return end != cell.c_str() && *end == '\0' && errno != ERANGE && std::isfinite(v);
}

}  // namespace triax::studies::csv
