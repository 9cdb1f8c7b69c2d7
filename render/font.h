// Text for frames: TrueType faces rasterised once by stb_truetype into one alpha atlas,
// laid out as pixel-aligned quads (crisp, and identical on every frame). No GL here: the
// renderer uploads the atlas and draws the quads.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string_view>
#include <vector>

namespace sliderlab::render {

// A glyph's place in the image (px) and in the atlas (texture coordinates, 0..1).
struct GlyphQuad {
  float x0, y0, x1, y1;
  float u0, v0, u1, v1;
};

class FontAtlas {
 public:
  // Adds a face at pixel_height with printable ASCII and U+0302 (combining circumflex, for
  // F̂); returns its index. Throws std::runtime_error if the font cannot be read.
  int add_face(const std::filesystem::path& ttf, int pixel_height);
  // Packs every face added so far into the atlas bitmap.
  void pack();

  int width() const { return width_; }
  int height() const { return height_; }
  const std::vector<std::uint8_t>& bitmap() const { return bitmap_; }  // alpha, top row first
  // texture coordinates of a fully opaque texel, for solid quads drawn with the same texture
  float solid_u() const { return solid_u_; }
  float solid_v() const { return solid_v_; }

  int pixel_height(int face) const { return faces_[static_cast<size_t>(face)].pixel_height; }
  float ascent(int face) const { return faces_[static_cast<size_t>(face)].ascent; }
  float text_width(int face, std::string_view utf8) const;
  // Appends one quad per visible glyph of UTF-8 text with its baseline at image row
  // `baseline` and its pen starting at column x.
  void layout(int face, float x, float baseline, std::string_view utf8,
              std::vector<GlyphQuad>& quads) const;

 private:
  struct Glyph {
    int width = 0;
    int height = 0;
    int offset_x = 0;  // bitmap's left edge from the pen, px
    int offset_y = 0;  // bitmap's top edge from the baseline, px (negative: above)
    float advance = 0;
    int atlas_x = 0;
    int atlas_y = 0;
    std::vector<std::uint8_t> pixels;  // until packed
  };
  struct Face {
    int pixel_height = 0;
    float ascent = 0;
    int x_height_top = 0;       // offset_y of 'x': where combining marks expect to sit
    std::vector<Glyph> glyphs;  // printable ASCII, then U+0302
  };
  const Glyph& find(const Face& face, char32_t codepoint) const;

  std::vector<Face> faces_;
  int width_ = 0;
  int height_ = 0;
  std::vector<std::uint8_t> bitmap_;
  float solid_u_ = 0;
  float solid_v_ = 0;
};

// The DejaVu faces frames use (package fonts-dejavu-core).
std::filesystem::path dejavu_font_path(bool monospace, bool bold);

}  // namespace sliderlab::render
