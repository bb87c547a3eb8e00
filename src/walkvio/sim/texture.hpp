#pragma once
// A tileable square grey texture with its box-filtered mip pyramid. Level 0 is the base image of
// size 2^k x 2^k; level l has size 2^(k-l) and texel (s, t) of level l averages the 2x2 texels
// (2s..2s+1, 2t..2t+1) of level l-1 (rounded). Texel coordinates wrap (the texture tiles).
// Each level is stored in 8x8 blocks (one 64-byte cache line each, blocks row-major, texels
// row-major inside a block) so that perspective lookups along any direction stay local;
// levels smaller than 8x8 are one block.

#include <cstddef>
#include <cstdint>
#include <vector>

namespace walkvio::sim {

class Texture {
 public:
  /// base: row-major (t * size + s) grey values, size = 2^size_log2 with 1 <= size_log2 <= 14.
  /// Throws walkvio::InvalidArgument if base has the wrong size.
  Texture(int size_log2, std::vector<std::uint8_t> base);

  int sizeLog2() const { return size_log2_; }
  int size() const { return 1 << size_log2_; }
  /// Number of levels, down to 1x1.
  int levels() const { return size_log2_ + 1; }
  /// Texels of a level ((size() >> level) squared) in the blocked layout, see blockedIndex().
  const std::uint8_t* level(int level) const { return data_.data() + offsets_[static_cast<std::size_t>(level)]; }

  /// Index of texel (s, t), already wrapped into [0, 2^log2_size), in the blocked layout of a
  /// level of side 2^log2_size.
  static int blockedIndex(int s, int t, int log2_size) {
    const int b = log2_size < 3 ? log2_size : 3;
    const int inner = (1 << b) - 1;
    return ((((t >> b) << (log2_size - b)) | (s >> b)) << (2 * b)) | ((t & inner) << b) | (s & inner);
  }

  /// Texel of a level at integer coordinates, wrapped into the texture.
  std::uint8_t texel(int level, int s, int t) const {
    const int log2_size = size_log2_ - level;
    const int mask = (1 << log2_size) - 1;
    return this->level(level)[blockedIndex(s & mask, t & mask, log2_size)];
  }

 private:
  int size_log2_;
  std::vector<std::uint8_t> data_;    // all levels, level 0 first
  std::vector<std::size_t> offsets_;  // start of each level in data_
};

}  // namespace walkvio::sim
