#include "walkvio/legs/detail/kdl_model.hpp"

#include <urdf_model/model.h>
#include <urdf_parser/urdf_parser.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

#include "walkvio/core/errors.hpp"

namespace walkvio::legs::detail {
namespace {

KDL::Vector toKdl(const urdf::Vector3& v) { return KDL::Vector(v.x, v.y, v.z); }

KDL::Frame toKdl(const urdf::Pose& pose) {
  const urdf::Rotation& r = pose.rotation;
  return KDL::Frame(KDL::Rotation::Quaternion(r.x, r.y, r.z, r.w), toKdl(pose.position));
}

std::string readFile(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    throw ParseError(path, "URDF file not found");
  }
  std::ifstream in(path);
  std::stringstream buffer;
  buffer << in.rdbuf();
  if (!in) throw ParseError(path, "cannot read the URDF file");
  return buffer.str();
}

urdf::ModelInterfaceSharedPtr parse(const std::string& path) {
  const std::string xml = readFile(path);
  urdf::ModelInterfaceSharedPtr model;
  try {
    model = urdf::parseURDF(xml);
  } catch (const std::exception& e) {
    throw ParseError(path, std::string("not a valid URDF: ") + e.what());
  }
  if (!model || !model->getRoot()) {
    throw ParseError(path, "not a valid URDF (urdfdom rejected it, see its message above)");
  }
  return model;
}

// Adds the segments below `link` (depth first) to the tree.
void addChildren(const std::string& path, const urdf::LinkConstSharedPtr& link, KdlModel* out) {
  for (const urdf::LinkSharedPtr& child : link->child_links) {
    const urdf::JointSharedPtr& joint = child->parent_joint;
    const KDL::Frame T_parent_child = toKdl(joint->parent_to_joint_origin_transform);
    KDL::Joint kdl_joint(joint->name, KDL::Joint::Fixed);
    switch (joint->type) {
      case urdf::Joint::REVOLUTE:
      case urdf::Joint::CONTINUOUS:
      case urdf::Joint::PRISMATIC: {
        const KDL::Vector axis_joint = toKdl(joint->axis);
        if (axis_joint.Norm() < 1e-9) {
          throw ParseError(path, "joint '" + joint->name + "' has a zero axis");
        }
        const KDL::Joint::JointType type =
            joint->type == urdf::Joint::PRISMATIC ? KDL::Joint::TransAxis : KDL::Joint::RotAxis;
        kdl_joint = KDL::Joint(joint->name, T_parent_child.p,
                               T_parent_child.M * (axis_joint / axis_joint.Norm()), type);
        JointLimits limits;
        if (joint->type != urdf::Joint::CONTINUOUS && joint->limits) {
          limits.lower = joint->limits->lower;
          limits.upper = joint->limits->upper;
        }
        out->movable_joints[joint->name] = limits;
        break;
      }
      case urdf::Joint::FIXED:
        break;
      default:  // floating, planar, unknown
        out->unsupported_joints.insert(joint->name);
        break;
    }
    out->tree.addSegment(KDL::Segment(child->name, kdl_joint, T_parent_child), link->name);
    addChildren(path, child, out);
  }
}

}  // namespace

Rigid toRigid(const KDL::Frame& F) {
  Rigid T;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) T.R(r, c) = F.M(r, c);
    T.t(r) = F.p(r);
  }
  return T;
}

KdlModel loadKdlModel(const std::string& urdf_path) {
  const urdf::ModelInterfaceSharedPtr model = parse(urdf_path);
  KdlModel out{KDL::Tree(model->getRoot()->name), {}, {}};
  addChildren(urdf_path, model->getRoot(), &out);
  return out;
}

std::optional<KDL::Chain> chainDownTo(const KDL::Tree& tree, const std::string& root_link,
                                      const std::string& tip_link) {
  const KDL::SegmentMap& segments = tree.getSegments();
  if (segments.find(root_link) == segments.end()) return std::nullopt;
  const std::string& tree_root = tree.getRootSegment()->first;
  std::vector<const KDL::Segment*> upward;
  auto it = segments.find(tip_link);
  if (it == segments.end()) return std::nullopt;
  while (it->first != root_link) {
    if (it->first == tree_root) return std::nullopt;  // root_link is not above tip_link
    upward.push_back(&GetTreeElementSegment(it->second));
    it = GetTreeElementParent(it->second);
  }
  KDL::Chain chain;
  std::for_each(upward.rbegin(), upward.rend(),
                [&chain](const KDL::Segment* s) { chain.addSegment(*s); });
  return chain;
}

std::vector<std::string> movableJointNames(const KDL::Chain& chain) {
  std::vector<std::string> names;
  for (const KDL::Segment& segment : chain.segments) {
    if (segment.getJoint().getType() != KDL::Joint::Fixed) {
      names.push_back(segment.getJoint().getName());
    }
  }
  return names;
}

}  // namespace walkvio::legs::detail
