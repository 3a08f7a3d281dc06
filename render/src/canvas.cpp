#include "parkstack/render/canvas.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

// Prototypes only name the entry points' types: nothing links against libGL.
#define GL_GLEXT_PROTOTYPES
#include <GL/gl.h>
#include <GL/glext.h>

#include "parkstack/core/error.hpp"

namespace parkstack::render {

Camera::Camera(const core::Bounds& world, int width_px, int height_px, double margin_px)
    : width(width_px), height(height_px) {
  // A margin never takes more than a quarter of the image (tiny images still show the scene).
  const double margin = std::min(margin_px, 0.25 * std::min(width_px, height_px));
  scale = std::min((width_px - 2.0 * margin) / world.width(), (height_px - 2.0 * margin) / world.height());
  world_center = {0.5 * (world.x_min + world.x_max), 0.5 * (world.y_min + world.y_max)};
  pixel_center = {0.5 * width_px, 0.5 * height_px};
}

Camera Camera::in_rect(const core::Bounds& world, int x0, int y0, int w, int h, double margin_px) {
  Camera c(world, w, h, margin_px);
  c.pixel_center += Eigen::Vector2d(x0, y0);
  return c;
}

Eigen::Vector2d Camera::to_world(const Eigen::Vector2d& p) const {
  return {world_center.x() + (p.x() - pixel_center.x()) / scale, world_center.y() - (p.y() - pixel_center.y()) / scale};
}

Eigen::Vector2d Camera::to_pixel(const Eigen::Vector2d& w) const {
  return {pixel_center.x() + scale * (w.x() - world_center.x()), pixel_center.y() - scale * (w.y() - world_center.y())};
}

// The few GL entry points used, looked up through the context's backend.
struct Canvas::Gl {
  decltype(&::glViewport) Viewport;
  decltype(&::glClearColor) ClearColor;
  decltype(&::glClear) Clear;
  decltype(&::glEnable) Enable;
  decltype(&::glDisable) Disable;
  decltype(&::glScissor) Scissor;
  decltype(&::glBlendFunc) BlendFunc;
  decltype(&::glMatrixMode) MatrixMode;
  decltype(&::glLoadIdentity) LoadIdentity;
  decltype(&::glOrtho) Ortho;
  decltype(&::glEnableClientState) EnableClientState;
  decltype(&::glVertexPointer) VertexPointer;
  decltype(&::glColor4f) Color4f;
  decltype(&::glDrawArrays) DrawArrays;
  decltype(&::glReadPixels) ReadPixels;
  decltype(&::glGenFramebuffers) GenFramebuffers;
  decltype(&::glDeleteFramebuffers) DeleteFramebuffers;
  decltype(&::glBindFramebuffer) BindFramebuffer;
  decltype(&::glGenRenderbuffers) GenRenderbuffers;
  decltype(&::glDeleteRenderbuffers) DeleteRenderbuffers;
  decltype(&::glBindRenderbuffer) BindRenderbuffer;
  decltype(&::glRenderbufferStorageMultisample) RenderbufferStorageMultisample;
  decltype(&::glFramebufferRenderbuffer) FramebufferRenderbuffer;
  decltype(&::glCheckFramebufferStatus) CheckFramebufferStatus;
  decltype(&::glBlitFramebuffer) BlitFramebuffer;
  std::vector<std::uint8_t> bottom_up;  // glReadPixels' rows, kept between reads
  GLuint fbo[3] = {0, 0, 0};  // multisampled, resolved, the saved background (multisampled, made when first saved)
  GLuint rbo[3] = {0, 0, 0};
  int samples = 0;

  explicit Gl(const GlContext& c) {
    auto load = [&](auto& fn, const char* name) {
      fn = reinterpret_cast<std::remove_reference_t<decltype(fn)>>(c.proc_address(name));
      if (!fn) throw core::EnvironmentError(std::string("OpenGL: missing entry point ") + name);
    };
    load(Viewport, "glViewport");
    load(ClearColor, "glClearColor");
    load(Clear, "glClear");
    load(Enable, "glEnable");
    load(Disable, "glDisable");
    load(Scissor, "glScissor");
    load(BlendFunc, "glBlendFunc");
    load(MatrixMode, "glMatrixMode");
    load(LoadIdentity, "glLoadIdentity");
    load(Ortho, "glOrtho");
    load(EnableClientState, "glEnableClientState");
    load(VertexPointer, "glVertexPointer");
    load(Color4f, "glColor4f");
    load(DrawArrays, "glDrawArrays");
    load(ReadPixels, "glReadPixels");
    load(GenFramebuffers, "glGenFramebuffers");
    load(DeleteFramebuffers, "glDeleteFramebuffers");
    load(BindFramebuffer, "glBindFramebuffer");
    load(GenRenderbuffers, "glGenRenderbuffers");
    load(DeleteRenderbuffers, "glDeleteRenderbuffers");
    load(BindRenderbuffer, "glBindRenderbuffer");
    load(RenderbufferStorageMultisample, "glRenderbufferStorageMultisample");
    load(FramebufferRenderbuffer, "glFramebufferRenderbuffer");
    load(CheckFramebufferStatus, "glCheckFramebufferStatus");
    load(BlitFramebuffer, "glBlitFramebuffer");
  }
};

Canvas::Canvas(GlContext& context, int width, int height, int samples)
    : gl_(std::make_unique<Gl>(context)), width_(width), height_(height) {
  if (width < 1 || height < 1 || width > kMaxImageSide || height > kMaxImageSide)
    throw core::InputError("render", "size", "must be 1 to " + std::to_string(kMaxImageSide) + " px a side, got " +
                                                 std::to_string(width) + "x" + std::to_string(height));
  Gl& g = *gl_;
  g.GenFramebuffers(2, g.fbo);
  g.GenRenderbuffers(2, g.rbo);
  for (int i = 0; i < 2; ++i) {
    g.BindRenderbuffer(GL_RENDERBUFFER, g.rbo[i]);
    g.RenderbufferStorageMultisample(GL_RENDERBUFFER, i == 0 ? samples : 0, GL_RGBA8, width, height);
    g.BindFramebuffer(GL_FRAMEBUFFER, g.fbo[i]);
    g.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, g.rbo[i]);
    if (g.CheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
      throw core::EnvironmentError("OpenGL: incomplete framebuffer of " + std::to_string(width) + "x" + std::to_string(height));
  }
  g.samples = samples;
  g.BindFramebuffer(GL_FRAMEBUFFER, g.fbo[0]);
  g.Viewport(0, 0, width, height);
  g.MatrixMode(GL_PROJECTION);
  g.LoadIdentity();
  g.Ortho(0.0, width, height, 0.0, -1.0, 1.0);  // pixel coordinates, y down
  g.MatrixMode(GL_MODELVIEW);
  g.LoadIdentity();
  g.Enable(GL_BLEND);
  g.BlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  g.Enable(GL_MULTISAMPLE);
  g.EnableClientState(GL_VERTEX_ARRAY);
}

Canvas::~Canvas() {
  gl_->DeleteFramebuffers(gl_->fbo[2] ? 3 : 2, gl_->fbo);
  gl_->DeleteRenderbuffers(gl_->rbo[2] ? 3 : 2, gl_->rbo);
}

void Canvas::clear(const Rgba& c) {
  gl_->ClearColor(c.r, c.g, c.b, c.a);
  gl_->Clear(GL_COLOR_BUFFER_BIT);
}

void Canvas::save_background() {
  Gl& g = *gl_;
  if (!g.fbo[2]) {
    g.GenFramebuffers(1, &g.fbo[2]);
    g.GenRenderbuffers(1, &g.rbo[2]);
    g.BindRenderbuffer(GL_RENDERBUFFER, g.rbo[2]);
    g.RenderbufferStorageMultisample(GL_RENDERBUFFER, g.samples, GL_RGBA8, width_, height_);
    g.BindFramebuffer(GL_FRAMEBUFFER, g.fbo[2]);
    g.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, g.rbo[2]);
    if (g.CheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
      throw core::EnvironmentError("OpenGL: incomplete background framebuffer");
  }
  copy_samples(g.fbo[0], g.fbo[2]);
}

void Canvas::restore_background() {
  if (!gl_->fbo[2]) throw std::logic_error("Canvas::restore_background before save_background");
  copy_samples(gl_->fbo[2], gl_->fbo[0]);
}

// Every sample, as drawn: both framebuffers have the same size and sample count.
void Canvas::copy_samples(unsigned from, unsigned to) {
  Gl& g = *gl_;
  g.BindFramebuffer(GL_READ_FRAMEBUFFER, from);
  g.BindFramebuffer(GL_DRAW_FRAMEBUFFER, to);
  g.BlitFramebuffer(0, 0, width_, height_, 0, 0, width_, height_, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  g.BindFramebuffer(GL_FRAMEBUFFER, g.fbo[0]);
}

void Canvas::clip(int x0, int y0, int x1, int y1) {
  gl_->Enable(GL_SCISSOR_TEST);
  gl_->Scissor(x0, height_ - y1, std::max(0, x1 - x0), std::max(0, y1 - y0));  // GL counts rows from the bottom
}

void Canvas::unclip() { gl_->Disable(GL_SCISSOR_TEST); }

void Canvas::triangles(const Camera& camera, const std::vector<Eigen::Vector2d>& vertices, const Rgba& c) {
  if (vertices.empty()) return;
  std::vector<float> xy;
  xy.reserve(vertices.size() * 2);
  for (const auto& v : vertices) {
    const Eigen::Vector2d p = camera.to_pixel(v);
    xy.push_back(static_cast<float>(p.x()));
    xy.push_back(static_cast<float>(p.y()));
  }
  gl_->Color4f(c.r, c.g, c.b, c.a);
  gl_->VertexPointer(2, GL_FLOAT, 0, xy.data());
  gl_->DrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(vertices.size()));
}

Image Canvas::read() {
  Image img;
  read_into(img);
  return img;
}

void Canvas::read_into(Image& img) {
  Gl& g = *gl_;
  g.BindFramebuffer(GL_READ_FRAMEBUFFER, g.fbo[0]);
  g.BindFramebuffer(GL_DRAW_FRAMEBUFFER, g.fbo[1]);
  g.BlitFramebuffer(0, 0, width_, height_, 0, 0, width_, height_, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  g.BindFramebuffer(GL_READ_FRAMEBUFFER, g.fbo[1]);
  img.width = width_;
  img.height = height_;
  img.rgba.resize(static_cast<std::size_t>(width_) * height_ * 4);
  std::vector<std::uint8_t>& bottom_up = g.bottom_up;
  bottom_up.resize(img.rgba.size());
  g.ReadPixels(0, 0, width_, height_, GL_RGBA, GL_UNSIGNED_BYTE, bottom_up.data());
  const std::size_t row = static_cast<std::size_t>(width_) * 4;
  for (int y = 0; y < height_; ++y)  // GL rows are bottom-up
    std::copy_n(&bottom_up[static_cast<std::size_t>(height_ - 1 - y) * row], row, &img.rgba[static_cast<std::size_t>(y) * row]);
  g.BindFramebuffer(GL_FRAMEBUFFER, g.fbo[0]);
}

}  // namespace parkstack::render
