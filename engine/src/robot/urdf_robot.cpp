// A robot file pointing at a URDF -> SerialArm. URDF through urdfdom, meshes through assimp: no XML or STL by hand.
// Collision shapes become capsules that contain them (the checks stay conservative):
//   cylinder: the capsule on its axis with its radius; sphere: a capsule of length 0;
//   box: on its longest axis, radius the half-diagonal of its cross-section (every corner inside);
//   mesh: on the principal axis of its vertices, from the lowest to the highest projection, radius the largest
//         distance of a vertex from that axis (every vertex projects inside the segment, so it lies inside).
#include "urdf_robot.hpp"

#include <assimp/DefaultIOSystem.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <tinyxml.h>
#include <urdf_parser/urdf_parser.h>

#include <Eigen/Eigenvalues>
#include <assimp/Importer.hpp>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <random>
#include <set>
#include <sstream>

#include "c2g/common/geometry.hpp"
#include "c2g/robot/serial_arm.hpp"

namespace c2g {

namespace fs = std::filesystem;

namespace {

Eigen::Isometry3d to_isometry(const urdf::Pose& p) {
  double x, y, z, w;
  p.rotation.getQuaternion(x, y, z, w);
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = Eigen::Quaterniond(w, x, y, z).normalized().toRotationMatrix();
  t.translation() = Eigen::Vector3d(p.position.x, p.position.y, p.position.z);
  return t;
}

Eigen::Vector3d to_vector(const urdf::Vector3& v) { return {v.x, v.y, v.z}; }

// A regular file of at most kMaxRobotFileBytes (a path such as /dev/zero would otherwise be read for ever).
constexpr std::uintmax_t kMaxRobotFileBytes = 256u * 1024u * 1024u;

void check_regular(const std::string& path, const std::string& what) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) throw InputError(what + ": " + path + " is not a readable file");
  if (fs::file_size(path, ec) > kMaxRobotFileBytes) throw InputError(what + ": " + path + " is larger than 256 MiB");
}

std::string read_text(const std::string& path, const std::string& what) {
  check_regular(path, what);
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(what + ": cannot open " + path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// The URDF a robot file's `urdf:` key names, relative to the robot file's folder unless absolute.
fs::path urdf_path_of(const fs::path& robot_dir, const std::string& urdf_key) {
  return fs::path(urdf_key).is_absolute() ? fs::path(urdf_key) : robot_dir / urdf_key;
}

// urdfdom links each link to its children and their joints by shared_ptr, and lets a joint name its own child as
// parent: the model of such a URDF is a cycle that is never freed. The model handed out cuts those pointers when it
// is dropped.
void cut_links(urdf::ModelInterface& m) {
  for (auto& [name, link] : m.links_)
    if (link) {
      link->child_links.clear();
      link->child_joints.clear();
      link->parent_joint.reset();
    }
}

// urdfdom keeps a model's links in shared_ptr cycles when its joints loop, and drops such a model without cutting them
// when parsing fails later (a fuzzed upload leaked it, and a server would leak on every such request): the joints'
// parent graph is checked first, with the XML parser urdfdom itself uses. Each joint names a parent and a child link,
// no link is the child of two joints, and following parents from any link never comes back to it.
void check_joint_tree(const std::string& xml, const std::string& where) {
  TiXmlDocument doc;
  doc.Parse(xml.c_str());
  const TiXmlElement* robot = doc.Error() ? nullptr : doc.FirstChildElement("robot");
  if (robot == nullptr) throw InputError(where + ": not a URDF (no <robot> element in XML)");
  std::map<std::string, std::string> parent_of;  // child link -> parent link
  for (const TiXmlElement* j = robot->FirstChildElement("joint"); j; j = j->NextSiblingElement("joint")) {
    const char* name = j->Attribute("name");
    const TiXmlElement* p = j->FirstChildElement("parent");
    const TiXmlElement* c = j->FirstChildElement("child");
    const char* parent = p ? p->Attribute("link") : nullptr;
    const char* child = c ? c->Attribute("link") : nullptr;
    if (!parent || !child)
      throw InputError(where + ": not a URDF (joint '" + (name ? name : "") + "' has no parent or child link)");
    if (!parent_of.emplace(child, parent).second)
      throw InputError(where + ": not a URDF (link '" + std::string(child) + "' is the child of two joints)");
  }
  // Walk up from each link once: 1 = on the current walk, 2 = known to reach a root.
  std::map<std::string, int> state;
  for (const auto& start : parent_of) {
    std::vector<std::string> walk;
    std::string at = start.first;
    while (true) {
      int& s = state[at];
      if (s == 2) break;
      if (s == 1) throw InputError(where + ": the links' parents form a loop at link '" + at + "'");
      s = 1;
      walk.push_back(at);
      const auto up = parent_of.find(at);
      if (up == parent_of.end()) break;
      at = up->second;
    }
    for (const auto& l : walk) state[l] = 2;
  }
}

urdf::ModelInterfaceSharedPtr read_urdf(const fs::path& path, const std::string& what) {
  const std::string xml = read_text(path.string(), what);
  check_joint_tree(xml, path.string());
  urdf::ModelInterfaceSharedPtr parsed;
  try {
    parsed = urdf::parseURDF(xml);
  } catch (const std::exception&) {
    parsed.reset();
  }
  if (!parsed || !parsed->getRoot()) {
    if (parsed) cut_links(*parsed);
    throw InputError(path.string() + ": not a URDF (urdfdom could not read it)");
  }
  urdf::ModelInterface* raw = parsed.get();
  return urdf::ModelInterfaceSharedPtr(raw, [parsed](urdf::ModelInterface* m) mutable {
    cut_links(*m);
    parsed.reset();
  });
}

// A link's collision shapes (urdfdom keeps the first one apart as well).
std::vector<urdf::CollisionSharedPtr> collision_shapes(const urdf::Link& link) {
  std::vector<urdf::CollisionSharedPtr> shapes = link.collision_array;
  if (shapes.empty() && link.collision) shapes.push_back(link.collision);
  return shapes;
}

// True when `path`, with symbolic links followed, lies inside the folder `root`.
bool inside(const std::string& path, const std::string& root) {
  std::error_code ec;
  const fs::path rel = fs::weakly_canonical(path, ec).lexically_relative(fs::weakly_canonical(root, ec));
  return !ec && !rel.empty() && *rel.begin() != "..";
}

// With a files root (a robot sent to a server with its files), every file read must lie inside it.
void check_inside(const std::string& path, const std::string& root, const std::string& what) {
  if (!root.empty() && !inside(path, root))
    throw InputError(what + ": names a file outside the files sent with the robot (" + path + ")");
}

// package://PKG/rest, file://abs, or a path relative to the URDF's folder. PKG is looked for as the URDF's folder or
// one above it named PKG, then as PKG/ inside each folder of $C2G_PACKAGE_PATH (colon-separated).
std::string resolve_mesh(const std::string& uri, const fs::path& urdf_dir, const std::string& what) {
  const std::string pkg = "package://", file = "file://";
  if (uri.rfind(file, 0) == 0) return uri.substr(file.size());
  if (uri.rfind(pkg, 0) != 0) return fs::path(uri).is_absolute() ? uri : (urdf_dir / uri).string();
  const std::string rest = uri.substr(pkg.size());
  const auto slash = rest.find('/');
  const std::string name = rest.substr(0, slash), inside = slash == std::string::npos ? "" : rest.substr(slash + 1);
  std::vector<fs::path> tried;
  for (fs::path d = urdf_dir; !d.empty(); d = d.parent_path()) {
    if (d.filename() == name) {
      tried.push_back(d);
      if (fs::exists(d / inside)) return (d / inside).string();
    }
    if (d == d.parent_path()) break;
  }
  if (const char* env = std::getenv("C2G_PACKAGE_PATH")) {
    std::stringstream ss(env);
    std::string dir;
    while (std::getline(ss, dir, ':')) {
      if (dir.empty()) continue;
      tried.push_back(fs::path(dir) / name);
      if (fs::exists(fs::path(dir) / name / inside)) return (fs::path(dir) / name / inside).string();
    }
  }
  std::string where;
  for (const auto& t : tried) where += " " + t.string();
  throw InputError(what + ": cannot find package '" + name + "' for " + uri +
                   (where.empty() ? " (add the folder that holds it to the package path: C2G_PACKAGE_PATH, or c2g's "
                                    "--package-path)"
                                  : "; looked in" + where));
}

// Assimp opens more files than the mesh (an OBJ's material library, a glTF's buffers): with a files root, each of them
// must be a regular file inside it too.
class ConfinedIOSystem : public Assimp::DefaultIOSystem {
 public:
  explicit ConfinedIOSystem(std::string root) : root_(std::move(root)) {}
  bool Exists(const char* file) const override { return allowed(file) && DefaultIOSystem::Exists(file); }
  Assimp::IOStream* Open(const char* file, const char* mode) override {
    return allowed(file) ? DefaultIOSystem::Open(file, mode) : nullptr;
  }

 private:
  bool allowed(const char* file) const {
    std::error_code ec;
    return fs::is_regular_file(file, ec) && inside(file, root_);
  }
  std::string root_;
};

std::vector<Eigen::Vector3d> mesh_vertices(const std::string& path, const Eigen::Vector3d& scale,
                                           const std::string& what, std::vector<unsigned>* triangles,
                                           const std::string& files_root) {
  check_regular(path, what);
  Assimp::Importer importer;
  if (!files_root.empty()) importer.SetIOHandler(new ConfinedIOSystem(files_root));  // the importer owns it
  const aiScene* scene = importer.ReadFile(path, aiProcess_JoinIdenticalVertices);
  if (!scene) throw InputError(what + ": cannot read mesh " + path + ": " + importer.GetErrorString());
  std::vector<Eigen::Vector3d> out;
  // Each node's meshes in the file's own frame: the node transforms down to the root.
  std::vector<std::pair<const aiNode*, aiMatrix4x4>> stack{{scene->mRootNode, scene->mRootNode->mTransformation}};
  while (!stack.empty()) {
    auto [node, m] = stack.back();
    stack.pop_back();
    for (unsigned i = 0; i < node->mNumMeshes; ++i) {
      const aiMesh* mesh = scene->mMeshes[node->mMeshes[i]];
      const auto first = static_cast<unsigned>(out.size());
      for (unsigned f = 0; f < mesh->mNumFaces; ++f)
        if (mesh->mFaces[f].mNumIndices == 3)
          for (unsigned k = 0; k < 3; ++k) triangles->push_back(first + mesh->mFaces[f].mIndices[k]);
      for (unsigned v = 0; v < mesh->mNumVertices; ++v) {
        const aiVector3D p = m * mesh->mVertices[v];
        out.push_back(Eigen::Vector3d(p.x, p.y, p.z).cwiseProduct(scale));
      }
    }
    for (unsigned c = 0; c < node->mNumChildren; ++c)
      stack.push_back({node->mChildren[c], m * node->mChildren[c]->mTransformation});
  }
  if (out.empty()) throw InputError(what + ": mesh " + path + " has no vertices");
  for (const auto& p : out)
    if (!p.allFinite() || p.cwiseAbs().maxCoeff() > kMaxCoordinate)
      throw InputError(what + ": mesh " + path + " has a vertex that is not finite or beyond 1e6 m");
  return out;
}

}  // namespace

Capsule capsule_around(const std::vector<Eigen::Vector3d>& points) {
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const auto& p : points) mean += p;
  mean /= static_cast<double>(points.size());
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (const auto& p : points) cov += (p - mean) * (p - mean).transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov);
  const Eigen::Vector3d u = eig.eigenvectors().col(2).normalized();  // largest eigenvalue last
  double lo = std::numeric_limits<double>::infinity(), hi = -lo, r = 0;
  for (const auto& p : points) {
    const double s = (p - mean).dot(u);
    lo = std::min(lo, s);
    hi = std::max(hi, s);
    r = std::max(r, (p - mean - s * u).norm());
  }
  return {mean + lo * u, mean + hi * u, r * (1 + 1e-12) + 1e-12};  // rounding: every point stays inside
}

namespace {

// Volume enclosed by a closed triangle mesh (sum of signed tetrahedra from the origin).
double mesh_volume(const std::vector<Eigen::Vector3d>& v, const std::vector<unsigned>& tri) {
  double sum = 0;
  for (std::size_t i = 0; i + 2 < tri.size(); i += 3) sum += v[tri[i]].dot(v[tri[i + 1]].cross(v[tri[i + 2]]));
  return std::abs(sum) / 6;
}

struct Shape {
  std::vector<Capsule> capsules;
  std::string name;
  double volume;
};

// The capsules of one URDF collision element, in its link's frame.
Shape shape_capsules(const urdf::Collision& c, const fs::path& urdf_dir, const std::string& what,
                     const std::string& files_root) {
  const Eigen::Isometry3d at = to_isometry(c.origin);
  if (!c.geometry) throw InputError(what + ": a collision element without geometry");
  switch (c.geometry->type) {
    case urdf::Geometry::SPHERE: {
      const auto& s = static_cast<const urdf::Sphere&>(*c.geometry);
      return {{{at.translation(), at.translation(), s.radius}}, "sphere", 4.0 / 3.0 * M_PI * std::pow(s.radius, 3)};
    }
    case urdf::Geometry::CYLINDER: {
      const auto& s = static_cast<const urdf::Cylinder&>(*c.geometry);
      return {{{at * Eigen::Vector3d(0, 0, -s.length / 2), at * Eigen::Vector3d(0, 0, s.length / 2), s.radius}},
              "cylinder",
              M_PI * s.radius * s.radius * s.length};
    }
    case urdf::Geometry::BOX: {
      const Eigen::Vector3d d = to_vector(static_cast<const urdf::Box&>(*c.geometry).dim) / 2;
      int k = 0;
      d.maxCoeff(&k);
      Eigen::Vector3d e = Eigen::Vector3d::Zero(), rest = d;
      e[k] = d[k];
      rest[k] = 0;
      return {{{at * -e, at * e, rest.norm()}}, "box", 8 * d.x() * d.y() * d.z()};
    }
    case urdf::Geometry::MESH: {
      const auto& m = static_cast<const urdf::Mesh&>(*c.geometry);
      const std::string path = resolve_mesh(m.filename, urdf_dir, what);
      check_inside(path, files_root, what);
      std::vector<unsigned> tri;
      std::vector<Eigen::Vector3d> pts = mesh_vertices(path, to_vector(m.scale), what, &tri, files_root);
      for (auto& p : pts) p = at * p;
      return {{capsule_around(pts)}, "mesh " + fs::path(path).filename().string(), mesh_volume(pts, tri)};
    }
  }
  throw InputError(what + ": unknown collision geometry");
}

}  // namespace

std::shared_ptr<RobotModel> load_urdf_robot(const YAML::Node& root, const Reader& r, const std::string& source,
                                            const std::string& files_root) {
  const fs::path robot_dir = fs::path(source).parent_path();
  const std::string urdf_key = r.need(root, "urdf", "urdf").as<std::string>("");
  if (urdf_key.empty()) r.fail("urdf", "must name a URDF file");
  const fs::path urdf_path = urdf_path_of(robot_dir, urdf_key);
  check_inside(urdf_path.string(), files_root, source + ": key 'urdf'");
  const urdf::ModelInterfaceSharedPtr model = read_urdf(urdf_path, source + ": key 'urdf'");
  const std::string u = urdf_path.string();

  auto string_key = [&](const char* key, const std::string& fallback) {
    return root[key] ? root[key].as<std::string>("") : fallback;
  };
  const std::string base_link = string_key("base_link", model->getRoot()->name);
  if (!model->getLink(base_link)) r.fail("base_link", "no link '" + base_link + "' in " + u);
  std::string tip_link = string_key("tip_link", "");
  if (tip_link.empty()) {
    std::vector<std::string> leaves;
    for (const auto& [name, link] : model->links_)
      if (link->child_joints.empty()) leaves.push_back(name);
    if (leaves.size() != 1)
      r.fail("tip_link", "required: " + u + " has " + std::to_string(leaves.size()) + " leaf links");
    tip_link = leaves[0];
  }
  if (!model->getLink(tip_link)) r.fail("tip_link", "no link '" + tip_link + "' in " + u);

  // The chain, base to tip: walk up from the tip.
  std::vector<urdf::JointConstSharedPtr> chain;
  for (auto link = model->getLink(tip_link); link->name != base_link;) {
    if (!link->parent_joint)
      throw InputError(u + ": no chain from link '" + base_link + "' to link '" + tip_link + "'");
    chain.push_back(link->parent_joint);  // ends: read_urdf refused loops (check_joint_tree)
    link = model->getLink(link->parent_joint->parent_link_name);
    if (!link) throw InputError(u + ": no chain from link '" + base_link + "' to link '" + tip_link + "'");
  }
  std::reverse(chain.begin(), chain.end());

  // Planned joints, in C-map axis order.
  const YAML::Node jn = r.need(root, "joints", "joints");
  if (!jn.IsSequence() || jn.size() < 2 || jn.size() > 3) r.fail("joints", "must list 2 or 3 planned joints");
  std::map<std::string, int> planned;
  for (std::size_t i = 0; i < jn.size(); ++i) {
    const std::string name = jn[i].as<std::string>("");
    if (planned.count(name)) r.fail("joints", "joint '" + name + "' is listed twice");
    planned[name] = static_cast<int>(i);
  }
  std::map<std::string, urdf::JointConstSharedPtr> in_chain;
  for (const auto& j : chain) in_chain[j->name] = j;
  for (const auto& [name, q] : planned)
    if (!in_chain.count(name))
      r.fail("joints", "'" + name + "' is not a joint of the chain " + base_link + " -> " + tip_link);

  // Links that branch off the chain (a camera on the upper arm, fingers beside the tool frame) move with the chain
  // link they hang from: their joints are held at fixed values too, and their shapes are checked like the chain's.
  std::set<std::string> chain_links{base_link};
  for (const auto& j : chain) chain_links.insert(j->child_link_name);
  std::map<std::string, urdf::JointConstSharedPtr> in_branch;
  std::vector<std::string> todo(chain_links.begin(), chain_links.end());
  while (!todo.empty()) {
    const auto link = model->getLink(todo.back());
    todo.pop_back();
    for (const auto& cj : link->child_joints) {
      if (in_chain.count(cj->name) || chain_links.count(cj->child_link_name)) continue;
      in_branch[cj->name] = cj;
      todo.push_back(cj->child_link_name);
    }
  }
  std::map<std::string, double> fixed;
  if (root["fixed"]) {
    if (!root["fixed"].IsMap()) r.fail("fixed", "must map joint names to values (radians or metres)");
    for (const auto& kv : root["fixed"]) {
      const std::string name = kv.first.as<std::string>("");
      if (!in_chain.count(name) && !in_branch.count(name))
        r.fail("fixed." + name, "not a joint of the chain " + base_link + " -> " + tip_link + " or of a link on it");
      if (planned.count(name)) r.fail("fixed." + name, "is a planned joint");
      fixed[name] = r.number(kv.second, "fixed." + name);
    }
  }
  std::map<std::string, JointLimit> narrower;
  if (root["limits"]) {
    if (!root["limits"].IsMap()) r.fail("limits", "must map planned joint names to [min, max]");
    for (const auto& kv : root["limits"]) {
      const std::string name = kv.first.as<std::string>("");
      if (!planned.count(name)) r.fail("limits." + name, "not a planned joint");
      const auto v = r.vec(kv.second, 2, "limits." + name);
      if (v[0] >= v[1]) r.fail("limits." + name, "min must be below max");
      narrower[name] = {v[0], v[1]};
    }
  }

  // joint_limits: as MoveIt's joint_limits.yaml spells it; overrides the URDF's <limit velocity>.
  std::map<std::string, std::pair<double, double>> timing;
  if (root["joint_limits"]) {
    if (!root["joint_limits"].IsMap()) r.fail("joint_limits", "must map planned joint names to limits");
    for (const auto& kv : root["joint_limits"]) {
      const std::string name = kv.first.as<std::string>(""), key = "joint_limits." + name;
      if (!planned.count(name)) r.fail(key, "not a planned joint");
      double v = NAN, a = NAN;
      if (kv.second["max_velocity"]) v = r.positive(kv.second["max_velocity"], key + ".max_velocity");
      if (kv.second["max_acceleration"]) a = r.positive(kv.second["max_acceleration"], key + ".max_acceleration");
      timing[name] = {v, a};
    }
  }

  SerialArm::Definition d;
  d.name = source;
  d.limits.resize(planned.size());
  const fs::path urdf_dir = urdf_path.parent_path();
  // Walk the chain: `at` is the transform from the current frame (-1: base, k: after planned joint k) to the link.
  int frame = -1;
  Eigen::Isometry3d at = Eigen::Isometry3d::Identity();
  std::vector<std::string> body_links;
  auto add_link_bodies = [&](const std::string& link_name, const Eigen::Isometry3d& at) {
    for (const auto& c : collision_shapes(*model->getLink(link_name))) {
      const Shape shape = shape_capsules(*c, urdf_dir, u + ": link '" + link_name + "'", files_root);
      for (const Capsule& cap : shape.capsules) {
        if (!(cap.radius >= 0) || !std::isfinite(cap.radius) || cap.radius > kMaxCoordinate)
          throw InputError(u + ": link '" + link_name + "': a collision shape with a size that is not finite");
        d.bodies.push_back({link_name, frame, at * cap.a, at * cap.b, cap.radius, shape.name, shape.volume});
      }
    }
  };
  // The value a held joint has: its `fixed` value (default 0), or for a mimic joint its formula over the joint it
  // follows, down the mimic chain. A joint that follows a planned joint moves with it and cannot be held.
  std::function<double(const std::string&, int)> held_value = [&](const std::string& name, int depth) -> double {
    const auto j = model->getJoint(name);
    const std::string what = u + ": joint '" + name + "'";
    if (!j) throw InputError(what + ": mimicked, but not in the URDF");
    if (planned.count(name)) throw InputError(what + ": is planned, so a joint that mimics it would move with it");
    if (!j->mimic) return fixed.count(name) ? fixed[name] : 0.0;
    if (depth > 16) throw InputError(what + ": a mimic chain of more than 16 joints (a cycle?)");
    if (fixed.count(name))
      r.fail("fixed." + name, "is a mimic joint: its value follows '" + j->mimic->joint_name + "'");
    if (planned.count(j->mimic->joint_name))
      throw InputError(what + ": mimics planned joint '" + j->mimic->joint_name + "', which would move it");
    return j->mimic->multiplier * held_value(j->mimic->joint_name, depth + 1) + j->mimic->offset;
  };
  // A joint off the chain or a non-planned one on it: its transform at its fixed value.
  auto held = [&](const urdf::JointConstSharedPtr& j) {
    const std::string what = u + ": joint '" + j->name + "'";
    Eigen::Isometry3d t = to_isometry(j->parent_to_joint_origin_transform);
    if (j->type == urdf::Joint::FIXED) return t;
    if (j->type == urdf::Joint::FLOATING || j->type == urdf::Joint::PLANAR || j->type == urdf::Joint::UNKNOWN)
      throw InputError(what + ": floating, planar or unknown joints cannot be part of the robot's checked links");
    Eigen::Vector3d axis = to_vector(j->axis);
    if (!(axis.norm() > 1e-9)) throw InputError(what + ": axis has zero length");
    axis.normalize();
    const double v = held_value(j->name, 0);
    d.fixed.push_back({j->name, v});
    if (j->type == urdf::Joint::PRISMATIC) return Eigen::Isometry3d(t * Eigen::Translation3d(v * axis));
    return Eigen::Isometry3d(t * Eigen::AngleAxisd(v, axis));
  };
  // A tree (read_urdf refused loops and second parents): each branch joint is reached once.
  std::function<void(const std::string&, const Eigen::Isometry3d&)> add_branches = [&](const std::string& link_name,
                                                                                       const Eigen::Isometry3d& at) {
    const auto link = model->getLink(link_name);
    if (!link) return;
    for (const auto& cj : link->child_joints) {
      if (!in_branch.count(cj->name)) continue;
      const Eigen::Isometry3d t = at * held(cj);
      add_link_bodies(cj->child_link_name, t);
      add_branches(cj->child_link_name, t);
    }
  };
  add_link_bodies(base_link, at);
  add_branches(base_link, at);
  for (const auto& j : chain) {
    const std::string what = u + ": joint '" + j->name + "'";
    if (j->mimic) throw InputError(what + ": mimic joints are not supported in the planned chain");
    const Eigen::Isometry3d origin = to_isometry(j->parent_to_joint_origin_transform);
    Eigen::Vector3d axis = to_vector(j->axis);
    const bool movable = j->type != urdf::Joint::FIXED;
    if (movable &&
        (j->type == urdf::Joint::FLOATING || j->type == urdf::Joint::PLANAR || j->type == urdf::Joint::UNKNOWN))
      throw InputError(what + ": floating, planar or unknown joints cannot be part of the chain");
    if (movable && !(axis.norm() > 1e-9)) throw InputError(what + ": axis has zero length");
    if (movable) axis.normalize();
    auto it = planned.find(j->name);
    if (it != planned.end()) {
      if (j->type != urdf::Joint::REVOLUTE && j->type != urdf::Joint::CONTINUOUS)
        throw InputError(what + ": a planned joint must be revolute (it is prismatic)");
      JointLimit lim{-INFINITY, INFINITY};
      if (j->type == urdf::Joint::REVOLUTE) {
        if (!j->limits) throw InputError(what + ": a revolute joint without <limit>");
        lim = {j->limits->lower, j->limits->upper};
      }
      if (narrower.count(j->name)) {
        const JointLimit n = narrower[j->name];
        if (n.min < lim.min || n.max > lim.max)
          r.fail("limits." + j->name, "must lie within the URDF's limits [" + std::to_string(lim.min) + ", " +
                                          std::to_string(lim.max) + "]");
        lim = n;
      }
      if (!std::isfinite(lim.min) || !std::isfinite(lim.max))
        r.fail("limits." + j->name, "required: '" + j->name + "' is continuous (give [min, max] in radians)");
      if (lim.min >= lim.max) throw InputError(what + ": <limit> lower must be below upper");
      if (j->limits && j->limits->velocity > 0 && std::isfinite(j->limits->velocity))
        lim.max_velocity = j->limits->velocity;
      if (timing.count(j->name)) {
        const auto& [v, a] = timing[j->name];
        if (!std::isnan(v)) lim.max_velocity = v;
        if (!std::isnan(a)) lim.max_acceleration = a;
      }
      d.limits[static_cast<std::size_t>(it->second)] = lim;
      d.joints.push_back({j->name, at * origin, axis, it->second});
      frame = static_cast<int>(d.joints.size()) - 1;
      at = Eigen::Isometry3d::Identity();
    } else {
      at = at * held(j);
    }
    add_link_bodies(j->child_link_name, at);
    add_branches(j->child_link_name, at);
  }
  if (d.bodies.empty()) throw InputError(u + ": no collision geometry on the chain " + base_link + " -> " + tip_link);
  auto in_range = [](const Eigen::Vector3d& v) { return v.allFinite() && v.cwiseAbs().maxCoeff() <= kMaxCoordinate; };
  for (const auto& b : d.bodies)
    if (!in_range(b.a) || !in_range(b.b) || !(b.radius <= kMaxCoordinate))
      throw InputError(u + ": link '" + b.link + "': a number that is not finite or beyond 1e6 m");
  for (const auto& j : d.joints)
    if (!in_range(j.origin.translation()) || !j.origin.linear().allFinite() || !j.axis.allFinite())
      throw InputError(u + ": joint '" + j.name + "': a number that is not finite or beyond 1e6 m");

  // Base, table, C-map cells.
  if (root["base"]) {
    const YAML::Node b = root["base"];
    const auto p = r.vec(b.IsMap() ? r.need(b, "xyz", "base.xyz") : b, 3, b.IsMap() ? "base.xyz" : "base");
    d.base.translation() = Eigen::Vector3d(p[0], p[1], p[2]);
    if (b.IsMap() && b["rpy"]) {
      const auto rpy = r.vec(b["rpy"], 3, "base.rpy");
      d.base.linear() =
          (Eigen::AngleAxisd(rpy[2], Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(rpy[1], Eigen::Vector3d::UnitY()) *
           Eigen::AngleAxisd(rpy[0], Eigen::Vector3d::UnitX()))
              .toRotationMatrix();
    }
  }
  if (root["table"]) d.table_z = r.number(r.need(root["table"], "z", "table.z"), "table.z");
  const YAML::Node cells_node = r.need(r.need(root, "cmap", "cmap"), "cells", "cmap.cells");
  if (!cells_node.IsSequence() || cells_node.size() != planned.size())
    r.fail("cmap.cells", "must list " + std::to_string(planned.size()) + " cell counts");
  for (std::size_t i = 0; i < planned.size(); ++i) {
    const double c = r.number(cells_node[i], "cmap.cells");
    if (c < 2 || c > 512 || c != std::floor(c)) r.fail("cmap.cells", "each count must be an integer in [2, 512]");
    d.cells.push_back(static_cast<int>(c));
  }

  // Self-collision: bodies of different frames whose links are not joined by a joint, less the listed pairs and
  // those that touch at every one of 64 random configurations (fixed seed).
  std::set<std::pair<std::string, std::string>> skip, listed;
  for (const auto& [name, j] : in_branch) in_chain[name] = j;  // every joint of a checked link
  for (const auto& [name, j] : in_chain) {
    skip.insert({j->parent_link_name, j->child_link_name});
    skip.insert({j->child_link_name, j->parent_link_name});
  }
  if (root["disable_collisions"]) {
    const YAML::Node dc = root["disable_collisions"];
    if (!dc.IsSequence()) r.fail("disable_collisions", "must list [link_a, link_b] pairs");
    for (std::size_t i = 0; i < dc.size(); ++i) {
      const std::string p = "disable_collisions[" + std::to_string(i) + "]";
      if (!dc[i].IsSequence() || dc[i].size() != 2) r.fail(p, "must be [link_a, link_b]");
      const std::string a = dc[i][0].as<std::string>(""), b = dc[i][1].as<std::string>("");
      for (const auto& l : {a, b})
        if (!model->getLink(l)) r.fail(p, "no link '" + l + "' in " + u);
      skip.insert({a, b});
      skip.insert({b, a});
      listed.insert({a, b});
      listed.insert({b, a});
    }
  }
  std::vector<std::pair<int, int>> candidates;
  for (std::size_t i = 0; i < d.bodies.size(); ++i)
    for (std::size_t k = i + 1; k < d.bodies.size(); ++k) {
      const auto &a = d.bodies[i], &b = d.bodies[k];
      if (a.frame == b.frame || a.link == b.link) continue;
      if (skip.count({a.link, b.link})) {
        const bool by_file = listed.count({a.link, b.link}) > 0;
        d.excluded.push_back({a.link, b.link, by_file ? "listed in disable_collisions" : "joined by a joint"});
        continue;
      }
      candidates.push_back({static_cast<int>(i), static_cast<int>(k)});
    }
  const SerialArm probe(d);
  std::mt19937_64 rng(1);
  std::vector<int> touching(candidates.size(), 0);
  for (int s = 0; s < 64; ++s) {
    Config q(probe.dof());
    for (int j = 0; j < q.size(); ++j) {
      const auto& l = d.limits[static_cast<std::size_t>(j)];
      q[j] = std::uniform_real_distribution<double>(l.min, l.max)(rng);
    }
    const auto bodies = probe.bodies(q);
    for (std::size_t c = 0; c < candidates.size(); ++c) {
      const Capsule &a = bodies[static_cast<std::size_t>(candidates[c].first)],
                    &b = bodies[static_cast<std::size_t>(candidates[c].second)];
      const double rr = a.radius + b.radius;
      touching[c] += segment_segment_distance2(a.a, a.b, b.a, b.b) < rr * rr;
    }
  }
  for (std::size_t c = 0; c < candidates.size(); ++c) {
    if (touching[c] < 64) {
      d.self_pairs.push_back(candidates[c]);
    } else {
      d.excluded.push_back({d.bodies[static_cast<std::size_t>(candidates[c].first)].link,
                            d.bodies[static_cast<std::size_t>(candidates[c].second)].link,
                            "touching at every one of 64 random configurations"});
    }
  }
  return std::make_shared<SerialArm>(std::move(d));
}

std::vector<std::pair<std::string, std::string>> robot_file_assets(const std::string& robot_file) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(robot_file);
  } catch (const YAML::Exception& e) {
    throw InputError(robot_file + ": not valid YAML: " + e.what());
  }
  if (!root.IsMap() || !root["urdf"]) return {};
  const fs::path dir = fs::path(robot_file).parent_path();
  const std::string urdf_key = root["urdf"].as<std::string>("");
  const fs::path urdf_path = urdf_path_of(dir, urdf_key);
  const urdf::ModelInterfaceSharedPtr model = read_urdf(urdf_path, robot_file + ": key 'urdf'");
  std::vector<std::string> paths{urdf_path.string()};
  for (const auto& [name, link] : model->links_) {
    for (const auto& c : collision_shapes(*link))
      if (c && c->geometry && c->geometry->type == urdf::Geometry::MESH)
        paths.push_back(resolve_mesh(static_cast<const urdf::Mesh&>(*c->geometry).filename, urdf_path.parent_path(),
                                     urdf_path.string() + ": link '" + name + "'"));
  }
  std::vector<std::pair<std::string, std::string>> out;
  const fs::path base = fs::weakly_canonical(dir.empty() ? fs::path(".") : dir);
  const fs::path plain_base = fs::absolute(dir.empty() ? fs::path(".") : dir).lexically_normal();
  // Named from the robot file's folder on, so that package://<that folder>/... resolves on the server too.
  const fs::path folder = plain_base.filename().empty() ? fs::path("robot") : plain_base.filename();
  for (const auto& p : paths) {
    // Inside the folder after links are followed; named as the robot file and the URDF spell it (a link's name).
    const fs::path rel = fs::absolute(p).lexically_normal().lexically_relative(plain_base);
    if (!inside(p, base.string()) || rel.empty() || *rel.begin() == "..")
      throw InputError(p + " lies outside the robot file's folder " + base.string() +
                       ": a server is sent the files under that folder only (put the robot file at the package root)");
    const std::string name = (folder / rel).string();
    bool seen = false;
    for (const auto& o : out) seen = seen || o.first == name;
    if (!seen) out.push_back({name, p});
  }
  return out;
}

}  // namespace c2g
