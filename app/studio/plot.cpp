#include "app/studio/plot.hpp"

#include <algorithm>
#include <cstdio>

#include "app/plots/imgui_canvas.hpp"

namespace triax::studio {

PlotHover draw_plot(const char* id, const PlotOptions& opt, std::span<const PlotSeries> series,
                    ImVec2 size) {
  ImGui::PushID(id);
  const ImVec2 avail = ImGui::GetContentRegionAvail();
  if (size.x <= 0) size.x = avail.x;
  if (size.y <= 0) size.y = avail.y;
  size.x = std::max(size.x, 120.0f);
  size.y = std::max(size.y, 90.0f);
  const ImVec2 p0 = ImGui::GetCursorScreenPos();
  ImGui::InvisibleButton("plot", size);
  const bool hovered = ImGui::IsItemHovered();
  plots::ImDrawListCanvas canvas(ImGui::GetWindowDrawList());
  const ImVec2 m = ImGui::GetIO().MousePos;
  const plots::Pt mouse{m.x, m.y};
  plots::PlotTheme theme;
  theme.text = ImGui::GetColorU32(ImGuiCol_Text);
  const PlotHover hover = plots::draw_plot(canvas, {p0.x, p0.y, p0.x + size.x, p0.y + size.y}, opt,
                                           series, hovered ? &mouse : nullptr, theme);
  // Hover read-out: the nearest point's series and coordinates.
  if (hover.active) {
    char buf[160];
    std::snprintf(buf, sizeof buf, "%s\n%s: %.4g\n%s: %.4g", hover.series.c_str(),
                  opt.x_label.c_str(), hover.x, opt.y_label.c_str(), hover.y);
    ImGui::SetTooltip("%s", buf);
  }
  ImGui::PopID();
  return hover;
}

}  // namespace triax::studio
