// The only translation unit that includes VTK headers: converts a FrameDrawing into VTK
// actors on a vtkGenericOpenGLRenderWindow and reads the pixels back. Actors, text actors
// and renderers are pooled and reused from frame to frame; only their data changes.
#include "mot3d/viewer/renderer.hpp"

#include "gl_context.hpp"

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkCoordinate.h>
#include <vtkFloatArray.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkIdTypeArray.h>
#include <vtkLookupTable.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkRendererCollection.h>
#include <vtkScalarBarActor.h>
#include <vtkSmartPointer.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>
#include <vtkUnsignedCharArray.h>

#include <algorithm>
#include <cstring>
#include <stdexcept>

namespace mot3d::viewer {

namespace {

// One Layer's actor: its polydata is refilled every frame.
struct LayerActor {
  vtkNew<vtkPolyData> poly;
  vtkNew<vtkPoints> points;
  vtkNew<vtkFloatArray> coords;
  vtkNew<vtkUnsignedCharArray> colors;
  vtkNew<vtkIdTypeArray> connectivity;
  vtkNew<vtkCellArray> cells;
  vtkNew<vtkPolyDataMapper> mapper;
  vtkNew<vtkActor> actor;
  Layer::Kind kind = Layer::Kind::Lines;

  LayerActor() {
    coords->SetNumberOfComponents(3);
    colors->SetNumberOfComponents(3);
    colors->SetName("rgb");
    points->SetData(coords);
    poly->SetPoints(points);
    poly->GetPointData()->SetScalars(colors);
    mapper->SetInputData(poly);
    mapper->SetColorModeToDirectScalars();
    mapper->SetScalarModeToUsePointData();
    mapper->ScalarVisibilityOn();
    mapper->StaticOn();  // the input is changed by hand, never by a pipeline
    actor->SetMapper(mapper);
    auto* p = actor->GetProperty();
    p->LightingOff();  // exact colours: no shading, so tests can check pixel values
    p->SetAmbient(1.0);
    p->SetDiffuse(0.0);
    p->SetSpecular(0.0);
  }

  void set(const Layer& layer) {
    const vtkIdType n = static_cast<vtkIdType>(layer.vertex_count());
    coords->SetNumberOfTuples(n);
    std::memcpy(coords->GetPointer(0), layer.xyz.data(), sizeof(float) * 3 * n);
    colors->SetNumberOfTuples(n);
    std::memcpy(colors->GetPointer(0), layer.rgb.data(), 3 * n);
    // Refilled every frame: the cell array shares this buffer and VTK does not keep its
    // contents across a resize (an incremental fill produced garbage ids).
    connectivity->SetNumberOfTuples(n);
    vtkIdType* ids = connectivity->GetPointer(0);
    for (vtkIdType i = 0; i < n; ++i) ids[i] = i;
    const vtkIdType per_cell = layer.kind == Layer::Kind::Points ? 1 : layer.kind == Layer::Kind::Lines ? 2 : 3;
    if (n % per_cell != 0 || !cells->SetData(per_cell, connectivity))
      throw std::logic_error("renderer: layer vertex count does not match its primitive size");
    poly->SetVerts(nullptr);
    poly->SetLines(nullptr);
    poly->SetPolys(nullptr);
    if (layer.kind == Layer::Kind::Points) poly->SetVerts(cells);
    else if (layer.kind == Layer::Kind::Lines) poly->SetLines(cells);
    else poly->SetPolys(cells);
    coords->Modified();
    colors->Modified();
    connectivity->Modified();
    cells->Modified();
    poly->Modified();
    auto* p = actor->GetProperty();
    p->SetPointSize(layer.size_px);
    p->SetLineWidth(layer.size_px);
    p->SetOpacity(layer.opacity);
    actor->VisibilityOn();
  }
};

void set_text_style(vtkTextProperty* p, const Rgb& c, int font_px, bool bold) {
  p->SetFontFamilyToArial();
  p->SetFontSize(font_px);
  p->SetColor(c.r / 255.0, c.g / 255.0, c.b / 255.0);
  p->SetBold(bold);
  p->SetShadow(false);
  p->SetBackgroundOpacity(0.0);
}

// HUD text sits on a translucent backdrop of the background colour, readable over points.
void set_backdrop(vtkTextProperty* p, const Rgb& bg) {
  p->SetBackgroundColor(bg.r / 255.0, bg.g / 255.0, bg.b / 255.0);
  p->SetBackgroundOpacity(0.7);
}

void configure_camera(vtkCamera* cam, const Camera& c) {
  cam->SetParallelProjection(c.orthographic);
  cam->SetPosition(c.position.data());
  cam->SetFocalPoint(c.focal_point.data());
  cam->SetViewUp(c.view_up.data());
  cam->SetParallelScale(c.parallel_scale_m);
  cam->SetViewAngle(c.view_angle_deg);
  cam->SetClippingRange(c.near_m, c.far_m);
}

}  // namespace

struct Renderer::Impl {
  std::unique_ptr<detail::GlContext> gl;
  vtkNew<vtkGenericOpenGLRenderWindow> window;
  std::vector<vtkSmartPointer<vtkRenderer>> renderers;
  std::vector<std::unique_ptr<LayerActor>> layers;
  // Per view. Labels and HUD text have pools of their own: a text actor that changes role
  // (bold HUD line -> label) kept its old look in VTK 9.1.
  std::vector<std::vector<vtkSmartPointer<vtkTextActor>>> label_pool, hud_pool;
  vtkNew<vtkScalarBarActor> bar;
  vtkNew<vtkLookupTable> bar_lut;
  std::string bar_colormap;
  int width = 0, height = 0;

  Impl(int w, int h) : gl(detail::GlContext::create(w, h)) {
    window->SetIsDirect(1);
    window->SetSupportsOpenGL(1);
    window->SetIsCurrent(true);
    window->SetReadyForRendering(true);
    window->SetFrameBlitModeToNoBlit();  // read back from VTK's own framebuffer
    window->SetMultiSamples(0);          // 8x MSAA doubles the software render time
    window->SetPointSmoothing(false);
    window->SetLineSmoothing(false);
    window->SetPolygonSmoothing(false);
    window->SetAlphaBitPlanes(0);
    window->SetDPI(72);  // font sizes in points are then pixels
    resize(w, h);
    bar->SetLookupTable(bar_lut);
    bar->SetNumberOfLabels(6);  // 0.0, 0.2, ... 1.0
    bar->SetLabelFormat("%.1f");
    bar->UnconstrainedFontSizeOn();
    bar->DrawFrameOff();
    bar->SetBarRatio(0.3);
    bar->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
  }

  ~Impl() {
    // VTK releases its GL objects in Finalize(); the context must still exist and be current.
    try {
      gl->make_current(width, height);
      window->Finalize();
    } catch (const std::exception&) {
      // Nothing sensible to do while destroying; the context goes away next anyway.
    }
  }

  void resize(int w, int h) {
    if (w == width && h == height) return;
    gl->make_current(w, h);
    window->SetSize(w, h);
    window->SetScreenSize(w, h);
    width = w;
    height = h;
  }

  void ensure_views(std::size_t n) {
    if (renderers.size() == n) return;
    for (auto& r : renderers) window->RemoveRenderer(r);
    renderers.clear();
    label_pool.assign(n, {});
    hud_pool.assign(n, {});
    for (std::size_t i = 0; i < n; ++i) {
      auto r = vtkSmartPointer<vtkRenderer>::New();
      r->AutomaticLightCreationOff();
      r->SetUseFXAA(false);
      for (auto& l : layers) r->AddActor(l->actor);
      window->AddRenderer(r);
      renderers.push_back(r);
    }
  }

  LayerActor& layer_actor(std::size_t i) {
    while (layers.size() <= i) {
      layers.push_back(std::make_unique<LayerActor>());
      for (auto& r : renderers) r->AddActor(layers.back()->actor);
    }
    return *layers[i];
  }

  vtkTextActor* text_actor(std::vector<vtkSmartPointer<vtkTextActor>>& pool, std::size_t view, std::size_t i) {
    while (pool.size() <= i) {
      auto t = vtkSmartPointer<vtkTextActor>::New();
      renderers[view]->AddActor2D(t);
      pool.push_back(t);
    }
    pool[i]->VisibilityOn();
    return pool[i];
  }

  void set_color_bar(const std::optional<ColorBar>& cb, const Rgb& text_color) {
    for (auto& r : renderers) r->RemoveActor2D(bar);
    if (!cb || cb->view >= renderers.size()) return;
    if (bar_colormap != cb->colormap) {
      const auto& lut = Colormap::get(cb->colormap).table();
      bar_lut->SetNumberOfTableValues(256);
      for (int i = 0; i < 256; ++i) bar_lut->SetTableValue(i, lut[i].r / 255.0, lut[i].g / 255.0, lut[i].b / 255.0, 1.0);
      bar_lut->Build();
      bar_colormap = cb->colormap;
    }
    bar_lut->SetRange(cb->min, cb->max);
    bar->SetTitle(cb->title.c_str());
    set_text_style(bar->GetTitleTextProperty(), text_color, cb->font_px, true);
    set_text_style(bar->GetLabelTextProperty(), text_color, cb->font_px, false);
    bar->GetPositionCoordinate()->SetValue(0.9, 0.25);
    bar->SetWidth(0.09);
    bar->SetHeight(0.5);
    renderers[cb->view]->AddActor2D(bar);
  }

  void draw(const FrameDrawing& d) {
    resize(d.width, d.height);
    gl->make_current(width, height);
    ensure_views(d.views.size());
    // Empty layers are skipped: VTK 9.1 crashes computing the bounds of a cell-less polydata.
    std::size_t used_layers = 0;
    for (const Layer& l : d.scene.layers)
      if (l.vertex_count() > 0) layer_actor(used_layers++).set(l);
    for (std::size_t i = used_layers; i < layers.size(); ++i) layers[i]->actor->VisibilityOff();

    for (std::size_t v = 0; v < d.views.size(); ++v) {
      const View& view = d.views[v];
      vtkRenderer* r = renderers[v];
      r->SetViewport(view.viewport.x0, view.viewport.y0, view.viewport.x1, view.viewport.y1);
      r->SetBackground(d.background.r / 255.0, d.background.g / 255.0, d.background.b / 255.0);
      configure_camera(r->GetActiveCamera(), view.camera);
      std::size_t used = 0, used_hud = 0;
      const Eigen::Vector3d look = (view.camera.focal_point - view.camera.position).normalized();
      for (const Label& l : d.scene.labels) {
        if ((l.bev_only && !view.bird_eye) || (l.perspective_only && view.bird_eye)) continue;
        // A world-positioned 2D actor behind a perspective camera would be mirrored into view.
        if (!view.camera.orthographic && (l.position - view.camera.position).dot(look) < view.camera.near_m) continue;
        vtkTextActor* t = text_actor(label_pool[v], v, used++);
        t->SetInput(l.text.c_str());
        set_text_style(t->GetTextProperty(), l.color, l.font_px, false);
        t->GetTextProperty()->SetJustificationToCentered();
        t->GetTextProperty()->SetVerticalJustificationToBottom();
        t->GetPositionCoordinate()->SetCoordinateSystemToWorld();
        t->GetPositionCoordinate()->SetValue(l.position.x(), l.position.y(), l.position.z());
      }
      for (const HudText& h : d.hud) {
        if (h.view != v) continue;
        vtkTextActor* t = text_actor(hud_pool[v], v, used_hud++);
        t->SetInput(h.text.c_str());
        set_text_style(t->GetTextProperty(), h.color, h.font_px, h.bold);
        set_backdrop(t->GetTextProperty(), d.background);
        if (h.align_right) t->GetTextProperty()->SetJustificationToRight();
        else t->GetTextProperty()->SetJustificationToLeft();
        t->GetTextProperty()->SetVerticalJustificationToTop();
        t->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
        t->GetPositionCoordinate()->SetValue(h.x, 1.0 - h.y);
      }
      for (std::size_t i = used; i < label_pool[v].size(); ++i) label_pool[v][i]->VisibilityOff();
      for (std::size_t i = used_hud; i < hud_pool[v].size(); ++i) hud_pool[v][i]->VisibilityOff();
    }
    set_color_bar(d.color_bar, d.hud.empty() ? Rgb{235, 235, 235} : d.hud.front().color);
    window->Render();
  }

  Image read_back() {
    vtkNew<vtkUnsignedCharArray> px;
    if (!window->GetPixelData(0, 0, width - 1, height - 1, /*front=*/0, px, /*right=*/0))
      throw std::runtime_error("reading back the rendered pixels failed");
    Image img;
    img.width = width;
    img.height = height;
    img.rgb.resize(static_cast<std::size_t>(width) * height * 3);
    const std::size_t row = static_cast<std::size_t>(width) * 3;
    const unsigned char* src = px->GetPointer(0);
    for (int y = 0; y < height; ++y)  // GL rows are bottom-up
      std::memcpy(img.rgb.data() + y * row, src + static_cast<std::size_t>(height - 1 - y) * row, row);
    return img;
  }
};

Renderer::Renderer(int width, int height) : impl_(std::make_unique<Impl>(width, height)) {}
Renderer::~Renderer() = default;
void Renderer::draw(const FrameDrawing& drawing) { impl_->draw(drawing); }
Image Renderer::read_back() { return impl_->read_back(); }
std::string Renderer::context_description() const { return impl_->gl->description(); }

}  // namespace mot3d::viewer
