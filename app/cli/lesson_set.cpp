#include "app/cli/lesson_set.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <stdexcept>

namespace triax {

namespace {

std::string escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

std::string number(const nlohmann::json& v) {
  if (!v.is_number()) return "–";  // NaN is written as null
  char b[64];
  std::snprintf(b, sizeof b, "%.6g", v.get<double>());
  return b;
}

constexpr const char* kStyle = R"(<style>
body { font-family: DejaVu Sans, Verdana, sans-serif; margin: 2em auto; max-width: 1320px;
       background: #fafafa; color: #16181c; }
section { margin-bottom: 3em; }
video { width: 100%; max-width: 1280px; background: #17191f; }
.still { max-width: 420px; border: 1px solid #ccc; }
table { border-collapse: collapse; margin: 0.6em 0; }
td, th { border-bottom: 1px solid #ddd; padding: 0.25em 0.7em; text-align: left; }
td.num { text-align: right; font-variant-numeric: tabular-nums; }
.ok { color: #00823c; font-weight: bold; } .fail { color: #c81e1e; font-weight: bold; }
.note { color: #666; font-size: 90%; }
</style>
)";

}  // namespace

void write_lesson_index(const std::string& dir, const std::vector<LessonSetEntry>& entries) {
  namespace fs = std::filesystem;
  std::string h =
      "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
      "<title>Triax Studio: lessons on rolling resistance</title>\n";
  h += kStyle;
  h += "</head>\n<body>\n<h1>Lessons on rolling resistance</h1>\n"
       "<p>Five scenes run by the same engine and contact law as the triaxial test, each checked "
       "against its closed form. Made by <code>triax lesson --all --movies</code>; every file "
       "is beside this page.</p>\n<ul>\n";
  for (const LessonSetEntry& e : entries)
    h += "<li><a href=\"#" + escape(e.name) + "\">" + escape(e.name) + "</a></li>\n";
  h += "</ul>\n";
  for (const LessonSetEntry& e : entries) {
    const std::string json_rel = e.name + "/lesson.json";
    std::ifstream in(fs::path(dir) / json_rel);
    if (!in) throw std::runtime_error("cannot read " + (fs::path(dir) / json_rel).string());
    nlohmann::json j;
    try {
      in >> j;
    } catch (const std::exception& x) {
      throw std::runtime_error((fs::path(dir) / json_rel).string() + ": " + x.what());
    }
    const std::string title = j.value("title", e.name);
    h += "<section id=\"" + escape(e.name) + "\">\n<h2>" + escape(title) + "</h2>\n";
    if (!e.movie.empty())
      h += "<video controls preload=\"metadata\"" +
           (e.still.empty() ? std::string() : " poster=\"" + escape(e.still) + "\"") + " src=\"" +
           escape(e.movie) + "\"></video>\n<p><a href=\"" + escape(e.movie) + "\">" +
           escape(e.movie) + "</a></p>\n";
    if (j.contains("caption") && j["caption"].is_string() &&
        !j["caption"].get<std::string>().empty())
      h += "<p>" + escape(j["caption"].get<std::string>()) + "</p>\n";
    if (!e.captions.empty()) {
      h += "<p>What the movie says, phase by phase:</p>\n<ol class=\"captions\">\n";
      for (const std::string& c : e.captions) h += "<li>" + escape(c) + "</li>\n";
      h += "</ol>\n";
    }
    h += "<table class=\"checks\">\n<tr><th>check</th><th>measured</th><th>expected</th>"
         "<th>unit</th><th>pass</th></tr>\n";
    for (const auto& c : j.value("checks", nlohmann::json::array())) {
      const bool pass = c.value("pass", false);
      const bool at_least = c.value("relation", "") == "at_least";
      h += "<tr><td>" + escape(c.value("name", "")) + "<br><span class=\"note\">" +
           escape(c.value("note", "")) + "</span></td><td class=\"num\">" + number(c["measured"]) +
           "</td><td class=\"num\">" + (at_least ? "&ge; " : "") + number(c["expected"]) +
           "</td><td>" + escape(c.value("unit", "")) + "</td><td class=\"" +
           (pass ? "ok\">ok" : "fail\">FAIL") + "</td></tr>\n";
    }
    h += "</table>\n";
    if (!e.still.empty())
      h += "<p><img class=\"still\" src=\"" + escape(e.still) + "\" alt=\"the last frame of " +
           escape(e.name) + "\"></p>\n";
    char made[160];
    std::snprintf(made, sizeof made, "made in %.1f s; exit code %d", e.seconds, e.exit_code);
    h += "<p class=\"note\">" + std::string(made) + "; <a href=\"" + escape(json_rel) +
         "\">lesson.json</a>, <a href=\"" + escape(e.name) + "/curve.csv\">curve.csv</a></p>\n";
    h += "</section>\n";
  }
  h += "</body>\n</html>\n";
  const fs::path out = fs::path(dir) / "index.html";
  std::ofstream f(out);
  f << h;
  if (!f) throw std::runtime_error("cannot write " + out.string());
}

}  // namespace triax
