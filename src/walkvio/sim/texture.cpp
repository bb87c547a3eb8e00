#include "walkvio/sim/texture.hpp"

#include <string>
#include <utility>

#include "walkvio/core/errors.hpp"

namespace walkvio::sim {

Texture::Texture(int size_log2, std::vector<std::uint8_t> base) : size_log2_(size_log2) {
  if (size_log2 < 1 || size_log2 > 14) {
    throw InvalidArgument("Texture: size_log2 must be in [1, 14], got " + std::to_string(size_log2));
  }
  const std::size_t size = std::size_t{1} << size_log2;
  if (base.size() != size * size) {
    throw InvalidArgument("Texture: base has " + std::to_string(base.size()) + " texels, expected " +
                          std::to_string(size * size));
  }
  std::size_t total = 0;
  for (int l = 0; l <= size_log2; ++l) {
    offsets_.push_back(total);
    const std::size_t level_size = std::size_t{1} << (size_log2 - l);
    total += level_size * level_size;
  }
  // Build the pyramid row-major, then store every level blocked.
  std::vector<std::uint8_t> row_major = std::move(base);
  row_major.resize(total);
  for (int l = 1; l <= size_log2; ++l) {
    const std::size_t child_size = std::size_t{1} << (size_log2 - l);
    const std::size_t parent_size = 2 * child_size;
    const std::size_t parent = offsets_[static_cast<std::size_t>(l - 1)];
    const std::size_t child = offsets_[static_cast<std::size_t>(l)];
    for (std::size_t t = 0; t < child_size; ++t) {
      for (std::size_t s = 0; s < child_size; ++s) {
        const std::size_t p = parent + 2 * t * parent_size + 2 * s;
        const unsigned sum = unsigned{row_major[p]} + row_major[p + 1] + row_major[p + parent_size] +
                             row_major[p + parent_size + 1];
        row_major[child + t * child_size + s] = static_cast<std::uint8_t>((sum + 2) / 4);
      }
    }
  }
  data_.resize(total);
  for (int l = 0; l <= size_log2; ++l) {
    const int log2_size = size_log2 - l;
    const int level_size = 1 << log2_size;
    const std::size_t offset = offsets_[static_cast<std::size_t>(l)];
    for (int t = 0; t < level_size; ++t) {
      for (int s = 0; s < level_size; ++s) {
        data_[offset + static_cast<std::size_t>(blockedIndex(s, t, log2_size))] =
            row_major[offset + static_cast<std::size_t>(t) * static_cast<std::size_t>(level_size) +
                      static_cast<std::size_t>(s)];
      }
    }
  }
}

}  // namespace walkvio::sim
