// Plot -> vtkChartXY: lines or grouped bars, axis titles with units, legend, fonts and
// line widths given in points. Publication look: white background, black axes, light grid.
#include "chart.hpp"

#include <vtkAxis.h>
#include <vtkBrush.h>
#include <vtkChartLegend.h>
#include <vtkDoubleArray.h>
#include <vtkNew.h>
#include <vtkPen.h>
#include <vtkPlot.h>
#include <vtkStringArray.h>
#include <vtkTable.h>
#include <vtkTextProperty.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace mot3d::viewer {

namespace {

void font(vtkTextProperty* p, const Plot& plot, double size_px, bool bold = false) {
  if (plot.serif) p->SetFontFamilyToTimes();
  else p->SetFontFamilyToArial();
  p->SetFontSize(std::max(1, static_cast<int>(std::lround(size_px))));
  p->SetColor(0, 0, 0);
  p->SetBold(bold);
  p->SetShadow(false);
}

void style_axis(vtkAxis* a, const Plot& plot, const std::string& title, double k) {
  a->SetTitle(title);
  font(a->GetTitleProperties(), plot, plot.font_pt * k);
  font(a->GetLabelProperties(), plot, plot.font_pt * k);
  a->GetPen()->SetColor(0, 0, 0);
  a->GetPen()->SetWidth(static_cast<float>(0.6 * k));
  a->GetGridPen()->SetColor(220, 220, 220);
  a->GetGridPen()->SetWidth(static_cast<float>(0.4 * k));
}

}  // namespace

vtkSmartPointer<vtkChartXY> make_chart(const Plot& plot, double k, double width_px, double height_px) {
  auto chart = vtkSmartPointer<vtkChartXY>::New();
  chart->SetTitle(plot.title);
  font(chart->GetTitleProperties(), plot, (plot.font_pt + 1) * k, true);
  chart->GetBackgroundBrush()->SetColor(255, 255, 255, 255);
  style_axis(chart->GetAxis(vtkAxis::BOTTOM), plot, plot.x_label, k);
  style_axis(chart->GetAxis(vtkAxis::LEFT), plot, plot.y_label, k);
  chart->SetBarWidthFraction(0.8f);
  for (const PlotSeries& s : plot.series) {
    if (s.x.size() != s.y.size()) throw std::invalid_argument("plot '" + plot.title + "': series '" + s.name +
                                                              "' has different x and y lengths");
    vtkNew<vtkTable> t;
    vtkNew<vtkDoubleArray> x, y;
    x->SetName("x");
    y->SetName(s.name.c_str());
    for (std::size_t i = 0; i < s.x.size(); ++i) {
      if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) continue;  // e.g. MOTP where nothing matched
      x->InsertNextValue(s.x[i]);
      y->InsertNextValue(s.y[i]);
    }
    t->AddColumn(x);
    t->AddColumn(y);
    vtkPlot* p = chart->AddPlot(plot.kind == Plot::Kind::Bars ? vtkChart::BAR : vtkChart::LINE);
    p->SetInputData(t, 0, 1);
    p->SetLabel(s.name);
    p->SetColor(s.color.r, s.color.g, s.color.b, 255);
    if (plot.kind == Plot::Kind::Lines) {
      p->SetWidth(static_cast<float>(plot.line_pt * k));
      if (s.dashed) p->GetPen()->SetLineType(vtkPen::DASH_LINE);
    } else {
      p->GetPen()->SetColor(s.color.r, s.color.g, s.color.b);
    }
  }
  if (!plot.x_categories.empty()) {
    vtkNew<vtkDoubleArray> pos;
    vtkNew<vtkStringArray> names;
    for (std::size_t i = 0; i < plot.x_categories.size(); ++i) {
      pos->InsertNextValue(static_cast<double>(i));
      names->InsertNextValue(plot.x_categories[i]);
    }
    vtkAxis* a = chart->GetAxis(vtkAxis::BOTTOM);
    a->SetCustomTickPositions(pos, names);
    a->SetGridVisible(false);
    if (plot.x_categories.size() > 6) a->GetLabelProperties()->SetOrientation(90);
    a->SetBehavior(vtkAxis::FIXED);
    a->SetRange(-0.6, static_cast<double>(plot.x_categories.size()) - 0.4);
  }
  if (plot.x_range) {
    chart->GetAxis(vtkAxis::BOTTOM)->SetBehavior(vtkAxis::FIXED);
    chart->GetAxis(vtkAxis::BOTTOM)->SetRange(plot.x_range->first, plot.x_range->second);
  }
  if (plot.y_range) {
    chart->GetAxis(vtkAxis::LEFT)->SetBehavior(vtkAxis::FIXED);
    chart->GetAxis(vtkAxis::LEFT)->SetRange(plot.y_range->first, plot.y_range->second);
  }
  chart->SetShowLegend(plot.legend && !plot.series.empty());
  vtkChartLegend* legend = chart->GetLegend();
  font(legend->GetLabelProperties(), plot, plot.font_pt * k);
  legend->GetBrush()->SetColor(255, 255, 255, 255);
  legend->GetPen()->SetColor(160, 160, 160);
  // The legend's box as a share of the plot area, estimated from the font (a line per
  // series, a line sample and the longest name across) and the area left by the axes, title
  // and tick labels (about 5 font heights across, 6 down).
  const double font_px = plot.font_pt * k;
  std::size_t longest = 0;
  for (const PlotSeries& s : plot.series) longest = std::max(longest, s.name.size());
  const double area_w = std::max(1.0, width_px - 5 * font_px), area_h = std::max(1.0, height_px - 6 * font_px);
  const double box_w = std::min(1.0, (0.55 * static_cast<double>(longest) + 3.5) * font_px / area_w);
  const double box_h = std::min(1.0, (1.3 * static_cast<double>(plot.series.size()) + 1.0) * font_px / area_h);
  const LegendCorner corner = legend_corner(plot, box_w, box_h);
  const bool outside = corner == LegendCorner::Outside;
  legend->SetInline(!outside);  // not inline: the chart narrows its plot area for the legend
  const bool right = outside || corner == LegendCorner::TopRight || corner == LegendCorner::BottomRight;
  const bool top = outside || corner == LegendCorner::TopRight || corner == LegendCorner::TopLeft;
  legend->SetHorizontalAlignment(right ? vtkChartLegend::RIGHT : vtkChartLegend::LEFT);
  legend->SetVerticalAlignment(top ? vtkChartLegend::TOP : vtkChartLegend::BOTTOM);
  return chart;
}

}  // namespace mot3d::viewer
