#include "walkvio/io/dataset_csv_headers.hpp"

#include "walkvio/core/types.hpp"

namespace walkvio::io {

std::string imuCsvHeader() {
  return "#timestamp [ns],w_RS_S_x [rad s^-1],w_RS_S_y [rad s^-1],w_RS_S_z [rad s^-1],"
         "a_RS_S_x [m s^-2],a_RS_S_y [m s^-2],a_RS_S_z [m s^-2]";
}

std::string groundTruthCsvHeader() {
  return "#timestamp, p_RS_R_x [m], p_RS_R_y [m], p_RS_R_z [m], q_RS_w [], q_RS_x [], q_RS_y [], "
         "q_RS_z [], v_RS_R_x [m s^-1], v_RS_R_y [m s^-1], v_RS_R_z [m s^-1], b_w_RS_S_x [rad "
         "s^-1], "
         "b_w_RS_S_y [rad s^-1], b_w_RS_S_z [rad s^-1], b_a_RS_S_x [m s^-2], b_a_RS_S_y [m s^-2], "
         "b_a_RS_S_z [m s^-2]";
}

std::string jointStatesCsvHeader(const std::vector<std::string>& joint_names) {
  std::string s = "#timestamp [ns]";
  for (const std::string& n : joint_names) s += "," + n;
  for (const std::string& n : joint_names) s += "," + n + "_vel";
  return s;
}

std::string contactsCsvHeader() {
  std::string s = "#timestamp [ns]";
  for (const std::string& leg : legNames()) s += "," + leg;
  return s;
}

std::string footForcesCsvHeader() {
  std::string s = "#timestamp [ns]";
  for (const std::string& leg : legNames()) {
    for (const char* axis : {"fx", "fy", "fz"}) s += "," + leg + "_" + axis + " [N]";
  }
  return s;
}

}  // namespace walkvio::io
