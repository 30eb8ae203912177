// Fabric (paper Figs. 8-9): contact-normal orientation as a rose (azimuth) and a
// histogram (elevation), the particle size distribution and the normal-force distribution.
#include <algorithm>
#include <cmath>
#include <numbers>

#include "app/studio/plot.hpp"
#include "app/studio/studio_app.hpp"

namespace triax::studio {

namespace {

std::vector<double> bin_centres(const Histogram& h, double scale) {
  std::vector<double> x(h.counts.size());
  const double w = h.counts.empty() ? 0 : (h.hi - h.lo) / static_cast<double>(h.counts.size());
  for (size_t i = 0; i < x.size(); ++i) x[i] = (h.lo + (static_cast<double>(i) + 0.5) * w) * scale;
  return x;
}

// Fractions of the total, so histograms of different runs compare.
std::vector<double> fractions(const Histogram& h) {
  double total = 0;
  for (double c : h.counts) total += c;
  std::vector<double> f(h.counts.size());
  for (size_t i = 0; i < f.size(); ++i) f[i] = total > 0 ? h.counts[i] / total : 0;
  return f;
}

void histogram_plot(const char* id, const Histogram& h, double x_scale, const char* x_label,
                    ImU32 color, ImVec2 size, bool fixed_x = false) {
  const auto x = bin_centres(h, x_scale);
  const auto y = fractions(h);
  PlotSeries s{"", x, y, color, SeriesStyle::Bars};
  PlotOptions o;
  o.x_label = x_label;
  o.y_label = "fraction";
  o.legend = false;
  o.x_include_zero = false;
  if (fixed_x) o.x_range = AxisRange{h.lo * x_scale, h.hi * x_scale};
  draw_plot(id, o, std::span<const PlotSeries>(&s, 1), size);
}

// Azimuth rose: contact normals are directions, so bins over 0-180 deg are mirrored.
void rose(const Histogram& h, ImVec2 size) {
  const ImVec2 p0 = ImGui::GetCursorScreenPos();
  ImGui::Dummy(size);
  ImDrawList* dl = ImGui::GetWindowDrawList();
  const ImVec2 c(p0.x + size.x * 0.5f, p0.y + size.y * 0.5f + 6);
  const float R = std::min(size.x, size.y - 20) * 0.45f;
  const ImU32 text = ImGui::GetColorU32(ImGuiCol_Text);
  dl->AddText({p0.x + 2, p0.y}, text, "azimuth of normals (x-z plane)");
  const auto f = fractions(h);
  const double fmax = f.empty() ? 1 : std::max(*std::max_element(f.begin(), f.end()), 1e-12);
  for (float ring : {0.33f, 0.66f, 1.0f})
    dl->AddCircle(c, R * ring, IM_COL32(255, 255, 255, 40), 48);
  dl->AddLine({c.x - R, c.y}, {c.x + R, c.y}, IM_COL32(255, 255, 255, 40));
  dl->AddLine({c.x, c.y - R}, {c.x, c.y + R}, IM_COL32(255, 255, 255, 40));
  const size_t n = f.size();
  const double w = n ? (h.hi - h.lo) / static_cast<double>(n) : 0;
  for (int mirror = 0; mirror < 2; ++mirror) {
    for (size_t i = 0; i < n; ++i) {
      const double a0 =
          (h.lo + static_cast<double>(i) * w + 180.0 * mirror) * std::numbers::pi / 180.0;
      const double a1 = a0 + w * std::numbers::pi / 180.0;
      const float r = static_cast<float>(R * f[i] / fmax);
      ImVec2 pts[10];
      pts[0] = c;
      for (int k = 0; k <= 8; ++k) {
        const double a = a0 + (a1 - a0) * k / 8.0;
        pts[k + 1] = ImVec2(c.x + r * static_cast<float>(std::cos(a)),
                            c.y - r * static_cast<float>(std::sin(a)));
      }
      dl->AddConvexPolyFilled(pts, 10, palette_color(0, 200));
    }
  }
  dl->AddText({c.x + R + 2, c.y - 7}, text, "x");
  dl->AddText({c.x - 3, c.y - R - 14}, text, "z");
}

}  // namespace

void draw_fabric_panel(StudioApp& app, ImVec2 pos, ImVec2 size) {
  place_window(pos, size);
  if (!ImGui::Begin("Fabric", nullptr, kTiledWindow)) {
    ImGui::End();
    return;
  }
  const Fabric* f = app.view_fabric();
  if (!f) {
    ImGui::TextDisabled("No fabric yet: it appears once the sample exists.");
    ImGui::End();
    return;
  }
  if (ImGui::BeginTabBar("fabric")) {
    if (ImGui::BeginTabItem("Orientation")) {
      const ImVec2 a = ImGui::GetContentRegionAvail();
      const float w = a.x * 0.42f;
      rose(f->azimuth, ImVec2(w, a.y));
      ImGui::SameLine();
      histogram_plot("elev", f->elevation, 1, "elevation from x-z plane [deg]",
                     palette_color(2, 220), ImVec2(0, a.y), true);
      ImGui::EndTabItem();
    }
    if (ImGui::BeginTabItem("Sizes")) {
      histogram_plot("radius", f->radius, 1e3, "radius [mm]", palette_color(1, 220), ImVec2(0, 0));
      ImGui::EndTabItem();
    }
    if (ImGui::BeginTabItem("Normal forces")) {
      histogram_plot("fn", f->normal_force, 1, "normal force / mean", palette_color(5, 220),
                     ImVec2(0, 0));
      ImGui::EndTabItem();
    }
    ImGui::EndTabBar();
  }
  ImGui::End();
}

}  // namespace triax::studio
