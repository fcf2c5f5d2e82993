#include "sim/internal/gl_context.h"

#include <GL/osmesa.h>

#include <array>
#include <cstdlib>
#include <stdexcept>
#include <string>

#include "sim/internal/gl.h"

namespace semloc::sim::internal {

struct GlContext::Impl {
  OSMesaContext context = nullptr;
  // OSMesaMakeCurrent insists on a colour buffer even though every pass draws into FBOs.
  std::array<unsigned char, 4> dummy_buffer = {};
};

GlContext::GlContext() : impl_(std::make_unique<Impl>()) {
  setenv("LP_NUM_THREADS", "2", /*overwrite=*/0);
  const int attributes[] = {OSMESA_FORMAT,
                            OSMESA_RGBA,
                            OSMESA_DEPTH_BITS,
                            0,
                            OSMESA_STENCIL_BITS,
                            0,
                            OSMESA_ACCUM_BITS,
                            0,
                            OSMESA_PROFILE,
                            OSMESA_CORE_PROFILE,
                            OSMESA_CONTEXT_MAJOR_VERSION,
                            3,
                            OSMESA_CONTEXT_MINOR_VERSION,
                            3,
                            0};
  impl_->context = OSMesaCreateContextAttribs(attributes, nullptr);
  if (impl_->context == nullptr) {
    throw std::runtime_error(
        "OSMesaCreateContextAttribs failed: could not create an OpenGL 3.3 core-profile "
        "offscreen context (is Mesa's libOSMesa with llvmpipe installed?)");
  }
  MakeCurrent();
  GLint major = 0, minor = 0;
  glGetIntegerv(GL_MAJOR_VERSION, &major);
  glGetIntegerv(GL_MINOR_VERSION, &minor);
  if (major * 10 + minor < 45) {
    OSMesaDestroyContext(impl_->context);
    throw std::runtime_error("OSMesa gave an OpenGL " + std::to_string(major) + "." +
                             std::to_string(minor) +
                             " context; the renderer needs 4.5 (clip control, storage buffers)");
  }
}

GlContext::~GlContext() {
  if (impl_->context == nullptr) return;
  // Unbind first so this thread is not left with a destroyed context current.
  if (OSMesaGetCurrentContext() == impl_->context) {
    OSMesaMakeCurrent(nullptr, nullptr, GL_UNSIGNED_BYTE, 0, 0);
  }
  OSMesaDestroyContext(impl_->context);
}

void GlContext::MakeCurrent() {
  if (OSMesaGetCurrentContext() == impl_->context) return;
  if (!OSMesaMakeCurrent(impl_->context, impl_->dummy_buffer.data(), GL_UNSIGNED_BYTE, 1, 1)) {
    throw std::runtime_error("OSMesaMakeCurrent failed");
  }
}

void* GlContext::GetProcAddress(const char* name) const {
  return reinterpret_cast<void*>(OSMesaGetProcAddress(name));
}

}  // namespace semloc::sim::internal
