// Both backends are loaded the same way: every GL entry point is looked up
// through the backend's own GetProcAddress, so libOSMesa and libGL never clash.
#include "parkstack/render/gl_context.hpp"

#include <stdexcept>

#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <GL/osmesa.h>

#include "parkstack/core/error.hpp"

namespace parkstack::render {

std::optional<Backend> parse_backend(const std::string& name) {
  if (name == "osmesa") return Backend::osmesa;
  if (name == "egl") return Backend::egl;
  return std::nullopt;
}

const char* to_string(Backend b) { return b == Backend::osmesa ? "osmesa" : "egl"; }

namespace {

using GetString = const unsigned char* (*)(unsigned int);
constexpr unsigned kGlRenderer = 0x1F01;

std::string renderer_of(const GlContext& c) {
  const auto get = reinterpret_cast<GetString>(c.proc_address("glGetString"));
  const unsigned char* s = get ? get(kGlRenderer) : nullptr;
  return s ? reinterpret_cast<const char*>(s) : "unknown";
}

class OsMesaContext final : public GlContext {
 public:
  OsMesaContext() {
    ctx_ = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, nullptr);
    if (!ctx_) throw core::EnvironmentError("OSMesa: cannot create a context");
    // A 1x1 default framebuffer: drawing goes to our own framebuffer objects.
    if (!OSMesaMakeCurrent(ctx_, pixel_, 0x1401 /* GL_UNSIGNED_BYTE */, 1, 1))
      throw core::EnvironmentError("OSMesa: cannot make the context current");
  }
  ~OsMesaContext() override { OSMesaDestroyContext(ctx_); }
  void* proc_address(const char* name) const override {
    return reinterpret_cast<void*>(OSMesaGetProcAddress(name));
  }
  std::string renderer() const override { return renderer_of(*this); }

 private:
  OSMesaContext ctx_ = nullptr;
  unsigned char pixel_[4] = {};
};

class EglContext final : public GlContext {
 public:
  EglContext() {
    const auto get_display = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(eglGetProcAddress("eglGetPlatformDisplayEXT"));
    if (!get_display) throw core::EnvironmentError("EGL: no eglGetPlatformDisplayEXT");
    display_ = get_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    if (display_ == EGL_NO_DISPLAY || !eglInitialize(display_, nullptr, nullptr))
      throw core::EnvironmentError("EGL: cannot initialise the surfaceless display");
    // We draw into our own framebuffer objects, so no surface config is needed
    // (EGL_KHR_no_config_context); the surfaceless platform offers none anyway.
    const EGLConfig config = EGL_NO_CONFIG_KHR;
    if (!eglBindAPI(EGL_OPENGL_API)) throw core::EnvironmentError("EGL: cannot bind the OpenGL API");
    ctx_ = eglCreateContext(display_, config, EGL_NO_CONTEXT, nullptr);
    if (ctx_ == EGL_NO_CONTEXT) throw core::EnvironmentError("EGL: cannot create a context");
    if (!eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, ctx_))
      throw core::EnvironmentError("EGL: cannot make the context current");
  }
  ~EglContext() override {
    eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    eglDestroyContext(display_, ctx_);
    eglTerminate(display_);
  }
  void* proc_address(const char* name) const override { return reinterpret_cast<void*>(eglGetProcAddress(name)); }
  std::string renderer() const override { return renderer_of(*this); }

 private:
  EGLDisplay display_ = EGL_NO_DISPLAY;
  EGLContext ctx_ = EGL_NO_CONTEXT;
};

}  // namespace

std::unique_ptr<GlContext> create_context(Backend backend) {
  if (backend == Backend::osmesa) return std::make_unique<OsMesaContext>();
  return std::make_unique<EglContext>();
}

}  // namespace parkstack::render
