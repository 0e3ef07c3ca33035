// The labels' bitmap font (harness/io/bitmap_font.hpp): well-formed glyphs, one per character, every
// character a label uses, and drawing that puts exactly the glyph's ink where it belongs.
#include <catch2/catch.hpp>

#include <set>
#include <string>

#include "harness/io/bitmap_font.hpp"

using namespace criminowl::harness;

namespace {

Image blank(int width, int height) {
  Image image;
  image.width = width;
  image.height = height;
  image.channels = 3;
  image.texels.assign(size_t(width) * size_t(height) * 3, 1.0f);
  return image;
}

size_t ink_pixels(const Image& image) {
  size_t count = 0;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) count += image.at(x, y, 0) < 0.5f;
  return count;
}

size_t ink_cells(const font::Glyph& g) {
  size_t count = 0;
  for (int row = 0; row < font::kCellHeight; ++row)
    for (int column = 0; column < font::kGlyphWidth; ++column) count += font::ink(g, row, column);
  return count;
}

std::string bitmap(const font::Glyph& g) {
  std::string bits;
  for (int row = 0; row < font::kCellHeight; ++row)
    for (int column = 0; column < font::kGlyphWidth; ++column) bits += font::ink(g, row, column) ? '#' : '.';
  return bits;
}

const std::string kDescenders = "gjpqy,;_|";

}  // namespace

TEST_CASE("bitmap_font: every glyph is 5 wide, ink or paper, descenders only below the baseline", "[io][bitmap_font]") {
  for (const font::Glyph& g : font::kGlyphs) {
    INFO("glyph '" << g.c << "'");
    for (int row = 0; row < font::kCellHeight; ++row) {
      const char* r = g.rows[row];
      if (r == nullptr) continue;
      CHECK(std::string(r).size() == size_t(font::kGlyphWidth));
      CHECK(std::string(r).find_first_not_of("#.") == std::string::npos);
      // Rows 7 and 8 hold descenders alone: a capital or digit with ink there would sit low.
      if (row >= font::kCapHeight && kDescenders.find(g.c) == std::string::npos)
        CHECK(std::string(r).find('#') == std::string::npos);
    }
    if (g.c != ' ') CHECK(ink_cells(g) > 0);
  }
}

TEST_CASE("bitmap_font: one glyph per character, no two alike", "[io][bitmap_font]") {
  std::set<char> characters;
  std::set<std::string> bitmaps;
  for (const font::Glyph& g : font::kGlyphs) {
    INFO("glyph '" << g.c << "'");
    CHECK(characters.insert(g.c).second);
    CHECK(bitmaps.insert(bitmap(g)).second);
    CHECK(bitmap(g) != bitmap(font::kMissingGlyph));
  }
}

TEST_CASE("bitmap_font: letters, digits and the labels' punctuation all have glyphs", "[io][bitmap_font]") {
  std::string wanted = " .,:;()[]-+/=_'%?!<>|#";
  for (char c = 'A'; c <= 'Z'; ++c) wanted += c;
  for (char c = 'a'; c <= 'z'; ++c) wanted += c;
  for (char c = '0'; c <= '9'; ++c) wanted += c;
  for (char c : wanted) {
    INFO("character '" << c << "'");
    CHECK(font::find_glyph(c) != nullptr);
  }
  CHECK(font::find_glyph('~') == nullptr);
  CHECK(font::find_glyph('\n') == nullptr);
}

TEST_CASE("bitmap_font: draw_text puts each glyph's ink, scaled, at its place", "[io][bitmap_font]") {
  const font::Glyph& a = *font::find_glyph('A');
  Image image = blank(40, 30);
  font::draw_text(image, 3, 2, "A", 2, {0, 0, 0});
  CHECK(ink_pixels(image) == 4 * ink_cells(a));
  for (int row = 0; row < font::kCellHeight; ++row)
    for (int column = 0; column < font::kGlyphWidth; ++column) {
      INFO("row " << row << ", column " << column);
      const bool expected = font::ink(a, row, column);
      CHECK((image.at(3 + 2 * column, 2 + 2 * row, 0) < 0.5f) == expected);
      CHECK((image.at(4 + 2 * column, 3 + 2 * row, 2) < 0.5f) == expected);
    }
  CHECK(image.at(2, 2, 0) == 1.0f);  // nothing left of the glyph

  // The second glyph starts kAdvance columns on; the width counts no column after the last.
  Image two = blank(40, 30);
  font::draw_text(two, 0, 0, "AA", 1, {0, 0, 0});
  CHECK(ink_pixels(two) == 2 * ink_cells(a));
  CHECK(font::text_width("AA", 1) == 2 * font::kAdvance - 1);
  CHECK(font::text_width("AA", 3) == 3 * (2 * font::kAdvance - 1));
  CHECK(font::text_width("", 2) == 0);
}

TEST_CASE("bitmap_font: text past the edges is clipped, an unknown character is a box", "[io][bitmap_font]") {
  Image image = blank(8, 6);
  font::draw_text(image, -3, -4, "WWW", 3, {0, 0, 0});  // mostly outside: must not write past the image
  font::draw_text(image, 6, 4, "M", 2, {0, 0, 0});
  CHECK(image.texels.size() == size_t(8 * 6 * 3));
  CHECK(ink_pixels(image) > 0);

  Image box = blank(10, 10);
  font::draw_text(box, 0, 0, "~", 1, {0, 0, 0});
  CHECK(ink_pixels(box) == ink_cells(font::kMissingGlyph));
}
