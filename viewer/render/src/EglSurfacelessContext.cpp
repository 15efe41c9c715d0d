#include "render/EglSurfacelessContext.h"

#include <dlfcn.h>
#include <epoxy/egl.h>

#include <cstring>

namespace hes::render {
namespace {

bool hasExtension(const char* list, const char* name) {
  if (!list) return false;
  const std::size_t n = std::strlen(name);
  for (const char* p = list; (p = std::strstr(p, name)) != nullptr; p += n) {
    if ((p == list || p[-1] == ' ') && (p[n] == ' ' || p[n] == '\0')) return true;
  }
  return false;
}

std::string eglError(const char* what) {
  char code[16];
  std::snprintf(code, sizeof(code), "0x%04x", unsigned(eglGetError()));
  return std::string(what) + " failed (EGL error " + code + ")";
}

}  // namespace

std::variant<std::unique_ptr<EglSurfacelessContext>, std::string> EglSurfacelessContext::create() {
  // libepoxy aborts the process when it cannot find libEGL: look first.
  if (void* lib = dlopen("libEGL.so.1", RTLD_LAZY | RTLD_LOCAL)) {
    dlclose(lib);
  } else {
    return std::string("libEGL.so.1 cannot be loaded (install libegl1 and libegl-mesa0)");
  }
  const char* clientExtensions = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
  if (!hasExtension(clientExtensions, "EGL_EXT_platform_base") ||
      !hasExtension(clientExtensions, "EGL_MESA_platform_surfaceless")) {
    return std::string("EGL offers no surfaceless platform (EGL_MESA_platform_surfaceless)");
  }
  // The EXT entry point: through epoxy the EGL 1.5 eglGetPlatformDisplay aborts on Mesa.
  EGLDisplay display =
      eglGetPlatformDisplayEXT(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
  if (display == EGL_NO_DISPLAY) return eglError("eglGetPlatformDisplayEXT(surfaceless)");
  EGLint major = 0, minor = 0;
  if (!eglInitialize(display, &major, &minor)) return eglError("eglInitialize");
  if (!eglBindAPI(EGL_OPENGL_API)) return eglError("eglBindAPI(OpenGL)");

  // EGL_SURFACE_TYPE defaults to windows, which the surfaceless platform has none of.
  const EGLint configAttributes[] = {EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_RENDERABLE_TYPE,
                                     EGL_OPENGL_BIT, EGL_NONE};
  EGLConfig config = nullptr;
  EGLint count = 0;
  if (!eglChooseConfig(display, configAttributes, &config, 1, &count) || count < 1)
    return eglError("eglChooseConfig(OpenGL)");
  const EGLint contextAttributes[] = {EGL_CONTEXT_MAJOR_VERSION,
                                      3,
                                      EGL_CONTEXT_MINOR_VERSION,
                                      3,
                                      EGL_CONTEXT_OPENGL_PROFILE_MASK,
                                      EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                                      EGL_NONE};
  EGLContext context = eglCreateContext(display, config, EGL_NO_CONTEXT, contextAttributes);
  if (context == EGL_NO_CONTEXT) return eglError("eglCreateContext(OpenGL 3.3 core)");

  std::unique_ptr<EglSurfacelessContext> out(new EglSurfacelessContext());
  out->display_ = display;
  out->context_ = context;
  if (!out->makeCurrent()) return eglError("eglMakeCurrent(no surface)");
  return out;
}

EglSurfacelessContext::~EglSurfacelessContext() {
  if (!display_) return;
  if (eglGetCurrentContext() == context_)
    eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
  eglDestroyContext(display_, context_);
  // No eglTerminate: the display is shared by every context of the process.
}

bool EglSurfacelessContext::makeCurrent() {
  return eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_) == EGL_TRUE;
}

}  // namespace hes::render
