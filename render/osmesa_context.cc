#include "render/osmesa_context.h"

#include <GL/osmesa.h>

#include <stdexcept>
#include <string>

namespace sliderlab::render {

OsmesaContext::OsmesaContext(int width, int height)
    : width_(width), height_(height), rgba_(static_cast<size_t>(width) * height * 4) {
  const int attributes[] = {OSMESA_FORMAT,
                            OSMESA_RGBA,
                            OSMESA_DEPTH_BITS,
                            24,
                            OSMESA_STENCIL_BITS,
                            0,
                            OSMESA_ACCUM_BITS,
                            0,
                            OSMESA_PROFILE,
                            OSMESA_COMPAT_PROFILE,
                            0};
  OSMesaContext context = OSMesaCreateContextAttribs(attributes, nullptr);
  if (!context) throw std::runtime_error("render: OSMesa could not create a GL context");
  context_ = context;
  if (!OSMesaMakeCurrent(context, rgba_.data(), GL_UNSIGNED_BYTE, width, height)) {
    OSMesaDestroyContext(context);
    throw std::runtime_error("render: OSMesa could not bind a " + std::to_string(width) + "x" +
                             std::to_string(height) + " buffer");
  }
}

bool OsmesaContext::make_current() noexcept {
  return OSMesaGetCurrentContext() == context_ ||
         OSMesaMakeCurrent(static_cast<OSMesaContext>(context_), rgba_.data(), GL_UNSIGNED_BYTE,
                           width_, height_);
}

OsmesaContext::~OsmesaContext() {
  if (OSMesaGetCurrentContext() == context_)
    OSMesaMakeCurrent(nullptr, nullptr, GL_UNSIGNED_BYTE, 0, 0);
  OSMesaDestroyContext(static_cast<OSMesaContext>(context_));
}

const std::uint8_t* OsmesaContext::finish() {
  glFinish();
  return rgba_.data();
}

}  // namespace sliderlab::render
