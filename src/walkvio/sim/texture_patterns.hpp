#pragma once
// Procedural, tileable grey patterns for the simulated courtyard: corner-rich wall textures
// (bricks, checkerboards, random rectangles, posters) and ground textures (paving tiles, cobbles).
// Every pattern is drawn with integer texel rectangles and discs that wrap around the borders, so
// the texture tiles seamlessly; all randomness comes from the Rng passed in.

#include <cstdint>

#include "walkvio/sim/rng.hpp"
#include "walkvio/sim/texture.hpp"

namespace walkvio::sim {

enum class PatternKind : std::uint8_t {
  kBricks,      ///< running-bond bricks with mortar lines (T-junctions)
  kChecker,     ///< checkerboard with random dark/light cell greys (X-junctions)
  kRectangles,  ///< overlapping random rectangles (L-corners)
  kPoster,      ///< framed poster: title blocks, a picture of blocks and discs, text lines
  kTiles,       ///< square paving tiles with grout, some split in two
  kCobbles,     ///< small random stones (discs and blocks) on a mid-grey bed
};

/// Draws one texture of 2^size_log2 texels per side (size_log2 in [5, 12]).
Texture makePatternTexture(PatternKind kind, int size_log2, Rng& rng);

}  // namespace walkvio::sim
