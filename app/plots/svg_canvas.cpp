#include "app/plots/svg_canvas.hpp"

#include <cfloat>
#include <cmath>
#include <cstdio>

namespace triax::plots {

namespace {

std::string num(float v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.2f", static_cast<double>(v));
  std::string s(b);
  while (!s.empty() && s.back() == '0') s.pop_back();
  if (!s.empty() && s.back() == '.') s.pop_back();
  if (s == "-0") s = "0";
  return s;
}

// fill="#rrggbb" fill-opacity (or stroke) for a packed colour.
std::string paint(const char* what, Color c) {
  char b[96];
  std::snprintf(b, sizeof b, "%s=\"#%02x%02x%02x\"", what, red_of(c), green_of(c), blue_of(c));
  std::string s(b);
  if (alpha_of(c) != 255) {
    std::snprintf(b, sizeof b, " %s-opacity=\"%.3g\"", what, alpha_of(c) / 255.0);
    s += b;
  }
  return s;
}

std::string stroke(Color c, float thickness) {
  return paint("stroke", c) + " stroke-width=\"" + num(thickness) + "\"";
}

}  // namespace

std::string xml_escape(std::string_view s) {
  std::string o;
  o.reserve(s.size());
  for (char ch : s) {
    switch (ch) {
      case '&':
        o += "&amp;";
        break;
      case '<':
        o += "&lt;";
        break;
      case '>':
        o += "&gt;";
        break;
      case '"':
        o += "&quot;";
        break;
      default:
        if (static_cast<unsigned char>(ch) >= 0x20 || ch == '\t') o += ch;
    }
  }
  return o;
}

SvgCanvas::SvgCanvas(int width, int height, ImFont* font, float font_size, std::string family)
    : width_(width), height_(height), font_(font), size_(font_size), family_(std::move(family)) {}

void SvgCanvas::indent() {
  body_.append(static_cast<size_t>(2 * depth_), ' ');
}

// "x,y x,y ...", the value of a points attribute.
void SvgCanvas::append_points(std::span<const Pt> pts) {
  for (size_t i = 0; i < pts.size(); ++i) {
    if (i) body_ += ' ';
    body_ += num(pts[i].x) + "," + num(pts[i].y);
  }
}

void SvgCanvas::line(Pt a, Pt b, Color c, float thickness) {
  indent();
  body_ += "<line x1=\"" + num(a.x) + "\" y1=\"" + num(a.y) + "\" x2=\"" + num(b.x) + "\" y2=\"" +
           num(b.y) + "\" " + stroke(c, thickness) + "/>\n";
}

void SvgCanvas::polyline(std::span<const Pt> pts, Color c, float thickness, bool dashed) {
  if (pts.size() < 2) return;
  indent();
  body_ += "<polyline fill=\"none\" " + stroke(c, thickness) + " stroke-linejoin=\"round\"" +
           (dashed ? " stroke-dasharray=\"6 4\"" : "") + " points=\"";
  append_points(pts);
  body_ += "\"/>\n";
}

void SvgCanvas::rect_filled(Pt a, Pt b, Color c) {
  indent();
  body_ += "<rect x=\"" + num(std::min(a.x, b.x)) + "\" y=\"" + num(std::min(a.y, b.y)) +
           "\" width=\"" + num(std::abs(b.x - a.x)) + "\" height=\"" + num(std::abs(b.y - a.y)) +
           "\" " + paint("fill", c) + "/>\n";
}

void SvgCanvas::rect(Pt a, Pt b, Color c, float thickness) {
  indent();
  body_ += "<rect x=\"" + num(std::min(a.x, b.x)) + "\" y=\"" + num(std::min(a.y, b.y)) +
           "\" width=\"" + num(std::abs(b.x - a.x)) + "\" height=\"" + num(std::abs(b.y - a.y)) +
           "\" fill=\"none\" " + stroke(c, thickness) + "/>\n";
}

void SvgCanvas::circle(Pt centre, float r, Color c, int, float thickness) {
  indent();
  body_ += "<circle cx=\"" + num(centre.x) + "\" cy=\"" + num(centre.y) + "\" r=\"" + num(r) +
           "\" fill=\"none\" " + stroke(c, thickness) + "/>\n";
}

void SvgCanvas::convex_polygon_filled(std::span<const Pt> pts, Color c) {
  if (pts.size() < 3) return;
  indent();
  body_ += "<polygon " + paint("fill", c) + " points=\"";
  append_points(pts);
  body_ += "\"/>\n";
}

void SvgCanvas::marker(Pt p, MarkerShape m, float r, Color c) {
  switch (m) {
    case MarkerShape::Circle:
      indent();
      body_ += "<circle cx=\"" + num(p.x) + "\" cy=\"" + num(p.y) + "\" r=\"" + num(r) + "\" " +
               paint("fill", c) + "/>\n";
      break;
    case MarkerShape::Square:
      rect_filled({p.x - r, p.y - r}, {p.x + r, p.y + r}, c);
      break;
    case MarkerShape::Diamond: {
      const Pt q[] = {{p.x, p.y - r * 1.3f},
                      {p.x + r * 1.3f, p.y},
                      {p.x, p.y + r * 1.3f},
                      {p.x - r * 1.3f, p.y}};
      convex_polygon_filled(q, c);
      break;
    }
    case MarkerShape::Triangle: {
      const Pt q[] = {{p.x, p.y - r * 1.3f},
                      {p.x + r * 1.2f, p.y + r * 0.8f},
                      {p.x - r * 1.2f, p.y + r * 0.8f}};
      convex_polygon_filled(q, c);
      break;
    }
  }
}

void SvgCanvas::text(Pt p, Color c, std::string_view s) {
  indent();
  const float ascent = font_ ? font_->Ascent * (size_ / font_->FontSize) : size_ * 0.8f;
  body_ += "<text x=\"" + num(p.x) + "\" y=\"" + num(p.y + ascent) + "\" " + paint("fill", c) +
           ">" + xml_escape(s) + "</text>\n";
}

void SvgCanvas::text_vertical(Pt centre, Color c, std::string_view s) {
  indent();
  body_ += "<text x=\"" + num(centre.x) + "\" y=\"" + num(centre.y) +
           "\" text-anchor=\"middle\" dominant-baseline=\"central\" transform=\"rotate(-90 " +
           num(centre.x) + " " + num(centre.y) + ")\" " + paint("fill", c) + ">" + xml_escape(s) +
           "</text>\n";
}

Pt SvgCanvas::text_size(std::string_view s) const {
  if (!font_) return {0.55f * size_ * static_cast<float>(s.size()), size_};
  const ImVec2 t = font_->CalcTextSizeA(size_, FLT_MAX, 0.0f, s.data(), s.data() + s.size());
  return {std::floor(t.x + 0.95f), t.y};
}

void SvgCanvas::push_clip(Pt a, Pt b) {
  const int id = ++clip_id_;
  indent();
  body_ += "<clipPath id=\"clip" + std::to_string(id) + "\"><rect x=\"" + num(a.x) + "\" y=\"" +
           num(a.y) + "\" width=\"" + num(b.x - a.x) + "\" height=\"" + num(b.y - a.y) +
           "\"/></clipPath>\n";
  indent();
  body_ += "<g clip-path=\"url(#clip" + std::to_string(id) + ")\">\n";
  ++depth_;
  open_.push_back(1);
}

void SvgCanvas::pop_clip() {
  if (open_.empty()) return;
  open_.pop_back();
  --depth_;
  indent();
  body_ += "</g>\n";
}

void SvgCanvas::begin_group(std::string_view kind, std::string_view label) {
  indent();
  body_ += "<g class=\"" + xml_escape(kind) + "\"";
  if (!label.empty()) body_ += " data-label=\"" + xml_escape(label) + "\"";
  body_ += ">\n";
  ++depth_;
  open_.push_back(0);
}

void SvgCanvas::end_group() {
  pop_clip();
}

std::string SvgCanvas::finish() {
  while (!open_.empty()) pop_clip();
  std::string doc = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  doc += "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + std::to_string(width_) +
         "\" height=\"" + std::to_string(height_) + "\" viewBox=\"0 0 " + std::to_string(width_) +
         " " + std::to_string(height_) + "\" font-family=\"" + xml_escape(family_) +
         "\" font-size=\"" + num(size_) + "\">\n";
  doc += body_;
  doc += "</svg>\n";
  return doc;
}

}  // namespace triax::plots
