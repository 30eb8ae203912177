// The figure of what a calibration's targets identify (report.json's "identifiability",
// app/studies/calibration/report/identifiability.hpp): the singular values of the
// normalised residual Jacobian at the result against the threshold above which a direction
// is pinned, and each direction's loadings on the free parameters (figures.hpp).
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "app/plots/figure_parts.hpp"
#include "app/plots/figures.hpp"

namespace triax::plots {

using namespace figure_parts;

IdentifiabilityData read_identifiability(const std::string& dir) {
  const std::filesystem::path p = std::filesystem::path(dir) / "report.json";
  std::ifstream in(p);
  if (!in) throw FigureDataError("cannot read " + p.string());
  nlohmann::json rep;
  try {
    rep = nlohmann::json::parse(in);
  } catch (const std::exception& e) {
    throw FigureDataError(p.string() + ": " + e.what());
  }
  const nlohmann::json& id = rep.value("identifiability", nlohmann::json());
  if (!id.is_object() || !id.value("valid", false))
    throw FigureDataError(p.string() + " has no identifiability (" +
                          (id.is_object() ? id.value("why", std::string("not computed"))
                                          : std::string("a calibration without sensitivity runs")) +
                          ")");
  IdentifiabilityData d;
  d.level = id.value("level", std::string());
  for (const auto& prm : id["parameters"]) {
    d.names.push_back(prm["name"].get<std::string>());
    d.verdicts.push_back(prm["verdict"].get<std::string>());
  }
  for (const auto& dir_json : id["directions"]) {
    d.singular.push_back(dir_json["singular_value"].get<double>());
    d.pinned.push_back(dir_json["pinned"].get<bool>());
    const auto& hw = dir_json["half_width_unit"];
    // pinned <=> half width sqrt(rise) / sigma < 0.5: the threshold sigma is 2 sqrt(rise).
    if (hw.is_number() && d.threshold <= 0) d.threshold = 2 * hw.get<double>() * d.singular.back();
    std::vector<double> load;
    for (const std::string& n : d.names) load.push_back(dir_json["loadings"].value(n, 0.0));
    d.loadings.push_back(load);
  }
  return d;
}

void draw_identifiability(Canvas& cv, const Rect& r, const IdentifiabilityData& d,
                          const Theme& th) {
  const float lh = cv.line_height();
  const Sizes sz(cv);
  std::string head = "what the targets identify (linearised at the result, " + d.level + " level):";
  for (size_t p = 0; p < d.names.size(); ++p)
    head += (p ? ", " : " ") + d.names[p] + " " + d.verdicts[p];
  cv.text({r.x0 + 4, r.y0}, packed(th.text), head);
  const Rect body{r.x0, r.y0 + lh * 1.5f, r.x1, r.y1};
  const size_t n = d.singular.size();
  const int cols = static_cast<int>(std::min<size_t>(n + 1, 4));
  const int rows = static_cast<int>((n + 1 + cols - 1) / cols);
  const auto cells = grid_cells(body, cols, rows, lh);

  // 1. Singular values (log10), pinned and free, and the threshold between them.
  {
    Columns store;
    const double top = n ? *std::max_element(d.singular.begin(), d.singular.end()) : 1.0;
    const double floor = std::log10(std::max(top, 1e-300)) - 8;  // a zero one drawn at the floor
    std::vector<double> xp, yp, xf, yf, ally{floor};
    for (size_t k = 0; k < n; ++k) {
      const double v = d.singular[k] > 0 ? std::max(std::log10(d.singular[k]), floor) : floor;
      (d.pinned[k] ? xp : xf).push_back(double(k + 1));
      (d.pinned[k] ? yp : yf).push_back(v);
      ally.push_back(v);
    }
    std::vector<PlotSeries> ser;
    if (!xp.empty())
      ser.push_back(
          series("pinned", store.add(xp), store.add(yp), paper_color(th), SeriesStyle::Bars));
    if (!xf.empty())
      ser.push_back(series("free", store.add(xf), store.add(yf), lab_color(th), SeriesStyle::Bars));
    if (d.threshold > 0) {
      const double t = std::log10(d.threshold);
      ally.push_back(t);
      ser.push_back(series("threshold", store.add({0.5, n + 0.5}), store.add({t, t}), key_color(th),
                           SeriesStyle::DashedLine, MarkerShape::Circle, sz.line(1.5f)));
    }
    PlotOptions o;
    o.title = "singular values of the normalised Jacobian";
    o.x_label = "direction";
    o.y_label = "log10 singular value";
    o.x_include_zero = o.y_include_zero = false;
    o.x_range = AxisRange{0.4, n + 0.6};
    o.y_range = padded(data_range(ally, false), 0.12);
    draw_plot(cv, cells[0], o, ser, nullptr, plot_theme(th));
  }
  // 2... Each direction's loadings: one bar per parameter (unit coordinates of the bounds).
  for (size_t k = 0; k < n && k + 1 < cells.size(); ++k) {
    Columns store;
    std::vector<PlotSeries> ser;
    for (size_t p = 0; p < d.names.size(); ++p)
      ser.push_back(series(d.names[p], store.add({double(p + 1)}), store.add({d.loadings[k][p]}),
                           palette_color(th, int(p)), SeriesStyle::Bars));
    PlotOptions o;
    o.title = "direction " + std::to_string(k + 1) + (d.pinned[k] ? ": pinned" : ": free") +
              ", sigma " + fmt("%.3g", d.singular[k]);
    o.x_label = "parameter";
    o.y_label = "loading";
    o.x_include_zero = false;
    o.x_range = AxisRange{0.4, d.names.size() + 0.6};
    o.y_range = AxisRange{-1.05, 1.05};
    draw_plot(cv, cells[k + 1], o, ser, nullptr, plot_theme(th));
  }
}

}  // namespace triax::plots
