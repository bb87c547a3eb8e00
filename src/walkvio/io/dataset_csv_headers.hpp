#pragma once
// The CSV headers of the dataset layout (EuRoC/ASL + leg0, sim/dataset_writer.hpp): the exact
// text of each file's first line, without the newline, shared by the generator's writer (sim)
// and the bag export (ros).

#include <string>
#include <vector>

namespace walkvio::io {

std::string imuCsvHeader();
std::string groundTruthCsvHeader();
std::string jointStatesCsvHeader(const std::vector<std::string>& joint_names);
std::string contactsCsvHeader();
std::string footForcesCsvHeader();

}  // namespace walkvio::io
