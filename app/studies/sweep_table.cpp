#include "app/studies/sweep_table.hpp"

#include <toml++/toml.h>
#include <algorithm>
#include <charconv>
#include <cinttypes>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>

namespace triax::studies {

namespace {

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return {};
  const auto e = s.find_last_not_of(" \t\r");
  return s.substr(b, e - b + 1);
}

// Splits one CSV line: commas inside [ ] or "quotes" do not split; quotes are kept when
// the cell is a TOML string ("paper"), dropped around anything else ("[1, 2, 3]").
std::vector<std::string> split_csv(const std::string& line, const std::string& where) {
  std::vector<std::string> out;
  std::string cur;
  int depth = 0;
  bool quoted = false;
  for (char c : line) {
    if (c == '"') quoted = !quoted;
    if (!quoted && c == '[') ++depth;
    if (!quoted && c == ']') --depth;
    if (c == ',' && depth == 0 && !quoted) {
      out.push_back(trim(cur));
      cur.clear();
      continue;
    }
    cur += c;
  }
  if (quoted) throw TableError(where + ": unterminated quote");
  if (depth != 0) throw TableError(where + ": unbalanced [ ]");
  out.push_back(trim(cur));
  for (std::string& s : out)
    if (s.size() >= 2 && s.front() == '"' && s.back() == '"') {
      const std::string inner = s.substr(1, s.size() - 2);
      if (!inner.empty() &&
          (inner.front() == '[' || std::isdigit(static_cast<unsigned char>(inner.front())) ||
           inner.front() == '-' || inner.front() == '.'))
        s = inner;
    }
  return out;
}

bool known_key(const std::string& key) {
  static const std::vector<std::string> keys = config_keys();
  return std::find(keys.begin(), keys.end(), key) != keys.end();
}

void check_header(const SweepTable& t, const std::string& where_line) {
  if (t.keys.empty()) throw TableError(t.origin + ": no columns");
  for (size_t c = 0; c < t.keys.size(); ++c) {
    const std::string& key = t.keys[c];
    const std::string where = where_line + ", column " + std::to_string(c + 1) + " '" + key + "'";
    if (key.empty()) throw TableError(where + ": empty key");
    for (size_t d = 0; d < c; ++d)
      if (t.keys[d] == key)
        throw TableError(where + ": key repeated (also column " + std::to_string(d + 1) + ")");
    if (!known_key(key)) {
      // The config parser's message suggests the nearest valid key.
      try {
        parse_config("", "<table>", {key + "=0"});
      } catch (const ConfigError& e) {
        throw TableError(where + ": " + e.what());
      }
      throw TableError(where + ": unknown key");
    }
  }
}

std::string row_where(const SweepTable& t, size_t r) {
  std::string w = t.origin + " row " + std::to_string(r);
  if (r < t.lines.size() && t.lines[r] > 0) w += " (line " + std::to_string(t.lines[r]) + ")";
  return w;
}

std::string format_double(double v) {
  char b[64];
  const auto res = std::to_chars(b, b + sizeof b, v);  // shortest text that reads back
  std::string s(b, res.ptr);
  if (s.find_first_of(".eEn") == std::string::npos) s += ".0";
  return s;
}

// A TOML value as --set text.
std::string value_text(const toml::node& n, const std::string& where) {
  if (auto v = n.as_floating_point()) return format_double(v->get());
  if (auto v = n.as_integer()) return std::to_string(v->get());
  if (auto v = n.as_boolean()) return v->get() ? "true" : "false";
  if (auto v = n.as_string()) {
    std::ostringstream os;
    os << *v;  // quoted and escaped as TOML
    return os.str();
  }
  if (auto a = n.as_array()) {
    std::string s = "[";
    for (size_t k = 0; k < a->size(); ++k) {
      if (k) s += ",";
      s += value_text(*a->get(k), where);
    }
    return s + "]";
  }
  throw TableError(where +
                   ": unsupported value (expected a number, a boolean, a string or a list)");
}

bool is_array_key(const std::string& key) {
  static const std::map<std::string, bool> kinds = [] {
    std::map<std::string, bool> m;
    for (const ConfigEntry& e : config_entries(TriaxConfig{}))
      m[e.key] = std::holds_alternative<std::array<double, 3>>(e.value);
    return m;
  }();
  const auto it = kinds.find(key);
  return it != kinds.end() && it->second;
}

struct GridKey {
  std::string key;
  std::vector<std::string> values;
  int line = 0;
};

void collect(const toml::table& t, const std::string& prefix, const std::string& origin,
             std::vector<GridKey>& out) {
  for (const auto& [k, node] : t) {
    const std::string key =
        prefix.empty() ? std::string(k.str()) : prefix + "." + std::string(k.str());
    const int line = static_cast<int>(node.source().begin.line);
    const std::string where = origin + " line " + std::to_string(line) + " '" + key + "'";
    if (const toml::table* sub = node.as_table()) {
      collect(*sub, key, origin, out);
      continue;
    }
    GridKey g{key, {}, line};
    const toml::array* a = node.as_array();
    const bool list = a && !(is_array_key(key) && !a->empty() && !a->get(0)->is_array());
    if (list) {
      if (a->empty()) throw TableError(where + ": empty list");
      for (size_t i = 0; i < a->size(); ++i) g.values.push_back(value_text(*a->get(i), where));
    } else {
      g.values.push_back(value_text(node, where));
    }
    out.push_back(std::move(g));
  }
}

}  // namespace

SweepTable parse_sweep_csv(const std::string& text, const std::string& origin) {
  SweepTable t;
  t.origin = origin;
  std::istringstream in(text);
  std::string line;
  int line_no = 0;
  bool header = false;
  while (std::getline(in, line)) {
    ++line_no;
    const std::string s = trim(line);
    if (s.empty() || s[0] == '#') continue;
    const std::string where = origin + " line " + std::to_string(line_no);
    std::vector<std::string> cells = split_csv(s, where);
    if (!header) {
      t.keys = cells;
      check_header(t, origin + " line " + std::to_string(line_no));
      header = true;
      continue;
    }
    const size_t r = t.values.size();
    t.lines.push_back(line_no);
    if (cells.size() != t.keys.size())
      throw TableError(row_where(t, r) + ": " + std::to_string(cells.size()) +
                       (cells.size() == 1 ? " value" : " values") + " for " +
                       std::to_string(t.keys.size()) + " columns (" +
                       (cells.size() < t.keys.size()
                            ? "column " + std::to_string(cells.size() + 1) + " '" +
                                  t.keys[cells.size()] + "' missing"
                            : "extra values from column " + std::to_string(t.keys.size() + 1)) +
                       ")");
    for (size_t c = 0; c < cells.size(); ++c)
      if (cells[c].empty())
        throw TableError(row_where(t, r) + ", column " + std::to_string(c + 1) + " '" + t.keys[c] +
                         "': empty value");
    t.values.push_back(std::move(cells));
  }
  if (!header) throw TableError(origin + ": empty table (expected a header of config keys)");
  if (t.values.empty()) throw TableError(origin + ": no rows after the header");
  return t;
}

SweepTable parse_sweep_grid(const std::string& toml_text, const std::string& origin) {
  toml::table root;
  try {
    root = toml::parse(std::string_view(toml_text), std::string_view(origin));
  } catch (const toml::parse_error& e) {
    throw TableError("malformed TOML in " + origin + " at line " +
                     std::to_string(e.source().begin.line) + ": " + std::string(e.description()));
  }
  std::vector<GridKey> keys;
  collect(root, "", origin, keys);
  std::stable_sort(keys.begin(), keys.end(),
                   [](const GridKey& a, const GridKey& b) { return a.line < b.line; });
  SweepTable t;
  t.origin = origin;
  for (const GridKey& g : keys) t.keys.push_back(g.key);
  check_header(t, origin);
  size_t n = 1;
  for (const GridKey& g : keys) {
    n *= g.values.size();
    if (n > 1000000) throw TableError(origin + ": the grid has more than 1,000,000 rows");
  }
  // Row r: the first key varies slowest (nested loops in file order).
  for (size_t r = 0; r < n; ++r) {
    std::vector<std::string> row(keys.size());
    size_t rest = r;
    for (size_t c = keys.size(); c-- > 0;) {
      row[c] = keys[c].values[rest % keys[c].values.size()];
      rest /= keys[c].values.size();
    }
    t.values.push_back(std::move(row));
    t.lines.push_back(0);
  }
  return t;
}

SweepTable load_sweep_table(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw TableError("cannot read sweep table '" + path + "'");
  std::ostringstream text;
  text << in.rdbuf();
  const bool grid = path.size() > 5 && path.substr(path.size() - 5) == ".toml";
  return grid ? parse_sweep_grid(text.str(), path) : parse_sweep_csv(text.str(), path);
}

namespace {
template <class Load>
std::vector<SweepRow> build_rows(const Load& load, const SweepTable& table);
}

std::vector<SweepRow> build_sweep_rows(const std::string& base_path,
                                       const std::vector<std::string>& base_sets,
                                       const SweepTable& table) {
  auto load = [&](const std::vector<std::string>& extra) {
    std::vector<std::string> sets = base_sets;
    sets.insert(sets.end(), extra.begin(), extra.end());
    return base_path.empty() ? parse_config("", "<defaults>", sets)
                             : load_config_file(base_path, sets);
  };
  return build_rows(load, table);
}

std::vector<SweepRow> build_sweep_rows(const TriaxConfig& base, const SweepTable& table) {
  const std::string text = to_toml(base);
  auto load = [&](const std::vector<std::string>& extra) {
    return parse_config(text, "<base config>", extra);
  };
  return build_rows(load, table);
}

namespace {
template <class Load>
std::vector<SweepRow> build_rows(const Load& load, const SweepTable& table) {
  load({});  // the base itself (its own error, without a row)
  std::vector<SweepRow> rows;
  // Cells repeat across a grid's rows: check each distinct (column, value) once.
  std::vector<std::map<std::string, bool>> checked(table.keys.size());
  for (size_t r = 0; r < table.values.size(); ++r) {
    SweepRow row;
    row.index = static_cast<int>(r);
    for (size_t c = 0; c < table.keys.size(); ++c) {
      const std::string set = table.keys[c] + "=" + table.values[r][c];
      if (!checked[c].count(table.values[r][c])) {
        try {
          load({set});
        } catch (const ConfigError& e) {
          throw TableError(row_where(table, r) + ", column " + std::to_string(c + 1) + " '" +
                           table.keys[c] + "': " + e.what());
        }
        checked[c][table.values[r][c]] = true;
      }
      row.sets.push_back(set);
    }
    try {
      row.config = load(row.sets);
    } catch (const ConfigError& e) {
      std::string cols;
      for (size_t c = 0; c < table.keys.size(); ++c) cols += (c ? ", " : "") + table.keys[c];
      throw TableError(row_where(table, r) + " (columns " + cols + " together): " + e.what());
    }
    rows.push_back(std::move(row));
  }
  return rows;
}
}  // namespace

std::string row_dir_name(int index) {
  char b[32];
  std::snprintf(b, sizeof b, "row_%04d", index);
  return b;
}

}  // namespace triax::studies
