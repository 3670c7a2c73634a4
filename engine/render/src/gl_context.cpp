#include "usvsim/render/gl_context.hpp"

#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include <span>
#include "gl_api.hpp"
#include "usvsim/hydro/fields.hpp"

#if defined(USVSIM_RENDER_OSMESA)
#include <GL/osmesa.h>
#endif
#if defined(USVSIM_RENDER_EGL)
#include <EGL/egl.h>
#include <EGL/eglext.h>
#endif

namespace usvsim::render {

namespace {
constexpr hydro::EnumName<Backend> kBackendNames[] = {
    {Backend::osmesa, "osmesa"}, {Backend::egl, "egl"}, {Backend::automatic, "auto"}};
}  // namespace

// Found by argument-dependent lookup (usvsim/hydro/fields.hpp).
constexpr std::span<const hydro::EnumName<Backend>> enum_names(Backend) { return kBackendNames; }

std::string_view to_string(Backend b) { return hydro::enum_name(b); }

Backend parse_backend(std::string_view name) {
  if (const auto b = hydro::parse_enum_name<Backend>(name)) return *b;
  throw std::invalid_argument("unknown render backend '" + std::string(name) + "' (expected " +
                              hydro::enum_choices<Backend>(", ") + ")");
}

GlContext::GlContext() : gl_(std::make_unique<GlApi>()) {}
GlContext::~GlContext() = default;

namespace {

std::string gl_string(const GlApi& gl, GLenum what) {
  const GLubyte* s = gl.GetString(what);
  return s != nullptr ? std::string(reinterpret_cast<const char*>(s)) : std::string("?");
}

// Both backends: load the table, then insist on 3.3 core.
void load_and_check(GlApi& gl, GlApi::Loader loader, const char* backend) {
  const std::string missing = gl.load(loader);
  if (!missing.empty())
    throw ContextError(std::string(backend) + ": OpenGL entry point " + missing +
                       " not found (need OpenGL 3.3 core)");
  GLint major = 0, minor = 0;
  gl.GetIntegerv(GL_MAJOR_VERSION, &major);
  gl.GetIntegerv(GL_MINOR_VERSION, &minor);
  if (major * 10 + minor < 33)
    throw ContextError(std::string(backend) + ": got OpenGL " + std::to_string(major) + "." +
                       std::to_string(minor) + ", need 3.3 core");
}

#if defined(USVSIM_RENDER_OSMESA)
GlApi::Proc osmesa_loader(const char* name) {
  return reinterpret_cast<GlApi::Proc>(OSMesaGetProcAddress(name));
}

class OsMesaContext final : public GlContext {
 public:
  OsMesaContext() {
    // Core profile 3.3 (OSMesa >= 11.2, OSMesaCreateContextAttribs).
    const int attribs[] = {OSMESA_FORMAT,
                           OSMESA_RGBA,
                           OSMESA_DEPTH_BITS,
                           0,
                           OSMESA_STENCIL_BITS,
                           0,
                           OSMESA_PROFILE,
                           OSMESA_CORE_PROFILE,
                           OSMESA_CONTEXT_MAJOR_VERSION,
                           3,
                           OSMESA_CONTEXT_MINOR_VERSION,
                           3,
                           0};
    ctx_ = OSMesaCreateContextAttribs(attribs, nullptr);
    if (ctx_ == nullptr)
      throw ContextError(
          "osmesa: OSMesaCreateContextAttribs(core profile 3.3) failed (is libOSMesa built with "
          "llvmpipe/softpipe and a core profile?)");
    make_current();
    try {
      load_and_check(*gl_, &osmesa_loader, "osmesa");
    } catch (...) {
      OSMesaDestroyContext(ctx_);
      throw;
    }
  }
  ~OsMesaContext() override { OSMesaDestroyContext(ctx_); }

  Backend backend() const override { return Backend::osmesa; }
  std::string description() const override {
    return "osmesa, OpenGL " + gl_string(*gl_, GL_VERSION) + ", " + gl_string(*gl_, GL_RENDERER);
  }
  void make_current() override {
    // The default framebuffer is a 1x1 dummy: everything is drawn into the renderer's FBO.
    if (OSMesaMakeCurrent(ctx_, dummy_, GL_UNSIGNED_BYTE, 1, 1) == 0)
      throw ContextError("osmesa: OSMesaMakeCurrent failed");
  }

 private:
  OSMesaContext ctx_ = nullptr;
  unsigned char dummy_[16] = {};
};
#endif

#if defined(USVSIM_RENDER_EGL)
GlApi::Proc egl_loader(const char* name) {
  return reinterpret_cast<GlApi::Proc>(eglGetProcAddress(name));
}

std::string egl_error_string(EGLint e) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "EGL error 0x%04x", static_cast<unsigned>(e));
  return buf;
}

bool has_extension(const char* list, const char* ext) {
  if (list == nullptr) return false;
  const std::size_t n = std::strlen(ext);
  for (const char* p = list; (p = std::strstr(p, ext)) != nullptr; p += n) {
    if ((p == list || p[-1] == ' ') && (p[n] == ' ' || p[n] == '\0')) return true;
  }
  return false;
}

class EglContext final : public GlContext {
 public:
  EglContext() {
    const char* client = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
    auto get_platform_display = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(
        eglGetProcAddress("eglGetPlatformDisplayEXT"));
    std::string tried;
    // 1. A hardware EGL device (a GPU without a display), 2. Mesa's surfaceless platform
    // (llvmpipe here), 3. any EGL device (Mesa's software device).
    if (get_platform_display != nullptr && has_extension(client, "EGL_EXT_platform_device")) {
      auto query_devices =
          reinterpret_cast<PFNEGLQUERYDEVICESEXTPROC>(eglGetProcAddress("eglQueryDevicesEXT"));
      auto query_device_string = reinterpret_cast<PFNEGLQUERYDEVICESTRINGEXTPROC>(
          eglGetProcAddress("eglQueryDeviceStringEXT"));
      EGLDeviceEXT devices[16];
      EGLint n = 0;
      if (query_devices != nullptr && query_device_string != nullptr &&
          query_devices(16, devices, &n) == EGL_TRUE) {
        for (EGLint i = 0; i < n && display_ == EGL_NO_DISPLAY; ++i) {
          const char* ext = query_device_string(devices[i], EGL_EXTENSIONS);
          if (has_extension(ext, "EGL_MESA_device_software")) continue;
          try_display(get_platform_display(EGL_PLATFORM_DEVICE_EXT, devices[i], nullptr),
                      "device " + std::to_string(i), tried);
        }
      }
    }
    if (display_ == EGL_NO_DISPLAY && get_platform_display != nullptr &&
        has_extension(client, "EGL_MESA_platform_surfaceless")) {
      try_display(get_platform_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr),
                  "surfaceless", tried);
    }
    if (display_ == EGL_NO_DISPLAY && get_platform_display != nullptr &&
        has_extension(client, "EGL_EXT_platform_device")) {
      auto query_devices =
          reinterpret_cast<PFNEGLQUERYDEVICESEXTPROC>(eglGetProcAddress("eglQueryDevicesEXT"));
      EGLDeviceEXT devices[16];
      EGLint n = 0;
      if (query_devices != nullptr && query_devices(16, devices, &n) == EGL_TRUE) {
        for (EGLint i = 0; i < n && display_ == EGL_NO_DISPLAY; ++i)
          try_display(get_platform_display(EGL_PLATFORM_DEVICE_EXT, devices[i], nullptr),
                      "software device " + std::to_string(i), tried);
      }
    }
    if (display_ == EGL_NO_DISPLAY)
      throw ContextError(
          "egl: no usable display without a window system (" +
          (tried.empty() ? std::string("no device or surfaceless platform") : tried) + ")");
    make_current();
    try {
      load_and_check(*gl_, &egl_loader, "egl");
    } catch (...) {
      release();
      throw;
    }
  }
  ~EglContext() override { release(); }

  Backend backend() const override { return Backend::egl; }
  std::string description() const override {
    return "egl (" + platform_ + "), OpenGL " + gl_string(*gl_, GL_VERSION) + ", " +
           gl_string(*gl_, GL_RENDERER);
  }
  void make_current() override {
    if (eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_) != EGL_TRUE)
      throw ContextError("egl: eglMakeCurrent(no surface) failed: " +
                         egl_error_string(eglGetError()));
  }

 private:
  // Initialises dpy and creates a configless, surfaceless 3.3 core context on it; on failure
  // appends the reason to `tried` and leaves display_ unset.
  void try_display(EGLDisplay dpy, const std::string& name, std::string& tried) {
    auto fail = [&](const std::string& what) {
      if (!tried.empty()) tried += "; ";
      tried += name + ": " + what;
    };
    if (dpy == EGL_NO_DISPLAY) return fail("eglGetPlatformDisplayEXT failed");
    EGLint major = 0, minor = 0;
    if (eglInitialize(dpy, &major, &minor) != EGL_TRUE)
      return fail("eglInitialize failed: " + egl_error_string(eglGetError()));
    const char* ext = eglQueryString(dpy, EGL_EXTENSIONS);
    if (!has_extension(ext, "EGL_KHR_surfaceless_context")) {
      eglTerminate(dpy);
      return fail("no EGL_KHR_surfaceless_context");
    }
    if (eglBindAPI(EGL_OPENGL_API) != EGL_TRUE) {
      eglTerminate(dpy);
      return fail("eglBindAPI(EGL_OPENGL_API) failed");
    }
    EGLConfig config = nullptr;  // EGL_NO_CONFIG_KHR
    if (!has_extension(ext, "EGL_KHR_no_config_context") &&
        !has_extension(ext, "EGL_MESA_configless_context")) {
      const EGLint cfg_attribs[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_NONE};
      EGLint n = 0;
      if (eglChooseConfig(dpy, cfg_attribs, &config, 1, &n) != EGL_TRUE || n < 1) {
        eglTerminate(dpy);
        return fail("no OpenGL-renderable EGLConfig");
      }
    }
    const EGLint ctx_attribs[] = {EGL_CONTEXT_MAJOR_VERSION,
                                  3,
                                  EGL_CONTEXT_MINOR_VERSION,
                                  3,
                                  EGL_CONTEXT_OPENGL_PROFILE_MASK,
                                  EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                                  EGL_NONE};
    EGLContext ctx = eglCreateContext(dpy, config, EGL_NO_CONTEXT, ctx_attribs);
    if (ctx == EGL_NO_CONTEXT) {
      const EGLint e = eglGetError();
      eglTerminate(dpy);
      return fail("eglCreateContext(3.3 core) failed: " + egl_error_string(e));
    }
    display_ = dpy;
    context_ = ctx;
    platform_ = name + ", EGL " + std::to_string(major) + "." + std::to_string(minor);
  }

  void release() {
    if (display_ == EGL_NO_DISPLAY) return;
    eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    if (context_ != EGL_NO_CONTEXT) eglDestroyContext(display_, context_);
    // eglTerminate is left out on purpose: Mesa refcounts nothing, and terminating a display
    // that another renderer in the process still uses would invalidate its context.
    display_ = EGL_NO_DISPLAY;
    context_ = EGL_NO_CONTEXT;
  }

  EGLDisplay display_ = EGL_NO_DISPLAY;
  EGLContext context_ = EGL_NO_CONTEXT;
  std::string platform_;
};
#endif

}  // namespace

bool GlContext::compiled_in(Backend b) {
  switch (b) {
    case Backend::osmesa:
#if defined(USVSIM_RENDER_OSMESA)
      return true;
#else
      return false;
#endif
    case Backend::egl:
#if defined(USVSIM_RENDER_EGL)
      return true;
#else
      return false;
#endif
    case Backend::automatic:
      return compiled_in(Backend::osmesa) || compiled_in(Backend::egl);
  }
  return false;
}

std::unique_ptr<GlContext> GlContext::create(Backend b, int w, int h) {
  if (w <= 0 || h <= 0)
    throw ContextError(std::string(to_string(b)) + ": invalid frame size " + std::to_string(w) +
                       "x" + std::to_string(h));
  switch (b) {
    case Backend::osmesa:
#if defined(USVSIM_RENDER_OSMESA)
      return std::make_unique<OsMesaContext>();
#else
      throw ContextError("osmesa: backend not compiled in (libosmesa6-dev was not found)");
#endif
    case Backend::egl:
#if defined(USVSIM_RENDER_EGL)
      return std::make_unique<EglContext>();
#else
      throw ContextError("egl: backend not compiled in (libegl-dev was not found)");
#endif
    case Backend::automatic: {
      std::string errors;
      for (Backend each : {Backend::egl, Backend::osmesa}) {
        try {
          return create(each, w, h);
        } catch (const ContextError& e) {
          errors += errors.empty() ? "" : "; ";
          errors += e.what();
        }
      }
      throw ContextError("auto: no OpenGL 3.3 core context could be created (" + errors + ")");
    }
  }
  throw ContextError("unknown backend");
}

}  // namespace usvsim::render
