// Macro parameters and run comparison: the current (or replayed) run, the kept runs (shown
// or hidden on the plots, renamed, removed) and the paper's Table 3 and the Labenne lab
// tests at the same sigma3, side by side.
#include <imgui.h>
#include <imgui_stdlib.h>

#include <cmath>
#include <cstdio>

#include "app/studio/plot.hpp"
#include "app/studio/studio_app.hpp"

namespace triax::studio {

namespace {

void cell(const char* fmt, double v) {
  ImGui::TableNextColumn();
  if (std::isfinite(v))
    ImGui::Text(fmt, v);
  else
    ImGui::TextDisabled("-");
}

void macro_cells(const MacroParameters& m) {
  cell("%.1f", m.young_modulus / 1e6);
  cell("%.3f", m.poisson_ratio);
  cell("%.2f", m.peak_friction_deg);
  cell("%.2f", m.dilatancy_deg);
  cell("%.1f", m.peak_deviator / 1e3);
  cell("%.2f", m.axial_strain_at_peak * 100);
}

void reference_row(const ReferenceSet& set, double sigma3) {
  bool exact = false;
  const auto r = set.at(sigma3 / 1e3, &exact);
  if (!r) return;
  ImGui::TableNextRow();
  ImGui::TableNextColumn();
  ImGui::TextColored({0.7f, 0.8f, 0.7f, 1}, "%s%s", set.name.c_str(), exact ? "" : " (interp.)");
  cell("%.0f", r->sigma3_kpa);
  ImGui::TableNextColumn();
  ImGui::TextDisabled("-");
  cell("%.1f", r->young_mpa);
  cell("%.3f", r->poisson);
  cell("%.2f", r->phi_deg);
  cell("%.2f", r->psi_deg);
  cell("%.1f", peak_deviator_from_phi(r->phi_deg, r->sigma3_kpa * 1e3) / 1e3);
  ImGui::TableNextColumn();
  ImGui::TextDisabled("-");
}

}  // namespace

void draw_runs_panel(StudioApp& app) {
  const ImGuiTableFlags flags = ImGuiTableFlags_RowBg | ImGuiTableFlags_BordersInnerV |
                                ImGuiTableFlags_ScrollY | ImGuiTableFlags_SizingStretchProp;
  const float table_h = ImGui::GetContentRegionAvail().y;
  if (ImGui::BeginTable("macro", 9, flags, ImVec2(0, table_h))) {
    ImGui::TableSetupScrollFreeze(0, 1);
    ImGui::TableSetupColumn("run", ImGuiTableColumnFlags_WidthStretch, 2.0f);
    for (const char* h :
         {"s3 kPa", "beta", "E MPa", "nu", "phi deg", "psi deg", "q pk kPa", "e1 pk %"})
      ImGui::TableSetupColumn(h);
    ImGui::TableHeadersRow();

    const double s3 = app.view_sigma3();
    ImGui::TableNextRow();
    ImGui::TableNextColumn();
    ImGui::TextColored({1, 1, 1, 1}, "%s", app.replay ? "replay" : "current run");
    cell("%.0f", s3 / 1e3);
    cell("%.3f", app.replay ? NAN : app.live.config.material.beta);
    macro_cells(app.view_macro());

    int remove = -1;
    for (size_t i = 0; i < app.kept.size(); ++i) {
      KeptRun& k = app.kept[i];
      ImGui::PushID(static_cast<int>(i));
      ImGui::TableNextRow();
      ImGui::TableNextColumn();
      ImGui::PushStyleColor(ImGuiCol_CheckMark,
                            ImGui::ColorConvertU32ToFloat4(palette_color(k.color)));
      ImGui::Checkbox("##vis", &k.visible);
      ImGui::PopStyleColor();
      if (ImGui::IsItemHovered()) ImGui::SetTooltip("show on the plots");
      ImGui::SameLine();
      ImGui::TextColored(ImGui::ColorConvertU32ToFloat4(palette_color(k.color)), "%s",
                         k.name.c_str());
      if (i == 0 && app.open_kept_menu) {  // scripted "open-dialog kept": as a right-click
        ImGui::OpenPopup("ctx");
        app.open_kept_menu = false;
      }
      if (ImGui::BeginPopupContextItem("ctx")) {
        if (app.close_menus) ImGui::CloseCurrentPopup();
        ImGui::SetNextItemWidth(220);
        ImGui::InputText("name", &k.name);
        if (ImGui::Button("Remove")) remove = static_cast<int>(i);
        ImGui::EndPopup();
      }
      if (ImGui::IsItemHovered()) ImGui::SetTooltip("right-click: rename or remove");
      cell("%.0f", k.config.test.sigma3 / 1e3);
      cell("%.3f", k.config.material.beta);
      macro_cells(k.macro);
      ImGui::PopID();
    }
    if (remove >= 0) app.kept.erase(app.kept.begin() + remove);
    app.close_menus = false;
    reference_row(app.paper, s3);
    reference_row(app.lab, s3);
    ImGui::EndTable();
  }
}

}  // namespace triax::studio
