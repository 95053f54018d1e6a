// Converts a FrameDrawing (or a Page of panels) into VTK actors on a
// vtkGenericOpenGLRenderWindow, reads the pixels back and exports vector files with VTK's
// GL2PS exporter. Actors, text actors and renderers are pooled and reused from frame to
// frame; only their data changes. Plots are built by chart.cpp.
#include "mot3d/viewer/renderer.hpp"

#include <vtk_glew.h>  // GL names for the point upload; before any other GL header

#include "mot3d/media/temporary_file.hpp"
#include "mot3d/scene/point_splat.hpp"

#include "chart.hpp"
#include "gl_context.hpp"
#include "vector_overlay.hpp"
#include "mot3d/strings.hpp"

#include <vtkActor.h>
#include <vtkActor2DCollection.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkChartXY.h>
#include <vtkContextActor.h>
#include <vtkContextScene.h>
#include <vtkCoordinate.h>
#include <vtkFloatArray.h>
#include <vtkFreeTypeTools.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkIdTypeArray.h>
#include <vtkLookupTable.h>
#include <vtkMatrix4x4.h>
#include <vtkNew.h>
#include <vtkOpenGLFramebufferObject.h>
#include <vtkOpenGLGL2PSExporter.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRect.h>
#include <vtkRenderer.h>
#include <vtkRendererCollection.h>
#include <vtkScalarBarActor.h>
#include <vtkSmartPointer.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>
#include <vtkTextureObject.h>
#include <vtkUnsignedCharArray.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <unistd.h>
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
  vtkIdType vertices = 0;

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
    kind = layer.kind;
    vertices = n;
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

// One FrameDrawing's actors: its views' renderers, its layers (shown in its views only),
// labels, HUD text and colour bar.
struct FrameSlot {
  std::vector<vtkSmartPointer<vtkRenderer>> renderers;
  std::vector<std::unique_ptr<LayerActor>> layers;
  std::vector<std::unique_ptr<LayerActor>> leaders;  // per view, in that view's renderer only
  // Opaque point layers that PointSplat draws instead of VTK: their actors stay hidden and
  // unfilled (VTK's copy of 120k points costs a millisecond or two); a vector export, which
  // draws through VTK, fills them from the copies kept here.
  std::vector<LayerActor*> splatted;
  std::vector<Layer> splatted_layers;
  // Per view. Labels and HUD text have pools of their own: a text actor that changes role
  // (bold HUD line -> label) kept its old look in VTK 9.1.
  std::vector<std::vector<vtkSmartPointer<vtkTextActor>>> label_pool, hud_pool;
  vtkNew<vtkScalarBarActor> bar;
  vtkNew<vtkLookupTable> bar_lut;
  std::string bar_colormap;
  std::optional<ColorBar> bar_spec;  // what the bar shows, for the vector export's own bar
  Rgb bar_text;

  FrameSlot() {
    bar->SetLookupTable(bar_lut);
    bar->SetNumberOfLabels(6);  // 0.0, 0.2, ... 1.0
    bar->SetLabelFormat("%.1f");
    bar->UnconstrainedFontSizeOn();
    bar->DrawFrameOff();
    bar->SetBarRatio(0.3);
    bar->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
  }

  void ensure_views(std::size_t n) {
    if (renderers.size() == n) return;
    renderers.clear();
    leaders.clear();
    label_pool.assign(n, {});
    hud_pool.assign(n, {});
    for (std::size_t i = 0; i < n; ++i) {
      auto r = vtkSmartPointer<vtkRenderer>::New();
      r->AutomaticLightCreationOff();
      r->SetUseFXAA(false);
      for (auto& l : layers) r->AddActor(l->actor);
      leaders.push_back(std::make_unique<LayerActor>());
      leaders.back()->actor->VisibilityOff();
      r->AddActor(leaders.back()->actor);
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

  static bool splattable(const Layer& l) { return l.kind == Layer::Kind::Points && l.opacity >= 1.0f; }

  /// The splatted point layers drawn by VTK again (a vector export, or a framebuffer that
  /// cannot take the splat).
  void unsplat() {
    for (std::size_t i = 0; i < splatted.size(); ++i) splatted[i]->set(splatted_layers[i]);
    splatted.clear();
  }

  /// true: the views draw over what the framebuffer holds (the splatted points), clearing
  /// neither colour nor depth.
  void preserve_buffers(bool on) {
    for (auto& r : renderers) {
      r->SetPreserveColorBuffer(on);
      r->SetPreserveDepthBuffer(on);
    }
  }

  void set_color_bar(const std::optional<ColorBar>& cb, const Rgb& text_color, const Rgb& background) {
    for (auto& r : renderers) r->RemoveActor2D(bar);
    bar_spec = cb;
    bar_text = text_color;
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
    // On the HUD's backdrop: the bar sits at the right edge, where walls and trees often are.
    set_backdrop(bar->GetTitleTextProperty(), background);
    set_backdrop(bar->GetLabelTextProperty(), background);
    bar->GetPositionCoordinate()->SetValue(cb->x, 0.25);
    bar->SetWidth(0.09);
    bar->SetHeight(0.5);
    renderers[cb->view]->AddActor2D(bar);
  }

  /// Fills the actors from `d`, its views placed inside `area` of a window `height` pixels
  /// high; with `splat`, opaque point layers are left hidden (in `splatted`).
  void set(const FrameDrawing& d, const Viewport& area, int height, bool splat) {
    ensure_views(d.views.size());
    // Empty layers are skipped: VTK 9.1 crashes computing the bounds of a cell-less polydata.
    std::size_t used_layers = 0;
    splatted.clear();
    for (const Layer& l : d.scene.layers) {
      if (l.vertex_count() == 0) continue;
      LayerActor& a = layer_actor(used_layers++);
      if (splat && splattable(l)) {
        a.actor->VisibilityOff();
        splatted.push_back(&a);
        if (splatted_layers.size() < splatted.size()) splatted_layers.emplace_back();
        splatted_layers[splatted.size() - 1] = l;  // reuses the copy's buffers
      } else {
        a.set(l);
      }
    }
    for (std::size_t i = used_layers; i < layers.size(); ++i) layers[i]->actor->VisibilityOff();

    const double aw = area.x1 - area.x0, ah = area.y1 - area.y0;
    for (std::size_t v = 0; v < d.views.size(); ++v) {
      const View& view = d.views[v];
      vtkRenderer* r = renderers[v];
      r->SetViewport(area.x0 + aw * view.viewport.x0, area.y0 + ah * view.viewport.y0, area.x0 + aw * view.viewport.x1,
                     area.y0 + ah * view.viewport.y1);
      r->SetBackground(d.background.r / 255.0, d.background.g / 255.0, d.background.b / 255.0);
      configure_camera(r->GetActiveCamera(), view.camera);
      if (view.leader_lines.vertex_count() > 0) leaders[v]->set(view.leader_lines);
      else leaders[v]->actor->VisibilityOff();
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
      // One text actor per line: GL2PS cannot put a line break into PDF/SVG text.
      const double view_px = std::max(1.0, (view.viewport.y1 - view.viewport.y0) * ah * height);
      for (const HudText& h : d.hud) {
        if (h.view != v) continue;
        std::size_t start = 0;
        for (int line = 0; start <= h.text.size(); ++line) {
          std::size_t end = h.text.find('\n', start);
          if (end == std::string::npos) end = h.text.size();
          vtkTextActor* t = text_actor(hud_pool[v], v, used_hud++);
          t->SetInput(h.text.substr(start, end - start).c_str());
          set_text_style(t->GetTextProperty(), h.color, h.font_px, h.bold);
          set_backdrop(t->GetTextProperty(), d.background);
          if (h.align_right) t->GetTextProperty()->SetJustificationToRight();
          else t->GetTextProperty()->SetJustificationToLeft();
          t->GetTextProperty()->SetVerticalJustificationToTop();
          t->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
          t->GetPositionCoordinate()->SetValue(h.x, 1.0 - h.y - line * 1.25 * h.font_px / view_px);
          start = end + 1;
        }
      }
      for (std::size_t i = used; i < label_pool[v].size(); ++i) label_pool[v][i]->VisibilityOff();
      for (std::size_t i = used_hud; i < hud_pool[v].size(); ++i) hud_pool[v][i]->VisibilityOff();
    }
    set_color_bar(d.color_bar, d.hud.empty() ? Rgb{235, 235, 235} : d.hud.front().color, d.background);
  }
};

std::string lower_ext(VectorFormat f) { return extension(f) + 1; }

}  // namespace

VectorFormat vector_format_from_string(const std::string& s) {
  if (s == "pdf") return VectorFormat::Pdf;
  if (s == "svg") return VectorFormat::Svg;
  if (s == "eps") return VectorFormat::Eps;
  throw std::invalid_argument("vector format must be pdf, svg or eps, not " + quoted_value(s));
}

const char* extension(VectorFormat f) {
  switch (f) {
    case VectorFormat::Pdf: return ".pdf";
    case VectorFormat::Svg: return ".svg";
    case VectorFormat::Eps: return ".eps";
  }
  return "";
}

Page single_frame_page(const FrameDrawing& drawing) {
  Page p;
  p.width = drawing.width;
  p.height = drawing.height;
  p.background = drawing.background;
  p.frames.push_back({drawing, {0, 0, 1, 1}});
  return p;
}

struct Renderer::Impl {
  std::unique_ptr<detail::GlContext> gl;
  vtkNew<vtkGenericOpenGLRenderWindow> window;
  vtkNew<vtkUnsignedCharArray> read_back_pixels;
  vtkNew<vtkRenderer> page_renderer;  // page background and page text, under the panels
  std::vector<vtkSmartPointer<vtkTextActor>> page_text;
  // All plots, placed on the page: one full-window context actor under the frame panels,
  // because GL2PS places Context2D text of a renderer with an offset viewport at the
  // window origin (VTK 9.1), which would move every label of a chart in a side panel.
  vtkNew<vtkContextActor> plots;
  std::vector<std::unique_ptr<FrameSlot>> frames;
  std::vector<vtkRenderer*> attached;  // the window's renderers, in drawing order
  int width = 0, height = 0;
  bool splat_points = true;   // opaque points of a single frame drawn by PointSplat
  PointSplat splat;
  int framebuffer_w = 0, framebuffer_h = 0;  // VTK's render framebuffer exists at this size

  Impl(int w, int h) : gl(detail::GlContext::create(w, h)) {
    // VTK's FreeType cache keys a face by the whole text property, colour included, and keeps
    // 30: a frame's labels in their track colours evicted each other, and each miss parsed
    // the embedded font again. Set before the cache exists (it is made at the first text).
    vtkFreeTypeTools* fonts = vtkFreeTypeTools::GetInstance();
    fonts->SetMaximumNumberOfFaces(std::max(fonts->GetMaximumNumberOfFaces(), 512u));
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
    page_renderer->AutomaticLightCreationOff();
    page_renderer->SetInteractive(false);
    page_renderer->AddActor(plots);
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

  FrameSlot& frame_slot(std::size_t i) {
    while (frames.size() <= i) frames.push_back(std::make_unique<FrameSlot>());
    return *frames[i];
  }

  // Attaches exactly these renderers, in this order; untouched when nothing changed.
  void attach(const std::vector<vtkRenderer*>& wanted) {
    if (wanted == attached) return;
    for (vtkRenderer* r : attached) window->RemoveRenderer(r);
    for (vtkRenderer* r : wanted) window->AddRenderer(r);
    attached = wanted;
  }

  void draw(const FrameDrawing& d) {
    resize(d.width, d.height);
    gl->make_current(width, height);
    FrameSlot& slot = frame_slot(0);
    slot.set(d, {0, 0, 1, 1}, height, splat_points);
    std::vector<vtkRenderer*> wanted;
    for (auto& r : slot.renderers) wanted.push_back(r);
    attach(wanted);
    bool splatting = !slot.splatted.empty();
    if (splatting && !draw_splatted_points(d, slot)) {
      slot.unsplat();  // the framebuffer is not one we can write into: GL draws the points
      splatting = false;
    }
    slot.preserve_buffers(splatting);
    window->Render();
    framebuffer_w = width;
    framebuffer_h = height;
  }

  // Draws the frame's opaque point layers into PointSplat's buffers, view by view through
  // VTK's own camera matrices, and writes colour and depth into VTK's render framebuffer;
  // the renderers then draw the rest of the scene over them, depth-tested. False (nothing
  // written) when the framebuffer's attachments are not plain textures of the window's size.
  bool draw_splatted_points(const FrameDrawing& d, FrameSlot& slot) {
    if (framebuffer_w != width || framebuffer_h != height) {
      // VTK makes (or resizes) its framebuffer in Render(): once per size, before writing to it.
      slot.preserve_buffers(false);
      window->Render();
    }
    splat.clear(width, height, d.background);
    for (std::size_t v = 0; v < slot.renderers.size(); ++v) {
      vtkRenderer* r = slot.renderers[v];
      int w = 0, h = 0, x0 = 0, y0 = 0;
      r->GetTiledSizeAndOrigin(&w, &h, &x0, &y0);
      vtkMatrix4x4* m = r->GetActiveCamera()->GetCompositeProjectionTransformMatrix(r->GetTiledAspectRatio(), -1, 1);
      Eigen::Matrix4d world_to_clip;
      for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) world_to_clip(i, j) = m->GetElement(i, j);
      for (const Layer& l : d.scene.layers)
        if (l.vertex_count() > 0 && FrameSlot::splattable(l)) splat.draw(l, world_to_clip, x0, y0, w, h);
    }
    splat.finish();
    return write_splat(window->GetRenderFramebuffer());
  }

  // Colour and depth of `splat` straight into the textures of VTK's render framebuffer (it
  // has texture attachments when it is not multisampled): an upload, no drawing. Before
  // Render(), whose renderers then keep both (PreserveColorBuffer, PreserveDepthBuffer).
  bool write_splat(vtkOpenGLFramebufferObject* fbo) {
    vtkTextureObject* color = fbo ? fbo->GetColorAttachmentAsTextureObject(0) : nullptr;
    vtkTextureObject* depth = fbo ? fbo->GetDepthAttachmentAsTextureObject() : nullptr;
    const auto fits = [&](vtkTextureObject* t) {
      return t && t->GetHandle() != 0 && t->GetTarget() == GL_TEXTURE_2D && static_cast<int>(t->GetWidth()) == width &&
             static_cast<int>(t->GetHeight()) == height;
    };
    if (!fits(color) || !fits(depth)) return false;
    while (glGetError() != GL_NO_ERROR) {
    }
    color->Activate();
    glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, splat.rgba().data());
    color->Deactivate();
    depth->Activate();
    glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, width, height, GL_DEPTH_COMPONENT, GL_FLOAT, splat.depth().data());
    depth->Deactivate();
    if (glGetError() != GL_NO_ERROR) throw std::runtime_error("renderer: cannot write the points into the framebuffer");
    return true;
  }

  void draw(const Page& page) {
    resize(page.width, page.height);
    gl->make_current(width, height);
    std::vector<vtkRenderer*> wanted{page_renderer};
    page_renderer->SetViewport(0, 0, 1, 1);
    page_renderer->SetBackground(page.background.r / 255.0, page.background.g / 255.0, page.background.b / 255.0);
    for (std::size_t i = 0; i < page.frames.size(); ++i) {
      FrameSlot& slot = frame_slot(i);
      slot.set(page.frames[i].drawing, page.frames[i].area, height, false);
      slot.preserve_buffers(false);
      for (auto& r : slot.renderers) wanted.push_back(r);
    }
    plots->GetScene()->ClearItems();
    for (const PlotPanel& p : page.plots) {
      const double w = (p.area.x1 - p.area.x0) * width, h = (p.area.y1 - p.area.y0) * height;
      vtkSmartPointer<vtkChartXY> chart = make_chart(p.plot, page.px_per_pt, w, h);
      chart->SetAutoSize(false);
      chart->SetSize(vtkRectf(static_cast<float>(p.area.x0 * width), static_cast<float>(p.area.y0 * height),
                              static_cast<float>(w), static_cast<float>(h)));
      plots->GetScene()->AddItem(chart);
    }
    while (page_text.size() < page.text.size()) {
      page_text.push_back(vtkSmartPointer<vtkTextActor>::New());
      page_renderer->AddActor2D(page_text.back());
    }
    for (std::size_t i = 0; i < page_text.size(); ++i) {
      vtkTextActor* t = page_text[i];
      if (i >= page.text.size()) {
        t->VisibilityOff();
        continue;
      }
      const HudText& h = page.text[i];
      t->VisibilityOn();
      t->SetInput(h.text.c_str());
      set_text_style(t->GetTextProperty(), h.color, h.font_px, h.bold);
      if (h.align_right) t->GetTextProperty()->SetJustificationToRight();
      else t->GetTextProperty()->SetJustificationToLeft();
      t->GetTextProperty()->SetVerticalJustificationToTop();
      t->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
      t->GetPositionCoordinate()->SetValue(h.x, 1.0 - h.y);
    }
    attach(wanted);
    window->Render();
  }

  void export_vector(const std::string& path, VectorFormat format, const VectorOptions& options) {
    gl->make_current(width, height);
    // GL2PS's SVG has no raster image (no background, no rasterised points): all vectors.
    VectorOptions o = options;
    if (format == VectorFormat::Svg) o.points_as_vectors = true;
    // The export draws through VTK: splatted points become VTK's again, on cleared views.
    for (auto& f : frames) {
      f->unsplat();
      f->preserve_buffers(false);
    }
    // Point vertices in the attached frame slots, for the point budget.
    std::size_t total_points = 0;
    for (auto& f : frames)
      if (is_attached(*f))
        for (auto& l : f->layers)
          if (l->actor->GetVisibility() && l->kind == Layer::Kind::Points) total_points += static_cast<std::size_t>(l->vertices);
    const std::size_t budget = std::max<std::size_t>(1, o.point_budget);
    const std::size_t step = o.points_as_vectors && total_points > budget ? (total_points + budget - 1) / budget : 1;

    // Per view: the overlay replacing its 3D layers, inserted under the labels and HUD.
    struct Swap {
      vtkRenderer* renderer;
      vtkSmartPointer<vtkContextActor> actor;
    };
    std::vector<Swap> swaps;
    std::vector<vtkActor*> hidden;
    std::vector<std::pair<vtkRenderer*, vtkScalarBarActor*>> bars;
    for (auto& f : frames) {
      if (!is_attached(*f)) continue;
      for (std::size_t v = 0; v < f->renderers.size(); ++v) {
        vtkRenderer* r = f->renderers[v];
        auto overlay = vtkSmartPointer<detail::VectorOverlay>::New();
        const int* size = r->GetSize();
        vtkMatrix4x4* m = r->GetActiveCamera()->GetCompositeProjectionTransformMatrix(r->GetTiledAspectRatio(), -1, 1);
        const double* bgd = r->GetBackground();
        const Rgb bg{static_cast<std::uint8_t>(std::lround(bgd[0] * 255)), static_cast<std::uint8_t>(std::lround(bgd[1] * 255)),
                     static_cast<std::uint8_t>(std::lround(bgd[2] * 255))};
        std::vector<LayerActor*> drawn;
        for (auto& l : f->layers) drawn.push_back(l.get());
        drawn.push_back(f->leaders[v].get());
        for (LayerActor* l : drawn) {
          if (!l->actor->GetVisibility() || (l->kind == Layer::Kind::Points && !o.points_as_vectors)) continue;
          auto* p = l->actor->GetProperty();
          overlay->add_layer(l->kind, l->coords->GetPointer(0), l->colors->GetPointer(0),
                             static_cast<std::size_t>(l->vertices),
                             static_cast<float>(l->kind == Layer::Kind::Points ? p->GetPointSize() : p->GetLineWidth()),
                             static_cast<float>(p->GetOpacity()), m, size[0], size[1], bg, step);
        }
        if (format == VectorFormat::Svg) overlay->set_background(bg, size[0], size[1]);
        if (f->bar_spec && r->HasViewProp(f->bar)) {
          const int* origin = r->GetOrigin();
          overlay->set_color_bar(*f->bar_spec, f->bar_text, size[0], size[1], origin[0], origin[1]);
          r->RemoveActor2D(f->bar);
          bars.emplace_back(r, f->bar);
        }
        auto actor = vtkSmartPointer<vtkContextActor>::New();
        actor->GetScene()->AddItem(overlay);
        // The overlay goes first among the 2D props, so labels and HUD stay on top.
        std::vector<vtkSmartPointer<vtkProp>> props2d;
        vtkActor2DCollection* c2d = r->GetActors2D();
        c2d->InitTraversal();
        while (vtkActor2D* a = c2d->GetNextActor2D()) props2d.emplace_back(a);
        for (auto& a : props2d) r->RemoveViewProp(a);
        r->AddViewProp(actor);
        for (auto& a : props2d) r->AddViewProp(a);
        swaps.push_back({r, actor});
      }
      for (auto& l : f->layers)
        if (l->actor->GetVisibility() && (l->kind != Layer::Kind::Points || o.points_as_vectors)) {
          l->actor->VisibilityOff();
          hidden.push_back(l->actor);
        }
      for (auto& l : f->leaders)
        if (l->actor->GetVisibility()) {
          l->actor->VisibilityOff();
          hidden.push_back(l->actor);
        }
    }

    vtkNew<vtkOpenGLGL2PSExporter> ex;
    ex->SetRenderWindow(window);
    if (format == VectorFormat::Pdf) ex->SetFileFormatToPDF();
    else if (format == VectorFormat::Svg) ex->SetFileFormatToSVG();
    else ex->SetFileFormatToEPS();
    ex->SetSortToOff();  // capture order is paint order (layer order); sorting 120k points is slow
    ex->SetCompress(format == VectorFormat::Pdf);  // PDF streams; for SVG/EPS it would gzip the file
    ex->SetTitle(o.title.c_str());
    ex->SetTextAsPath(o.text_as_paths && format == VectorFormat::Eps);
    ex->SetPointSizeFactor(1.0f);  // sizes are pixels = points (window DPI 72)
    ex->SetLineWidthFactor(1.0f);
    ex->SetSilent(true);
    // GL2PS appends the extension to the prefix: write next to the target, then rename.
    const std::string prefix = path + ".tmp." + std::to_string(::getpid());
    TemporaryFile written(path, prefix + extension(format));
    ex->SetFilePrefix(prefix.c_str());
    ex->Write();

    for (auto& s : swaps) s.renderer->RemoveViewProp(s.actor);
    for (auto* a : hidden) a->VisibilityOn();
    for (auto& [r, b] : bars) r->AddActor2D(b);

    std::error_code ec;
    if (!std::filesystem::exists(written.path(), ec) || std::filesystem::file_size(written.path(), ec) == 0)
      throw std::runtime_error("cannot write " + path + ": the " + lower_ext(format) + " export produced nothing");
    if (format != VectorFormat::Pdf) {
      written.commit();
      return;
    }
    TemporaryFile finished(path);
    try {
      finish_pdf(written.path(), finished.path(), o.pdf);
    } catch (const std::exception& e) {
      throw std::runtime_error("cannot write " + path + ": " + e.what());
    }
    finished.commit();
  }

  bool is_attached(const FrameSlot& f) const {
    for (auto& r : f.renderers)
      if (std::find(attached.begin(), attached.end(), r.Get()) != attached.end()) return true;
    return false;
  }

  void read_back(Image& img) {
    vtkUnsignedCharArray* px = read_back_pixels;  // kept: GetPixelData reuses it when the size fits
    if (!window->GetPixelData(0, 0, width - 1, height - 1, /*front=*/0, px, /*right=*/0))
      throw std::runtime_error("reading back the rendered pixels failed");
    img.width = width;
    img.height = height;
    img.rgb.resize(static_cast<std::size_t>(width) * height * 3);
    const std::size_t row = static_cast<std::size_t>(width) * 3;
    const unsigned char* src = px->GetPointer(0);
    for (int y = 0; y < height; ++y)  // GL rows are bottom-up
      std::memcpy(img.rgb.data() + y * row, src + static_cast<std::size_t>(height - 1 - y) * row, row);
  }
};

Renderer::Renderer(int width, int height) : impl_(std::make_unique<Impl>(width, height)) {}
Renderer::~Renderer() = default;
void Renderer::draw(const FrameDrawing& drawing) { impl_->draw(drawing); }
void Renderer::draw(const Page& page) { impl_->draw(page); }
void Renderer::export_vector(const std::string& path, VectorFormat format, const VectorOptions& options) {
  impl_->export_vector(path, format, options);
}
Image Renderer::read_back() {
  Image img;
  impl_->read_back(img);
  return img;
}
void Renderer::read_back(Image& into) { impl_->read_back(into); }
void Renderer::set_point_splatting(bool on) { impl_->splat_points = on; }
std::string Renderer::context_description() const { return impl_->gl->description(); }

}  // namespace mot3d::viewer
