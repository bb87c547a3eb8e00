#include "walkvio/bench/config.hpp"

#include "walkvio/core/errors.hpp"

namespace walkvio::bench {

std::vector<std::pair<std::string, std::string>> suiteSequences(const std::string& suite) {
  std::vector<std::pair<std::string, std::string>> sequences;
  if (suite == "paper") {
    for (const char* path : {"square", "circle", "figure8"}) {
      for (const char* motion : {"small", "large"}) sequences.emplace_back(path, motion);
    }
  } else if (suite == "quick") {
    sequences = {{"circle", "small"}, {"circle", "large"}};
  } else {
    throw InvalidArgument("bench suite: unknown suite '" + suite + "' (paper or quick)");
  }
  return sequences;
}

double suiteDefaultSeconds(const std::string& suite) {
  suiteSequences(suite);  // rejects an unknown name
  return suite == "paper" ? 30.0 : 20.0;
}

}  // namespace walkvio::bench
