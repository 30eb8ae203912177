// Fabric (paper Figs. 8-9): contact-normal orientation as a rose (azimuth) and a
// histogram (elevation), the particle size distribution and the normal-force distribution.
#include <algorithm>
#include <cmath>
#include <numbers>

#include "app/plots/figures.hpp"
#include "app/plots/imgui_canvas.hpp"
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

// Azimuth rose (the shared plot library's, as in `triax plot --what fabric`).
void rose(const Histogram& h, ImVec2 size) {
  const ImVec2 p0 = ImGui::GetCursorScreenPos();
  ImGui::Dummy(size);
  plots::ImDrawListCanvas canvas(ImGui::GetWindowDrawList());
  const plots::RoseSeries s{&h, palette_color(0, 200), ""};
  plots::PlotTheme theme;
  theme.text = ImGui::GetColorU32(ImGuiCol_Text);
  plots::draw_rose(canvas, {p0.x, p0.y, p0.x + size.x, p0.y + size.y},
                   std::span<const plots::RoseSeries>(&s, 1), "azimuth of normals (x-z plane)",
                   theme);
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
