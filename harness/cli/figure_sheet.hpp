// `criminowl figures`: the sheet a figure is laid out on. Tiles of one size in a grid, each with
// its caption in a strip below it, the figure's title above them all, dark text on white
// (harness/io/bitmap_font.hpp). The layout is a function of the tile size, the tile count and the
// columns alone, so a test can find every tile of a figure it did not draw.
//
//   gutter | title strip
//   gutter | tile | gutter | tile | gutter      each row: tile, caption strip, gutter
//          | caption       | caption
#pragma once

#include <algorithm>
#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "harness/io/bitmap_font.hpp"
#include "harness/io/image_io.hpp"

namespace criminowl::cli {

inline constexpr glm::vec3 kSheetPaper{1.0f, 1.0f, 1.0f};
inline constexpr glm::vec3 kSheetInk{0.08f, 0.08f, 0.08f};

struct SheetLayout {
  int tile_width = 0, tile_height = 0;
  int tiles = 0, columns = 0, rows = 0;
  int scale = 1;                           // of the text: 1 below 256-pixel tiles, 2 below 384, then 3
  int gutter = 0, caption = 0, title = 0;  // strip sizes in pixels
  int width = 0, height = 0;               // of the whole sheet

  int tile_x(int i) const { return gutter + (i % columns) * (tile_width + gutter); }
  int tile_y(int i) const { return gutter + title + (i / columns) * (tile_height + caption + gutter); }
  int caption_y(int i) const { return tile_y(i) + tile_height + 2 * scale; }  // the top of its text
};

inline SheetLayout sheet_layout(int tile_width, int tile_height, int tiles, int columns) {
  if (tile_width < 1 || tile_height < 1 || tiles < 1 || columns < 1)
    throw std::invalid_argument("sheet_layout: tile size, tile count and columns must be positive");
  SheetLayout s;
  s.tile_width = tile_width;
  s.tile_height = tile_height;
  s.tiles = tiles;
  s.columns = std::min(columns, tiles);
  s.rows = (tiles + s.columns - 1) / s.columns;
  s.scale = std::clamp(tile_width / 128, 1, 3);
  s.gutter = 4 * s.scale;
  s.caption = (harness::font::kLineHeight + 2) * s.scale;
  s.title = (harness::font::kLineHeight + 2) * s.scale;
  s.width = s.columns * tile_width + (s.columns + 1) * s.gutter;
  s.height = s.gutter + s.title + s.rows * (tile_height + s.caption + s.gutter);
  return s;
}

// One tile: an RGB image of display values in [0, 1] (sRGB-encoded colour, or data shown as is),
// and its caption.
struct Tile {
  harness::Image image;
  std::string label;
};

// The largest scale up to `scale` at which text fits `width` pixels (1 when none does: it is clipped).
inline int fitting_scale(const std::string& text, int width, int scale) {
  while (scale > 1 && harness::font::text_width(text, scale) > width) --scale;
  return scale;
}

// The figure: title, tiles in `columns` columns, captions. Every tile must have the size of the first.
inline harness::Image compose_sheet(const std::string& title, const std::vector<Tile>& tiles, int columns) {
  if (tiles.empty()) throw std::invalid_argument("compose_sheet: no tiles");
  const SheetLayout s = sheet_layout(tiles[0].image.width, tiles[0].image.height, int(tiles.size()), columns);
  harness::Image sheet;
  sheet.width = s.width;
  sheet.height = s.height;
  sheet.channels = 3;
  sheet.texels.resize(size_t(s.width) * size_t(s.height) * 3);
  for (size_t i = 0; i < sheet.texels.size(); ++i) sheet.texels[i] = kSheetPaper[int(i % 3)];
  const int text_room = s.width - 2 * s.gutter;
  // One caption scale for the sheet: the largest at which every caption fits its tile.
  int caption_scale = s.scale;
  for (const Tile& tile : tiles)
    caption_scale = std::min(caption_scale, fitting_scale(tile.label, s.tile_width, s.scale));
  harness::font::draw_text(sheet, s.gutter, s.gutter + s.scale, title, fitting_scale(title, text_room, s.scale),
                           kSheetInk);
  for (int i = 0; i < s.tiles; ++i) {
    const Tile& tile = tiles[size_t(i)];
    if (tile.image.width != s.tile_width || tile.image.height != s.tile_height || tile.image.channels != 3)
      throw std::invalid_argument("compose_sheet: tile \"" + tile.label + "\" is not RGB of the first tile's size");
    const int x0 = s.tile_x(i), y0 = s.tile_y(i);
    for (int y = 0; y < s.tile_height; ++y)
      for (int x = 0; x < s.tile_width; ++x)
        for (int c = 0; c < 3; ++c) sheet.at(x0 + x, y0 + y, c) = tile.image.at(x, y, c);
    // Clipped to its own column: a caption too long even at scale 1 does not run into the next.
    harness::Image strip;
    strip.width = s.tile_width;
    strip.height = harness::font::kLineHeight * s.scale;
    strip.channels = 3;
    strip.texels.assign(size_t(strip.width) * size_t(strip.height) * 3, 0.0f);
    for (size_t k = 0; k < strip.texels.size(); ++k) strip.texels[k] = kSheetPaper[int(k % 3)];
    harness::font::draw_text(strip, 0, 0, tile.label, caption_scale, kSheetInk);
    for (int y = 0; y < strip.height; ++y)
      for (int x = 0; x < strip.width; ++x)
        for (int c = 0; c < 3; ++c) sheet.at(x0 + x, s.caption_y(i) + y, c) = strip.at(x, y, c);
  }
  return sheet;
}

}  // namespace criminowl::cli
