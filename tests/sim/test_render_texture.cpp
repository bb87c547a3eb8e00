#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <vector>

#include "walkvio/core/errors.hpp"
#include "walkvio/sim/rng.hpp"
#include "walkvio/sim/texture.hpp"
#include "walkvio/sim/texture_patterns.hpp"

namespace walkvio::sim {
namespace {

TEST(RenderTexture, MipLevelsAverageTheirFourParentTexels) {
  std::vector<std::uint8_t> base(64 * 64);
  for (std::size_t i = 0; i < base.size(); ++i) base[i] = static_cast<std::uint8_t>((i * 37 + (i >> 6) * 11) % 256);
  const Texture texture(6, base);
  ASSERT_EQ(texture.levels(), 7);
  for (int l = 1; l < texture.levels(); ++l) {
    const int size = texture.size() >> l;
    for (int t = 0; t < size; ++t) {
      for (int s = 0; s < size; ++s) {
        const int sum = texture.texel(l - 1, 2 * s, 2 * t) + texture.texel(l - 1, 2 * s + 1, 2 * t) +
                        texture.texel(l - 1, 2 * s, 2 * t + 1) + texture.texel(l - 1, 2 * s + 1, 2 * t + 1);
        ASSERT_EQ(texture.texel(l, s, t), (sum + 2) / 4) << "level " << l;
      }
    }
  }
  // Coordinates wrap: the texture tiles.
  EXPECT_EQ(texture.texel(0, -1, 64 + 3), base[3 * 64 + 63]);
  EXPECT_THROW(Texture(6, std::vector<std::uint8_t>(100)), InvalidArgument);
  EXPECT_THROW(Texture(0, std::vector<std::uint8_t>(1)), InvalidArgument);
}

TEST(RenderTexture, PatternsAreDeterministicAndHaveContrast) {
  for (const PatternKind kind : {PatternKind::kBricks, PatternKind::kChecker, PatternKind::kRectangles,
                                 PatternKind::kPoster, PatternKind::kTiles, PatternKind::kCobbles}) {
    Rng rng_a(7), rng_b(7), rng_c(8);
    const Texture a = makePatternTexture(kind, 8, rng_a);
    const Texture b = makePatternTexture(kind, 8, rng_b);
    const Texture c = makePatternTexture(kind, 8, rng_c);
    const std::size_t n = 256 * 256;
    EXPECT_TRUE(std::equal(a.level(0), a.level(0) + n, b.level(0)));
    EXPECT_FALSE(std::equal(a.level(0), a.level(0) + n, c.level(0)));
    // Corner-rich patterns need strong edges: the darkest and brightest texels differ by > 100.
    const auto [lo, hi] = std::minmax_element(a.level(0), a.level(0) + n);
    EXPECT_GT(*hi - *lo, 100) << static_cast<int>(kind);
  }
  Rng rng(1);
  EXPECT_THROW(makePatternTexture(PatternKind::kBricks, 3, rng), InvalidArgument);
}

}  // namespace
}  // namespace walkvio::sim
