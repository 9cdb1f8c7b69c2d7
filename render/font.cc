#include "render/font.h"

#include <stb_truetype.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iterator>
#include <stdexcept>

namespace sliderlab::render {
namespace {

constexpr char32_t kFirstAscii = 32;
constexpr char32_t kLastAscii = 126;
constexpr char32_t kCombiningCircumflex = 0x302;
constexpr int kAtlasWidth = 1024;
constexpr int kSolidSize = 4;  // an opaque block in the atlas' corner

// Decodes one UTF-8 sequence at text[i], advancing i; malformed bytes read as '?'.
char32_t next_codepoint(std::string_view text, size_t& i) {
  const auto byte = [&](size_t k) { return static_cast<unsigned char>(text[k]); };
  const unsigned char lead = byte(i++);
  if (lead < 0x80) return lead;
  int extra = 0;
  char32_t value = 0;
  if ((lead & 0xE0) == 0xC0) {
    extra = 1;
    value = lead & 0x1Fu;
  } else if ((lead & 0xF0) == 0xE0) {
    extra = 2;
    value = lead & 0x0Fu;
  } else if ((lead & 0xF8) == 0xF0) {
    extra = 3;
    value = lead & 0x07u;
  } else {
    return '?';
  }
  for (int k = 0; k < extra; ++k) {
    if (i >= text.size() || (byte(i) & 0xC0) != 0x80) return '?';
    value = (value << 6) | (byte(i++) & 0x3Fu);
  }
  return value;
}

}  // namespace

std::filesystem::path dejavu_font_path(bool monospace, bool bold) {
  const std::filesystem::path folder = "/usr/share/fonts/truetype/dejavu";
  std::string name = monospace ? "DejaVuSansMono" : "DejaVuSans";
  if (bold) name += "-Bold";
  return folder / (name + ".ttf");
}

int FontAtlas::add_face(const std::filesystem::path& ttf, int pixel_height) {
  std::ifstream in(ttf, std::ios::binary);
  const std::vector<unsigned char> data((std::istreambuf_iterator<char>(in)),
                                        std::istreambuf_iterator<char>());
  stbtt_fontinfo info;
  if (data.empty() ||
      !stbtt_InitFont(&info, data.data(), stbtt_GetFontOffsetForIndex(data.data(), 0)))
    throw std::runtime_error(ttf.string() + ": cannot read font (install fonts-dejavu-core)");
  const float scale = stbtt_ScaleForPixelHeight(&info, static_cast<float>(pixel_height));
  Face face;
  face.pixel_height = pixel_height;
  int ascent = 0;
  int descent = 0;
  int line_gap = 0;
  stbtt_GetFontVMetrics(&info, &ascent, &descent, &line_gap);
  face.ascent = static_cast<float>(ascent) * scale;

  std::vector<char32_t> codepoints;
  for (char32_t c = kFirstAscii; c <= kLastAscii; ++c) codepoints.push_back(c);
  codepoints.push_back(kCombiningCircumflex);
  for (const char32_t codepoint : codepoints) {
    const int index = stbtt_FindGlyphIndex(&info, static_cast<int>(codepoint));
    int advance = 0;
    int left_bearing = 0;
    stbtt_GetGlyphHMetrics(&info, index, &advance, &left_bearing);
    int x0 = 0;
    int y0 = 0;
    int x1 = 0;
    int y1 = 0;
    stbtt_GetGlyphBitmapBox(&info, index, scale, scale, &x0, &y0, &x1, &y1);
    Glyph glyph;
    glyph.width = std::max(x1 - x0, 0);
    glyph.height = std::max(y1 - y0, 0);
    glyph.offset_x = x0;
    glyph.offset_y = y0;
    glyph.advance = static_cast<float>(advance) * scale;
    glyph.pixels.resize(static_cast<size_t>(glyph.width) * glyph.height);
    if (!glyph.pixels.empty())
      stbtt_MakeGlyphBitmap(&info, glyph.pixels.data(), glyph.width, glyph.height, glyph.width,
                            scale, scale, index);
    face.glyphs.push_back(std::move(glyph));
  }
  face.x_height_top = face.glyphs['x' - kFirstAscii].offset_y;
  faces_.push_back(std::move(face));
  return static_cast<int>(faces_.size()) - 1;
}

void FontAtlas::pack() {
  // shelves left to right, 1 px apart; the solid block goes first
  int shelf_x = 1 + kSolidSize + 1;
  int shelf_y = 1;
  int shelf_height = kSolidSize;
  for (Face& face : faces_)
    for (Glyph& glyph : face.glyphs) {
      if (shelf_x + glyph.width + 1 > kAtlasWidth) {
        shelf_x = 1;
        shelf_y += shelf_height + 1;
        shelf_height = 0;
      }
      glyph.atlas_x = shelf_x;
      glyph.atlas_y = shelf_y;
      shelf_x += glyph.width + 1;
      shelf_height = std::max(shelf_height, glyph.height);
    }
  width_ = kAtlasWidth;
  height_ = shelf_y + shelf_height + 1;
  bitmap_.assign(static_cast<size_t>(width_) * height_, 0);
  for (int y = 1; y <= kSolidSize; ++y)
    std::fill_n(bitmap_.begin() + std::ptrdiff_t{y} * width_ + 1, kSolidSize, std::uint8_t{255});
  solid_u_ = (1 + 0.5f * kSolidSize) / static_cast<float>(width_);
  solid_v_ = (1 + 0.5f * kSolidSize) / static_cast<float>(height_);
  for (Face& face : faces_)
    for (Glyph& glyph : face.glyphs) {
      for (int y = 0; y < glyph.height; ++y)
        std::copy_n(glyph.pixels.begin() + std::ptrdiff_t{y} * glyph.width, glyph.width,
                    bitmap_.begin() + std::ptrdiff_t{glyph.atlas_y + y} * width_ + glyph.atlas_x);
      glyph.pixels = {};
    }
}

const FontAtlas::Glyph& FontAtlas::find(const Face& face, char32_t codepoint) const {
  if (codepoint >= kFirstAscii && codepoint <= kLastAscii)
    return face.glyphs[codepoint - kFirstAscii];
  if (codepoint == kCombiningCircumflex) return face.glyphs.back();
  return face.glyphs['?' - kFirstAscii];
}

float FontAtlas::text_width(int face_index, std::string_view utf8) const {
  const Face& face = faces_[static_cast<size_t>(face_index)];
  float total = 0;
  for (size_t i = 0; i < utf8.size();) {
    const char32_t codepoint = next_codepoint(utf8, i);
    if (codepoint != kCombiningCircumflex) total += find(face, codepoint).advance;
  }
  return total;
}

void FontAtlas::layout(int face_index, float x, float baseline, std::string_view utf8,
                       std::vector<GlyphQuad>& quads) const {
  const Face& face = faces_[static_cast<size_t>(face_index)];
  const float inverse_width = 1.0f / static_cast<float>(width_);
  const float inverse_height = 1.0f / static_cast<float>(height_);
  const float base = std::round(baseline);
  float pen = x;
  const Glyph* previous = nullptr;
  float previous_left = 0;
  for (size_t i = 0; i < utf8.size();) {
    const char32_t codepoint = next_codepoint(utf8, i);
    const Glyph& glyph = find(face, codepoint);
    float left = std::round(pen) + static_cast<float>(glyph.offset_x);
    float top = base + static_cast<float>(glyph.offset_y);
    if (codepoint == kCombiningCircumflex && previous) {
      // centre the mark over the previous glyph, raised by how far that glyph rises above
      // the x-height (the mark is designed for lower case)
      left = std::round(previous_left + 0.5f * static_cast<float>(previous->width - glyph.width));
      top += static_cast<float>(std::min(0, previous->offset_y - face.x_height_top));
    } else {
      pen += glyph.advance;
      previous = &glyph;
      previous_left = left;
    }
    if (glyph.width <= 0 || glyph.height <= 0) continue;
    quads.push_back({left, top, left + static_cast<float>(glyph.width),
                     top + static_cast<float>(glyph.height),
                     static_cast<float>(glyph.atlas_x) * inverse_width,
                     static_cast<float>(glyph.atlas_y) * inverse_height,
                     static_cast<float>(glyph.atlas_x + glyph.width) * inverse_width,
                     static_cast<float>(glyph.atlas_y + glyph.height) * inverse_height});
  }
}

}  // namespace sliderlab::render
