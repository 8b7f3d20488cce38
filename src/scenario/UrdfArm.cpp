// URDF -> ManipulatorParameters: the chain walked from the root link, fixed links merged into the
// body before them, every frame composed into the base's orientation at zero joint angles.
#include "scenario/UrdfArm.h"

#include <console_bridge/console.h>
#include <tinyxml.h>
#include <urdf_parser/urdf_parser.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <map>
#include <mutex>
#include <optional>
#include <set>
#include <utility>
#include <vector>

#include "base/InputFile.h"
#include "base/SignificantDigits.h"
#include "model/RigidInertia.h"
#include "scenario/UrdfTree.h"
#include "scenario/UrdfVisuals.h"
#include "scenario/UrdfXml.h"

namespace spacearm::scenario {

namespace {

std::string number(double x) {
  return base::significantDigits(x, 6);
}

// urdfdom reports its refusals through console_bridge, and goes on after some of them (an
// unreadable <inertial> is left as mass 0): every error it logs is taken as a refusal, and
// nothing it logs reaches stderr.
class LogCapture : public console_bridge::OutputHandler {
 public:
  LogCapture()
      : lock_(mutex()),
        previous_handler_(console_bridge::getOutputHandler()),
        previous_level_(console_bridge::getLogLevel()) {
    console_bridge::useOutputHandler(this);
    console_bridge::setLogLevel(console_bridge::CONSOLE_BRIDGE_LOG_ERROR);
  }
  ~LogCapture() override {
    console_bridge::setLogLevel(previous_level_);
    console_bridge::useOutputHandler(previous_handler_);
  }
  LogCapture(const LogCapture&) = delete;
  LogCapture& operator=(const LogCapture&) = delete;

  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR) errors.push_back(text);
  }
  std::vector<std::string> errors;

 private:
  // console_bridge's handler is global: one parse at a time installs its own.
  static std::mutex& mutex() {
    static std::mutex m;
    return m;
  }
  std::lock_guard<std::mutex> lock_;
  console_bridge::OutputHandler* previous_handler_;
  console_bridge::LogLevel previous_level_;
};

Eigen::Vector3d vec(const urdf::Vector3& v) {
  return {v.x, v.y, v.z};
}
Eigen::Matrix3d rotation(const urdf::Rotation& r) {
  return Eigen::Quaterniond(r.w, r.x, r.y, r.z).normalized().toRotationMatrix();
}

// A link frame in the root link's frame, at zero joint angles.
struct Frame {
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  Eigen::Vector3d p = Eigen::Vector3d::Zero();

  Frame then(const urdf::Pose& pose) const {
    return {R * rotation(pose.rotation), p + R * vec(pose.position)};
  }
  // The child's frame of `joint` at `value` from this, its origin frame: a turn about the axis
  // (revolute, continuous) or a slide along it (prismatic); a fixed joint does not move.
  Frame moved(const urdf::Joint& joint, double value) const {
    const Eigen::Vector3d axis = vec(joint.axis);
    if (joint.type == urdf::Joint::FIXED || !(axis.norm() > 0)) return *this;
    if (joint.type == urdf::Joint::PRISMATIC) return {R, p + R * axis.normalized() * value};
    return {R * Eigen::AngleAxisd(value, axis.normalized()).toRotationMatrix(), p};
  }
};

// The mass of one link: its centre of mass and inertia about it, in the root's orientation.
struct Part {
  double mass;
  Eigen::Vector3d com;
  Eigen::Matrix3d inertia;
};

// A body of the model: a moving link (or the root) and the links fixed to it.
struct Body {
  const urdf::Link* link;  // the moving link, or the root
  std::vector<Part> parts;
  std::vector<model::Visual> visuals;  // in the base frame (shifted to the body's C_i at the end)
  std::vector<const urdf::Link*> links = {};  // every link merged in, its own first

  double mass() const {
    double m = 0;
    for (const Part& p : parts) m += p.mass;
    return m;
  }
  // One part is taken as it is, so that a body written as one link reads back exactly.
  Eigen::Vector3d com() const {
    if (parts.size() == 1) return parts[0].com;
    Eigen::Vector3d first_moment = Eigen::Vector3d::Zero();
    for (const Part& p : parts) first_moment += p.mass * p.com;
    return first_moment / mass();
  }
  // Parallel-axis theorem: each part's tensor moved from its own centre of mass to the body's.
  Eigen::Matrix3d inertia() const {
    if (parts.size() == 1) return parts[0].inertia;
    const Eigen::Vector3d c = com();
    Eigen::Matrix3d I = Eigen::Matrix3d::Zero();
    for (const Part& p : parts) {
      const Eigen::Vector3d d = p.com - c;
      I += p.inertia + p.mass * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose());
    }
    return I;
  }
};

class UrdfReader {
 public:
  UrdfReader(std::string text, std::string source, const UrdfArmLimits& limits,
             const UrdfArmOptions& options)
      : text_(std::move(text)), source_(std::move(source)), limits_(limits), options_(options) {}

  ~UrdfReader() {
    // A model's links hold their children: a cycle that got past the checks would leak.
    if (model_)
      for (auto& named : model_->links_) named.second->child_links.clear();
  }
  UrdfReader(const UrdfReader&) = delete;
  UrdfReader& operator=(const UrdfReader&) = delete;

  model::ManipulatorParameters read() {
    indexElements();
    checkJointGraph();
    parseModel();
    return walkChain();
  }

 private:
  [[noreturn]] void fail(const TiXmlElement* at, const std::string& key,
                         const std::string& what) const {
    throw ScenarioError(source_, at ? at->Row() : 0, at ? at->Column() : 0, key, what);
  }
  [[noreturn]] void failLink(const urdf::Link& link, std::initializer_list<const char*> inside,
                             const std::string& what) const {
    fail(element(links_, link.name, inside), "link \"" + link.name + "\"", what);
  }
  [[noreturn]] void failJoint(const urdf::Joint& joint, std::initializer_list<const char*> inside,
                              const std::string& what) const {
    fail(element(joints_, joint.name, inside), "joint \"" + joint.name + "\"", what);
  }

  // The element named `name`, or the deepest of its children along `inside` that exists.
  static const TiXmlElement* element(const std::map<std::string, const TiXmlElement*>& index,
                                     const std::string& name,
                                     std::initializer_list<const char*> inside) {
    const auto found = index.find(name);
    if (found == index.end()) return nullptr;
    const TiXmlElement* e = found->second;
    for (const char* child : inside) {
      const TiXmlElement* next = e->FirstChildElement(child);
      if (!next) break;
      e = next;
    }
    return e;
  }

  // urdfdom keeps no source lines: a second parse with TinyXML (which urdfdom itself parses
  // with) finds where each <link> and <joint> starts.
  void indexElements() {
    text_ = checkUrdfXml(text_, source_, limits_);
    xml_.SetTabSize(1);  // columns count characters, as in the scenario's messages
    xml_.Parse(text_.c_str(), nullptr, TIXML_ENCODING_UTF8);
    if (xml_.Error()) {
      const int row = xml_.ErrorRow(), column = xml_.ErrorCol();
      throw ScenarioError(source_, std::max(row, 1), std::max(column, 1), "",
                          std::string("not well-formed XML: ") + xml_.ErrorDesc());
    }
    const TiXmlElement* robot = xml_.RootElement();
    if (!robot || std::string(robot->Value()) != "robot")
      fail(robot, "", "the root element must be <robot>");
    robot_ = robot;
    for (const TiXmlElement* e = robot->FirstChildElement(); e; e = e->NextSiblingElement()) {
      const char* name = e->Attribute("name");
      if (!name) continue;
      const std::string tag = e->Value();
      if (tag == "link") links_.emplace(name, e);
      if (tag == "joint") joints_.emplace(name, e);
    }
  }

  // urdfdom takes a link with two parent joints, and cycles of joints: its model then holds
  // itself (walked for ever, never freed), or it refuses the file for want of a root and leaks
  // the links. So the joints are checked first, from the text: each link has one parent joint
  // at most, and none is its own ancestor. A union-find of the links joined so far keeps this
  // linear: a joint onto a link with no parent yet closes a cycle if and only if its parent is
  // already in that link's tree.
  void checkJointGraph() const {
    struct Parent {
      const TiXmlElement* joint;
      std::string link;
    };
    std::map<std::string, Parent> parent_of;
    std::map<std::string, std::string> set_of;  // union-find over link names
    auto find = [&](const std::string& link) {
      std::string root = link;
      for (auto it = set_of.find(root); it != set_of.end() && it->second != root;
           it = set_of.find(root))
        root = it->second;
      for (std::string at = link; at != root;) {  // path compression
        std::string& next = set_of[at];
        at = std::exchange(next, root);
      }
      return root;
    };
    for (const TiXmlElement* e = robot_->FirstChildElement("joint"); e;
         e = e->NextSiblingElement("joint")) {
      const TiXmlElement* parent_element = e->FirstChildElement("parent");
      const TiXmlElement* child_element = e->FirstChildElement("child");
      const char* name = e->Attribute("name");
      const char* parent = parent_element ? parent_element->Attribute("link") : nullptr;
      const char* child = child_element ? child_element->Attribute("link") : nullptr;
      if (!name || !parent || !child) continue;  // urdfdom's to refuse
      const std::string key = std::string("joint \"") + name + "\"";
      if (std::string(parent) == child)
        fail(e, key,
             std::string("its parent and its child are the same link \"") + child +
                 "\": a joint joins two links");
      // The links from `child` down to `parent` when `child` is an ancestor of it (parent_of has
      // no cycle yet: each is refused as it forms).
      auto cycle = [&]() -> std::optional<std::string> {
        std::vector<std::string> round{parent};
        while (round.back() != child) {
          const auto up = parent_of.find(round.back());
          if (up == parent_of.end()) return std::nullopt;
          round.push_back(up->second.link);
        }
        std::reverse(round.begin(), round.end());
        round.push_back(child);
        std::string text;
        for (std::size_t i = 0; i < round.size(); ++i) {
          if (round.size() > 9 && i == 4) {
            text += " -> ...";
            i = round.size() - 4;
          }
          text += (i == 0 ? "\"" : " -> \"") + round[i] + "\"";
        }
        return text;
      };
      auto failCycle = [&](const std::string& links) {
        fail(child_element, key,
             "closes a cycle of links: " + links + "; a URDF's joints make a tree from the base");
      };
      const auto had = parent_of.find(child);
      if (had != parent_of.end()) {
        if (const auto links = cycle()) failCycle(*links);
        fail(child_element, key,
             std::string("its child link \"") + child + "\" already has a parent joint, \"" +
                 had->second.joint->Attribute("name") + "\": a link has one parent joint");
      }
      // A link with no parent yet is the root of its tree: a cycle if its parent is in it.
      const std::string parent_set = find(parent), child_set = find(child);
      if (parent_set == child_set) failCycle(cycle().value_or("?"));
      parent_of.emplace(child, Parent{e, parent});
      set_of[child_set] = parent_set;
      set_of.emplace(parent_set, parent_set);
    }
  }

  void parseModel() {
    LogCapture log;
    try {
      model_ = urdf::parseURDF(text_);
    } catch (const std::exception& e) {
      log.errors.push_back(e.what());
    }
    if (!log.errors.empty() || !model_) {
      // Its messages can quote a whole attribute: each is cut to a length a terminal shows.
      constexpr std::size_t kShown = 4, kLength = 300;
      std::string what = "urdfdom refuses it";
      for (std::size_t i = 0; i < std::min(log.errors.size(), kShown); ++i)
        what += (i == 0 ? ": " : "; ") + (log.errors[i].size() > kLength
                                              ? log.errors[i].substr(0, kLength) + "..."
                                              : log.errors[i]);
      if (log.errors.size() > kShown)
        what += "; and " + std::to_string(log.errors.size() - kShown) + " more";
      // Its messages name the element as "Link [name]" or "Joint [name]".
      for (const std::string& e : log.errors)
        for (const auto& [tag, index] :
             {std::pair{"ink [", &links_}, std::pair{"oint [", &joints_}})
          for (std::size_t at = e.find(tag); at != std::string::npos; at = e.find(tag, at + 1)) {
            const std::size_t begin = at + std::strlen(tag), end = e.find(']', begin);
            const std::string name = e.substr(begin, end - begin);
            if (end != std::string::npos && index->count(name))
              fail(index->at(name), (index == &links_ ? "link \"" : "joint \"") + name + "\"",
                   what);
          }
      fail(nullptr, "", what);
    }
  }

  // The link's own mass as a part of its body; a link with no <inertial>, or mass 0 and no
  // inertia, is massless (a frame).
  void addLink(Body& body, const urdf::Link& link, const Frame& frame) const {
    Eigen::Isometry3d link_frame = Eigen::Isometry3d::Identity();
    link_frame.linear() = frame.R;
    link_frame.translation() = frame.p;
    for (model::Visual& v : urdfVisuals(link, link_frame, source_))
      body.visuals.push_back(std::move(v));
    body.links.push_back(&link);
    if (!link.inertial) return;
    const urdf::Inertial& in = *link.inertial;
    const std::initializer_list<const char*> at_mass = {"inertial", "mass"};
    const std::initializer_list<const char*> at_inertia = {"inertial", "inertia"};
    const double m = in.mass;
    if (!std::isfinite(m) || m < 0 || m > limits_.max_mass)
      failLink(link, at_mass,
               "mass must be in (0, " + number(limits_.max_mass) + "] kg (got " + number(m) + ")");
    Eigen::Matrix3d I;
    I << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
    if (!I.allFinite() || I.cwiseAbs().maxCoeff() > limits_.max_inertia)
      failLink(link, at_inertia,
               "inertia entries must be within +-" + number(limits_.max_inertia) + " kg m^2");
    if (m == 0) return;  // a frame (published files give some an inertia all the same)
    const std::string problem = model::inertiaProblem(I);
    if (!problem.empty()) failLink(link, at_inertia, problem);
    const Frame inertial = frame.then(in.origin);
    const Eigen::Matrix3d rotated = inertial.R * I * inertial.R.transpose();
    body.parts.push_back({m, inertial.p, (rotated + rotated.transpose()) / 2});
  }

  // The body is complete: it must have a mass, within the scenario's bounds.
  void checkBody(const Body& body, bool base) const {
    const urdf::Link& link = *body.link;
    if (body.parts.empty() && base)
      failLink(link, {"inertial", "mass"},
               "the base has no mass (this link and those fixed to it are massless): mount it on "
               "the spacecraft with [system.bus] (its mass, inertia and this link's xyz, rpy on "
               "it), or give the link an <inertial> with a positive mass");
    if (body.parts.empty())
      failLink(link, {"inertial", "mass"},
               "a link that moves needs a mass: an <inertial> with a positive mass, on it or on a "
               "link fixed to it");
    if (body.mass() > limits_.max_mass)
      failLink(link, {},
               "with the links fixed to it, its mass is over " + number(limits_.max_mass) +
                   " kg (got " + number(body.mass()) + ")");
    if (body.inertia().cwiseAbs().maxCoeff() > limits_.max_inertia)
      failLink(link, {},
               "with the links fixed to it, its inertia has an entry over " +
                   number(limits_.max_inertia) + " kg m^2");
  }

  // The tree's mistakes, located at the element they name.
  UrdfChain chain() const {
    try {
      return chooseChain(*model_, options_);
    } catch (const UrdfTreeError& e) {
      const TiXmlElement* at = element(e.joint ? joints_ : links_, e.name, {});
      if (at && e.inside && at->FirstChildElement(e.inside)) at = at->FirstChildElement(e.inside);
      fail(at, (e.joint ? "joint \"" : "link \"") + e.name + "\"", e.what());
    }
  }

  // A moving joint's <limit>, as far as the file gives it (continuous joints: no angle limits;
  // an effort or velocity of 0 is URDF's "not given").
  model::JointLimits jointLimits(const urdf::Joint& joint) const {
    model::JointLimits out;
    const TiXmlElement* e = element(joints_, joint.name, {"limit"});
    if (!joint.limits || !e || std::string(e->Value()) != "limit") return out;
    const urdf::JointLimits& l = *joint.limits;
    auto given = [&](const char* key, double v) -> std::optional<double> {
      if (!e->Attribute(key)) return std::nullopt;
      if (!std::isfinite(v)) failJoint(joint, {"limit"}, std::string(key) + " must be finite");
      return v;
    };
    out.effort = given("effort", l.effort);
    out.velocity = given("velocity", l.velocity);
    for (auto* rate : {&out.effort, &out.velocity}) {
      if (*rate && **rate < 0)
        failJoint(joint, {"limit"},
                  std::string(rate == &out.effort ? "effort" : "velocity") +
                      " must not be negative (got " + number(**rate) + ")");
      if (*rate && **rate == 0) rate->reset();
    }
    if (joint.type == urdf::Joint::REVOLUTE) {
      out.lower = given("lower", l.lower);
      out.upper = given("upper", l.upper);
      if (out.lower && out.upper && *out.lower > *out.upper)
        failJoint(joint, {"limit"},
                  "lower must not be over upper (got " + number(*out.lower) + " > " +
                      number(*out.upper) + ")");
    }
    return out;
  }

  // The base frame: the bus's, with the root link at its pose on it; else the root link's.
  Frame baseFrame() const {
    if (!options_.bus) return {};
    const Eigen::Vector3d& rpy = options_.bus->rpy;
    const Eigen::Matrix3d R = (Eigen::AngleAxisd(rpy.z(), Eigen::Vector3d::UnitZ()) *
                               Eigen::AngleAxisd(rpy.y(), Eigen::Vector3d::UnitY()) *
                               Eigen::AngleAxisd(rpy.x(), Eigen::Vector3d::UnitX()))
                                  .toRotationMatrix();
    return {R, options_.bus->xyz};
  }

  // Every link below the base, in its body (the one of the last chain joint above it) and its
  // frame, walked without recursion.
  void placeLinks(const UrdfChain& chain, std::vector<Body>& bodies,
                  std::vector<Eigen::Vector3d>& joint_at, std::vector<Eigen::Vector3d>& axes,
                  std::map<const urdf::Link*, Eigen::Vector3d>& origins) const {
    std::map<const urdf::Joint*, std::size_t> active;
    for (std::size_t k = 0; k < chain.joints.size(); ++k) active.emplace(chain.joints[k], k);
    struct Visit {
      const urdf::Link* link;
      Frame frame;
      std::size_t body;
    };
    std::vector<Visit> stack{{chain.base, baseFrame(), 0}};
    std::set<const urdf::Link*> visited;  // checkJointGraph() rules cycles out; this holds anyway
    while (!stack.empty()) {
      const Visit v = stack.back();
      stack.pop_back();
      if (!visited.insert(v.link).second) continue;
      addLink(bodies[v.body], *v.link, v.frame);
      origins[v.link] = v.frame.p;
      for (auto it = v.link->child_joints.rbegin(); it != v.link->child_joints.rend(); ++it) {
        const urdf::Joint& joint = **it;
        Frame f = v.frame.then(joint.parent_to_joint_origin_transform);
        if (const auto held = options_.lock_at.find(joint.name); held != options_.lock_at.end())
          f = f.moved(joint, held->second);
        std::size_t body = v.body;
        if (const auto a = active.find(&joint); a != active.end()) {
          body = a->second + 1;
          const Eigen::Vector3d axis = f.R * vec(joint.axis);
          if (!(axis.norm() >= 1e-6))
            failJoint(joint, {"axis"},
                      "axis must have a norm of at least 1e-6 (got " + number(axis.norm()) + ")");
          joint_at[a->second] = f.p;
          axes[a->second] = axis.normalized();
        }
        stack.push_back({model_->getLink(joint.child_link_name).get(), f, body});
      }
    }
  }

  // The end effector: the tip's frame origin; without a tip, the massless leaf that ends a chain
  // of fixed links after the last joint, else the last link's centre of mass.
  Eigen::Vector3d endEffector(const UrdfChain& chain, const Body& last,
                              const std::map<const urdf::Link*, Eigen::Vector3d>& origins) const {
    if (chain.tip) return origins.at(chain.tip);
    const urdf::Link* l = last.link;
    while (l->child_joints.size() == 1)
      l = model_->getLink(l->child_joints[0]->child_link_name).get();
    if (l != last.link && l->child_joints.empty() && massless(*l)) return origins.at(l);
    return last.com();
  }

  model::ManipulatorParameters walkChain() const {
    const UrdfChain chain = this->chain();
    const std::size_t n = chain.joints.size();
    if (n > static_cast<std::size_t>(limits_.max_arm_links))
      failJoint(*chain.joints[static_cast<std::size_t>(limits_.max_arm_links)], {},
                "at most " + std::to_string(limits_.max_arm_links) +
                    " arm links (revolute and continuous joints): this is one more");
    if (n == 0)
      failLink(*chain.base, {},
               "the base is followed by no revolute or continuous joint: the arm needs one or "
               "more");
    std::vector<Body> bodies{{chain.base, {}, {}}};
    for (const urdf::Joint* j : chain.joints)
      bodies.push_back({model_->getLink(j->child_link_name).get(), {}, {}});
    if (options_.bus)
      bodies[0].parts.push_back({options_.bus->mass, options_.bus->com, options_.bus->inertia});
    std::vector<Eigen::Vector3d> joint_at(n), axes(n);
    std::map<const urdf::Link*, Eigen::Vector3d> origins;
    placeLinks(chain, bodies, joint_at, axes, origins);
    for (const Body& b : bodies) checkBody(b, &b == &bodies[0]);

    model::ManipulatorParameters p;
    std::vector<Eigen::Vector3d> com;
    for (const Body& b : bodies) {
      model::BodyParameters body;
      body.mass = b.mass();
      body.inertia = b.inertia();
      body.name = b.link->name;  // the link that starts the body (links fixed to it merge in)
      body.visuals = b.visuals;  // body frames are parallel to the base's at zero angles
      for (model::Visual& v : body.visuals) v.pose.pretranslate(-b.com());
      for (const urdf::Link* l : b.links) body.points.push_back({l->name, origins.at(l) - b.com()});
      p.bodies.push_back(body);
      com.push_back(b.com());
    }
    const Eigen::Vector3d end_effector = endEffector(chain, bodies[n], origins);
    for (std::size_t i = 0; i <= n; ++i) {
      if (i > 0) p.bodies[i].L = com[i] - joint_at[i - 1];
      p.bodies[i].R = (i < n ? joint_at[i] : end_effector) - com[i];
      const Eigen::Vector3d& L = p.bodies[i].L;
      const Eigen::Vector3d& R = p.bodies[i].R;
      if (std::max(L.cwiseAbs().maxCoeff(), R.cwiseAbs().maxCoeff()) > limits_.max_length)
        failLink(*bodies[i].link, {},
                 "its centre of mass is over " + number(limits_.max_length) +
                     " m (in x, y or z) from its joint or the next");
    }
    p.joint_axes = axes;
    for (const urdf::Joint* j : chain.joints) {
      p.joint_names.push_back(j->name);
      p.joint_limits.push_back(jointLimits(*j));
    }
    p.name = model_->getName();
    for (const std::string& problem : model::validate(p)) fail(nullptr, "", problem);
    return p;
  }

  std::string text_;
  std::string source_;
  UrdfArmLimits limits_;
  UrdfArmOptions options_;
  TiXmlDocument xml_;
  const TiXmlElement* robot_ = nullptr;
  std::map<std::string, const TiXmlElement*> links_, joints_;
  urdf::ModelInterfaceSharedPtr model_;
};

}  // namespace

model::ManipulatorParameters parseUrdfArm(std::string_view urdf_text,
                                          const std::string& source_name,
                                          const UrdfArmLimits& limits,
                                          const UrdfArmOptions& options) {
  return UrdfReader(std::string(urdf_text), source_name, limits, options).read();
}

std::string readUrdfFile(const std::string& path, const UrdfArmLimits& limits) {
  try {
    return base::readInputFile(path, static_cast<std::size_t>(limits.max_file_bytes));
  } catch (const base::InputFileError& e) {
    // Its message is "PATH: REASON"; the error names the path itself.
    std::string reason = e.what();
    if (reason.rfind(path + ": ", 0) == 0) reason.erase(0, path.size() + 2);
    throw ScenarioError(path, 0, 0, "", reason);
  }
}

model::ManipulatorParameters loadUrdfArm(const std::string& path, const UrdfArmLimits& limits,
                                         const UrdfArmOptions& options) {
  return parseUrdfArm(readUrdfFile(path, limits), path, limits, options);
}

}  // namespace spacearm::scenario
