#include "app/formats/lesson_files.hpp"

#include <toml++/toml.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <system_error>

#include "app/formats/config_file.hpp"

namespace triax {

namespace fs = std::filesystem;

std::string find_lessons_dir(const std::string& dir) {
  if (!dir.empty()) return dir;
  std::vector<fs::path> candidates;
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const fs::path bin = exe.parent_path();
    candidates.push_back(bin.parent_path() / "assets" / "lessons");
    candidates.push_back(bin.parent_path().parent_path() / "assets" / "lessons");
    candidates.push_back(bin.parent_path() / "share" / "triax-studio" / "assets" / "lessons");
  }
#ifdef TRIAX_SOURCE_ASSETS
  candidates.push_back(fs::path(TRIAX_SOURCE_ASSETS) / "lessons");
#endif
  for (const auto& c : candidates)
    if (fs::is_directory(c, ec)) return c.lexically_normal().string();
  return {};
}

LessonPreset load_lesson_preset(const std::string& dir, const std::string& name) {
  LessonPreset p;
  if (dir.empty()) return p;
  const fs::path file = fs::path(dir) / (name + ".toml");
  std::error_code ec;
  if (!fs::exists(file, ec)) return p;
  p.path = file.string();
  toml::table t;
  try {
    t = toml::parse_file(p.path);
  } catch (const toml::parse_error& e) {
    std::ostringstream m;
    m << p.path << ":" << e.source().begin.line << ": " << e.description();
    throw ConfigError(m.str());
  }
  if (auto v = t["title"].value<std::string>()) p.title = *v;
  if (auto v = t["caption"].value<std::string>()) {
    // Reflowed: single line breaks join lines (the file wraps them for editing), blank
    // lines separate paragraphs.
    std::string text;
    std::istringstream in(*v);
    std::string line;
    bool blank = false;
    while (std::getline(in, line)) {
      const size_t a = line.find_first_not_of(" \t"), b = line.find_last_not_of(" \t\r");
      if (a == std::string::npos) {
        blank = !text.empty();
        continue;
      }
      if (!text.empty()) text += blank ? "\n\n" : " ";
      text += line.substr(a, b - a + 1);
      blank = false;
    }
    p.caption = text;
  }
  if (const toml::table* params = t["parameters"].as_table()) {
    for (const auto& [key, node] : *params) {
      const auto d = node.value<double>();
      if (!d) {
        throw ConfigError(p.path + ": [parameters] " + std::string(key.str()) +
                          " must be a number");
      }
      p.values.emplace_back(std::string(key.str()), *d);
    }
  }
  for (const auto& [key, node] : t) {
    const std::string k(key.str());
    if (k != "title" && k != "caption" && k != "parameters" && k != "name")
      throw ConfigError(p.path + ": unknown key '" + k +
                        "' (a preset has title, caption and [parameters])");
  }
  return p;
}

LessonParameters lesson_parameters(const LessonInfo& info, const LessonPreset& preset,
                                   const std::vector<std::string>& overrides) {
  LessonParameters p = info.defaults;
  for (const auto& [k, v] : preset.values) {
    try {
      p.set(k, v);
    } catch (const LessonError& e) {
      throw LessonError(preset.path + ": " + e.what());
    }
  }
  for (const std::string& o : overrides) {
    const size_t eq = o.find('=');
    if (eq == std::string::npos || eq == 0)
      throw LessonError("--set '" + o + "': expected key=value");
    const std::string key = o.substr(0, eq), text = o.substr(eq + 1);
    size_t used = 0;
    double v = 0;
    try {
      v = std::stod(text, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used == 0 || used != text.size())
      throw LessonError("--set " + key + "=" + text + ": the value is not a number");
    p.set(key, v);
  }
  return p;
}

void write_lesson_json(const std::string& path, const Lesson& lesson, const LessonInfo& info,
                       const LessonPreset& preset, const LessonRunInfo& run) {
  using nlohmann::json;
  json j;
  j["name"] = info.name;
  j["title"] = preset.title.empty() ? info.title : preset.title;
  j["caption"] = preset.caption;
  j["preset"] = preset.path;
  json params = json::object();
  for (const LessonParameter& p : lesson.parameters().all()) params[p.key] = p.value;
  j["parameters"] = params;
  json checks = json::array();
  bool all = true;
  auto num = [](double x) { return std::isfinite(x) ? json(x) : json(nullptr); };
  for (const LessonCheck& c : lesson.checks()) {
    checks.push_back({{"name", c.name},
                      {"measured", num(c.measured)},
                      {"expected", num(c.expected)},
                      {"tolerance", num(c.tolerance)},
                      {"relation", relation_name(c.relation)},
                      {"unit", c.unit},
                      {"note", c.note},
                      {"pass", c.pass()}});
    all = all && c.pass();
  }
  j["checks"] = checks;
  j["all_pass"] = all;
  j["completed"] = run.completed;
  j["wall_seconds"] = run.wall_seconds;
  j["steps"] = run.steps;
  j["simulated_seconds"] = run.simulated_seconds;
  if (!run.movie.empty()) j["movie"] = run.movie;
  std::ofstream f(path);
  if (!f) throw std::runtime_error("cannot write " + path);
  f << j.dump(2) << "\n";
  if (!f) throw std::runtime_error("cannot write " + path);
}

void write_lesson_csv(const std::string& path, const LessonTable& table) {
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (!f) throw std::runtime_error("cannot write " + path);
  for (size_t c = 0; c < table.columns.size(); ++c)
    std::fprintf(f, "%s%s", c ? "," : "", table.columns[c].c_str());
  std::fprintf(f, "\n");
  for (const auto& row : table.rows) {
    for (size_t c = 0; c < row.size(); ++c) std::fprintf(f, "%s%.17g", c ? "," : "", row[c]);
    std::fprintf(f, "\n");
  }
  if (std::fclose(f) != 0) throw std::runtime_error("cannot write " + path);
}

}  // namespace triax
