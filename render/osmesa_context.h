// The off-screen GL context: Mesa's OSMesa (llvmpipe; no display, no GPU) drawing into a
// buffer in memory. The only place a GL context is created and destroyed.
#pragma once

#include <cstdint>
#include <vector>

namespace sliderlab::render {

class OsmesaContext {
 public:
  // Creates a compatibility-profile context with a depth buffer and makes it current on
  // this thread. Throws std::runtime_error if OSMesa cannot provide one.
  OsmesaContext(int width, int height);
  ~OsmesaContext();
  OsmesaContext(const OsmesaContext&) = delete;
  OsmesaContext& operator=(const OsmesaContext&) = delete;

  // Makes this context current on the calling thread, if it is not already; false if
  // OSMesa refuses.
  bool make_current() noexcept;
  int width() const { return width_; }
  int height() const { return height_; }
  // Waits for GL to finish; returns the RGBA pixels, bottom row first.
  const std::uint8_t* finish();

 private:
  int width_;
  int height_;
  void* context_ = nullptr;  // OSMesaContext, opaque so that callers see no GL
  std::vector<std::uint8_t> rgba_;
};

}  // namespace sliderlab::render
