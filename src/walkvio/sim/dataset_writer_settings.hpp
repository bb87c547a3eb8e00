#pragma once
// body.yaml of a generated sequence: the extrinsics (T_body_cam0, T_body_cam1, T_body_base) and
// every generator setting with the seed, so the sequence can be regenerated bit for bit.

#include <string>
#include <vector>

#include "walkvio/sim/dataset_writer.hpp"
#include "walkvio/sim/generator.hpp"

namespace walkvio::sim {

/// The text of body.yaml. `sources` are parsed and copied under `sources.<role>`.
/// Throws walkvio::ParseError for a source file that cannot be read as YAML.
std::string bodyYaml(const sim::Generator& generator, const std::vector<SourceFile>& sources);

}  // namespace walkvio::sim
