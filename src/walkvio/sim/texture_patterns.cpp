#include "walkvio/sim/texture_patterns.hpp"

#include <algorithm>
#include <cstddef>
#include <string>
#include <vector>

#include "walkvio/core/errors.hpp"

// Random draws are always sequenced through named variables: the evaluation order of function
// arguments is unspecified, and the same seed must give the same texture with every compiler.

namespace walkvio::sim {
namespace {

/// A square grey canvas whose drawing primitives wrap around the borders (a torus).
class Canvas {
 public:
  explicit Canvas(int size_log2)
      : size_log2_(size_log2), size_(1 << size_log2), texels_(static_cast<std::size_t>(size_) * size_, 0) {}

  int size() const { return size_; }

  void fill(int grey) { std::fill(texels_.begin(), texels_.end(), clampGrey(grey)); }

  /// Texels s in [s0, s0 + width), t in [t0, t0 + height), wrapped.
  void rect(int s0, int t0, int width, int height, int grey) {
    const std::uint8_t g = clampGrey(grey);
    for (int t = t0; t < t0 + height; ++t) {
      for (int s = s0; s < s0 + width; ++s) at(s, t) = g;
    }
  }

  /// Disc of radius r [texels] around (cs, ct), wrapped.
  void disc(int cs, int ct, int r, int grey) {
    const std::uint8_t g = clampGrey(grey);
    for (int dt = -r; dt <= r; ++dt) {
      for (int ds = -r; ds <= r; ++ds) {
        if (ds * ds + dt * dt <= r * r) at(cs + ds, ct + dt) = g;
      }
    }
  }

  /// Adds uniform noise in [-amplitude, amplitude] to every texel.
  void addNoise(int amplitude, Rng& rng) {
    for (auto& texel : texels_) texel = clampGrey(int{texel} + rng.uniformInt(-amplitude, amplitude));
  }

  Texture toTexture() && { return Texture(size_log2_, std::move(texels_)); }

 private:
  static std::uint8_t clampGrey(int grey) { return static_cast<std::uint8_t>(std::clamp(grey, 0, 255)); }
  std::uint8_t& at(int s, int t) {
    const int mask = size_ - 1;
    return texels_[static_cast<std::size_t>(((t & mask) << size_log2_) | (s & mask))];
  }

  int size_log2_;
  int size_;
  std::vector<std::uint8_t> texels_;
};

// Bricks: rows of height n/rows, bricks of twice that length, every other row shifted by half a
// brick; each brick gets its own grey around a base, mortar is one grey.
Texture makeBricks(int size_log2, Rng& rng) {
  Canvas canvas(size_log2);
  const int n = canvas.size();
  const int rows = rng.bernoulli(0.5) ? 8 : 16;
  const int brick_h = n / rows;
  const int brick_w = 2 * brick_h;
  const int mortar = std::max(2, brick_h / 8);
  const bool light_mortar = rng.bernoulli(0.5);
  canvas.fill(light_mortar ? rng.uniformInt(190, 225) : rng.uniformInt(35, 60));
  const int base = rng.uniformInt(95, 150);
  for (int row = 0; row < rows; ++row) {
    const int shift = (row % 2) * brick_w / 2;
    for (int col = 0; col < n / brick_w; ++col) {
      canvas.rect(shift + col * brick_w + mortar / 2, row * brick_h + mortar / 2, brick_w - mortar, brick_h - mortar,
                  base + rng.uniformInt(-45, 45));
    }
  }
  canvas.addNoise(4, rng);
  return std::move(canvas).toTexture();
}

// Checkerboard: cells x cells squares alternating between a dark and a light range of greys.
Texture makeChecker(int size_log2, Rng& rng) {
  Canvas canvas(size_log2);
  const int n = canvas.size();
  const int cells = rng.bernoulli(0.5) ? 8 : 16;
  const int cell = n / cells;
  for (int row = 0; row < cells; ++row) {
    for (int col = 0; col < cells; ++col) {
      const int grey = (row + col) % 2 == 0 ? rng.uniformInt(20, 90) : rng.uniformInt(160, 235);
      canvas.rect(col * cell, row * cell, cell, cell, grey);
    }
  }
  return std::move(canvas).toTexture();
}

// Random dark or light rectangles over a random background; later ones cover earlier ones.
Texture makeRectangles(int size_log2, Rng& rng) {
  Canvas canvas(size_log2);
  const int n = canvas.size();
  canvas.fill(rng.uniformInt(60, 190));
  const int count = rng.uniformInt(180, 240);
  for (int i = 0; i < count; ++i) {
    const int w = rng.uniformInt(n / 48, n / 10);
    const int h = rng.uniformInt(n / 48, n / 10);
    const int s0 = rng.uniformInt(0, n - 1);
    const int t0 = rng.uniformInt(0, n - 1);
    const int grey = rng.bernoulli(0.5) ? rng.uniformInt(0, 90) : rng.uniformInt(150, 255);
    canvas.rect(s0, t0, w, h, grey);
  }
  return std::move(canvas).toTexture();
}

// Poster: light paper, dark frame, a row of title blocks, a picture of blocks and discs, and lines
// of "words" (short dark blocks).
Texture makePoster(int size_log2, Rng& rng) {
  Canvas canvas(size_log2);
  const int n = canvas.size();
  const int paper = rng.uniformInt(195, 240);
  canvas.fill(rng.uniformInt(15, 60));
  const int frame = n / 32;
  canvas.rect(frame, frame, n - 2 * frame, n - 2 * frame, paper);
  const int margin = n / 12;
  // Title: a few large letters.
  int s = margin;
  const int title_h = n / 9;
  while (s < n - margin - n / 16) {
    const int w = rng.uniformInt(n / 24, n / 12);
    canvas.rect(s, margin, std::min(w, n - margin - s), title_h, rng.uniformInt(10, 80));
    s += w + rng.uniformInt(n / 64, n / 24);
  }
  // Picture: a mid-grey panel with blocks and discs.
  const int pic_t = margin + title_h + n / 24;
  const int pic_h = n / 3;
  canvas.rect(margin, pic_t, n - 2 * margin, pic_h, rng.uniformInt(70, 170));
  for (int i = 0; i < 14; ++i) {
    const int w = rng.uniformInt(n / 20, n / 6);
    const int h = rng.uniformInt(n / 20, pic_h / 2);
    const int s0 = rng.uniformInt(margin, n - margin - w);
    const int t0 = rng.uniformInt(pic_t, pic_t + pic_h - h);
    canvas.rect(s0, t0, w, h, rng.uniformInt(0, 255));
  }
  for (int i = 0; i < 4; ++i) {
    const int r = rng.uniformInt(n / 40, n / 14);
    const int cs = rng.uniformInt(margin + r, n - margin - r);
    const int ct = rng.uniformInt(pic_t + r, pic_t + pic_h - r);
    canvas.disc(cs, ct, r, rng.uniformInt(0, 255));
  }
  // Text lines.
  const int line_h = n / 28;
  for (int t = pic_t + pic_h + n / 24; t + line_h < n - margin; t += 2 * line_h) {
    int word_s = margin;
    while (true) {
      const int w = rng.uniformInt(n / 40, n / 8);
      if (word_s + w > n - margin) break;
      canvas.rect(word_s, t, w, line_h, rng.uniformInt(20, 90));
      word_s += w + rng.uniformInt(n / 50, n / 30);
    }
  }
  return std::move(canvas).toTexture();
}

// Paving: tiles x tiles square tiles with grout joints; a third of the tiles are split in two.
Texture makeTiles(int size_log2, Rng& rng) {
  Canvas canvas(size_log2);
  const int n = canvas.size();
  const int tiles = rng.bernoulli(0.5) ? 4 : 8;
  const int tile = n / tiles;
  const int grout = std::max(3, tile / 14);
  canvas.fill(rng.uniformInt(45, 80));
  const int base = rng.uniformInt(120, 175);
  for (int row = 0; row < tiles; ++row) {
    for (int col = 0; col < tiles; ++col) {
      const int s0 = col * tile + grout / 2;
      const int t0 = row * tile + grout / 2;
      const int inner = tile - grout;
      if (rng.bernoulli(0.33)) {
        const int half = (inner - grout) / 2;
        canvas.rect(s0, t0, half, inner, base + rng.uniformInt(-50, 50));
        canvas.rect(s0 + half + grout, t0, inner - half - grout, inner, base + rng.uniformInt(-50, 50));
      } else {
        canvas.rect(s0, t0, inner, inner, base + rng.uniformInt(-50, 50));
      }
    }
  }
  canvas.addNoise(3, rng);
  return std::move(canvas).toTexture();
}

// Cobbles: stones of a few centimetres (discs and blocks) scattered densely on a bed.
Texture makeCobbles(int size_log2, Rng& rng) {
  Canvas canvas(size_log2);
  const int n = canvas.size();
  canvas.fill(rng.uniformInt(85, 130));
  const int count = (n / 16) * (n / 16) / 4;
  for (int i = 0; i < count; ++i) {
    const int grey = rng.bernoulli(0.5) ? rng.uniformInt(20, 80) : rng.uniformInt(150, 235);
    const bool round = rng.bernoulli(0.5);
    const int s0 = rng.uniformInt(0, n - 1);
    const int t0 = rng.uniformInt(0, n - 1);
    if (round) {
      canvas.disc(s0, t0, rng.uniformInt(n / 50, n / 22), grey);
    } else {
      const int w = rng.uniformInt(n / 32, n / 12);
      canvas.rect(s0, t0, w, rng.uniformInt(n / 32, n / 12), grey);
    }
  }
  canvas.addNoise(4, rng);
  return std::move(canvas).toTexture();
}

}  // namespace

Texture makePatternTexture(PatternKind kind, int size_log2, Rng& rng) {
  if (size_log2 < 5 || size_log2 > 12) {
    throw InvalidArgument("makePatternTexture: size_log2 must be in [5, 12], got " + std::to_string(size_log2));
  }
  switch (kind) {
    case PatternKind::kBricks:
      return makeBricks(size_log2, rng);
    case PatternKind::kChecker:
      return makeChecker(size_log2, rng);
    case PatternKind::kRectangles:
      return makeRectangles(size_log2, rng);
    case PatternKind::kPoster:
      return makePoster(size_log2, rng);
    case PatternKind::kTiles:
      return makeTiles(size_log2, rng);
    case PatternKind::kCobbles:
      return makeCobbles(size_log2, rng);
  }
  throw InvalidArgument("makePatternTexture: unknown pattern kind");
}

}  // namespace walkvio::sim
