#include "vehicle/urdf_reader.h"

#include "io/input_error.h"
#include "io/input_file.h"

#include <algorithm>
#include <console_bridge/console.h>
#include <tinyxml.h>
#include <urdf_parser/urdf_parser.h>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

#include <cmath>
#include <iterator>
#include <map>
#include <sstream>

namespace tb {
namespace {

// urdfdom reports through console_bridge; keep the last error for our message.
class CaptureHandler : public console_bridge::OutputHandler {
public:
    void log(const std::string& text, console_bridge::LogLevel level,
             const char*, int) override {
        if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR) last_error = text;
    }
    std::string last_error;
};

// Routes console_bridge's output to a handler for one scope, restored even
// when the parser throws (console_bridge would keep a dangling handler).
class ScopedOutputHandler {
public:
    explicit ScopedOutputHandler(console_bridge::OutputHandler* h) { console_bridge::useOutputHandler(h); }
    ~ScopedOutputHandler() { console_bridge::restorePreviousOutputHandler(); }
    ScopedOutputHandler(const ScopedOutputHandler&) = delete;
    ScopedOutputHandler& operator=(const ScopedOutputHandler&) = delete;
};

class Reader {
public:
    explicit Reader(std::string path) : path_(std::move(path)) {}

    VehicleSpec read();

private:
    [[noreturn]] void fail(const TiXmlElement* e, const std::string& msg) const {
        throw InputError(path_, e ? e->Row() : 0, msg);
    }
    const TiXmlElement* requireChild(const TiXmlElement* e, const char* name) const;
    std::string requireAttribute(const TiXmlElement* e, const char* name) const;
    double parseNumber(const TiXmlElement* e, const char* attr,
                       const std::string& text) const;
    double readNumber(const TiXmlElement* e, const char* attr, double fallback,
                      bool required) const;
    Eigen::Vector3d readTriple(const TiXmlElement* e, const char* attr) const;
    void checkVocabulary(const TiXmlElement* e) const;
    void checkNumbers(const TiXmlElement* root) const;
    void checkLinkReferences(const TiXmlElement* root) const;
    void readInertial(const TiXmlElement* link, RigidBodySpec& body) const;
    std::vector<Axis> readDofs(const TiXmlElement* dofs) const;
    int findBody(const TiXmlElement* e, const char* attr) const;
    void readSpring(const TiXmlElement* e);

    std::string path_;
    VehicleSpec spec_;
    std::map<std::string, int> body_index_;
    std::string track_;  // name of the root link
};

const TiXmlElement* Reader::requireChild(const TiXmlElement* e, const char* name) const {
    const TiXmlElement* c = e->FirstChildElement(name);
    if (!c) fail(e, std::string("<") + e->Value() + "> needs a <" + name + "> element");
    return c;
}

std::string Reader::requireAttribute(const TiXmlElement* e, const char* name) const {
    const char* v = e->Attribute(name);
    if (!v) fail(e, std::string("<") + e->Value() + "> needs the attribute '" + name + "'");
    return v;
}

double Reader::parseNumber(const TiXmlElement* e, const char* attr,
                           const std::string& text) const {
    std::istringstream in(text);
    double v;
    std::string rest;
    // 1e12 bounds every quantity a vehicle file holds (N/m, N s/m, kg, kg m2, m).
    if (!(in >> v) || (in >> rest) || !(std::abs(v) <= 1e12))
        fail(e, std::string("<") + e->Value() + " " + attr + "=\"" + text +
                    "\">: expected a finite number of at most 1e12");
    return v;
}

double Reader::readNumber(const TiXmlElement* e, const char* attr, double fallback,
                          bool required) const {
    const char* v = e->Attribute(attr);
    if (!v) {
        if (required) requireAttribute(e, attr);
        return fallback;
    }
    return parseNumber(e, attr, v);
}

Eigen::Vector3d Reader::readTriple(const TiXmlElement* e, const char* attr) const {
    const char* v = e->Attribute(attr);
    if (!v) return Eigen::Vector3d::Zero();
    std::istringstream in(v);
    std::vector<std::string> words{std::istream_iterator<std::string>(in), {}};
    if (words.size() != 3)
        fail(e, std::string("<") + e->Value() + " " + attr + "=\"" + v +
                    "\">: expected three numbers");
    Eigen::Vector3d r;
    for (int i = 0; i < 3; ++i) r[i] = parseNumber(e, attr, words[i]);
    return r;
}

// Every element and attribute this reader knows, by element: one it does not
// (a misspelt stiffness attribute) would otherwise be dropped in silence.
// URDF's drawing elements, <visual>, <collision> and <material>, are skipped whole.
struct ElementRule {
    const char* element;
    std::vector<std::string> attributes, children;
};
const std::vector<ElementRule>& getVocabulary() {
    static const std::vector<ElementRule> rules = {
        {"robot", {"name", "version"}, {"link", "joint", "wheelset", "spring_damper"}},
        {"link", {"name"}, {"inertial"}},
        {"inertial", {}, {"origin", "mass", "inertia"}},
        {"origin", {"xyz", "rpy"}, {}},
        {"mass", {"value"}, {}},
        {"inertia", {"ixx", "iyy", "izz", "ixy", "ixz", "iyz"}, {}},
        {"joint", {"name", "type"}, {"origin", "parent", "child", "dofs"}},
        {"parent", {"link"}, {}},
        {"child", {"link"}, {}},
        {"dofs", {}, {}},
        {"wheelset", {"link"}, {}},
        {"spring_damper", {"name", "stage", "parent", "child"}, {"origin", "stiffness", "damping"}},
        {"stiffness", {"x_N_m", "y_N_m", "z_N_m"}, {}},
        {"damping", {"x_Ns_m", "y_Ns_m", "z_Ns_m"}, {}},
    };
    return rules;
}

std::string listWords(const std::vector<std::string>& words) {
    std::string list;
    for (const std::string& w : words) list += (list.empty() ? "" : ", ") + w;
    return list.empty() ? "none" : list;
}

void Reader::checkVocabulary(const TiXmlElement* e) const {
    const std::string name = e->Value();
    const auto& rules = getVocabulary();
    const auto rule = std::find_if(rules.begin(), rules.end(), [&](const ElementRule& r) { return name == r.element; });
    for (const TiXmlAttribute* a = e->FirstAttribute(); a; a = a->Next())
        if (std::find(rule->attributes.begin(), rule->attributes.end(), a->Name()) == rule->attributes.end())
            fail(e, "<" + name + ">: unknown attribute '" + a->Name() + "' (expected " + listWords(rule->attributes) + ")");
    std::map<std::string, int> seen;
    for (const TiXmlElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) {
        const std::string child = c->Value();
        if (child == "visual" || child == "collision" || child == "material") continue;
        if (std::find(rule->children.begin(), rule->children.end(), child) == rule->children.end())
            fail(c, "unknown element <" + child + "> in <" + name + "> (expected " + listWords(rule->children) + ")");
        // The robot lists its parts; inside a part each element is one value.
        if (name != "robot" && seen[child]++)
            fail(c, "<" + child + "> given twice in <" + name + ">");
        checkVocabulary(c);
    }
}

// urdfdom rejects malformed numbers without a line number: check them first.
void Reader::checkNumbers(const TiXmlElement* root) const {
    for (const TiXmlElement* link = root->FirstChildElement("link"); link;
         link = link->NextSiblingElement("link")) {
        const TiXmlElement* inertial = link->FirstChildElement("inertial");
        if (!inertial) continue;
        if (const TiXmlElement* o = inertial->FirstChildElement("origin")) {
            readTriple(o, "xyz");
            readTriple(o, "rpy");
        }
        readNumber(requireChild(inertial, "mass"), "value", 0, true);
        const TiXmlElement* in = requireChild(inertial, "inertia");
        for (const char* a : {"ixx", "iyy", "izz", "ixy", "ixz", "iyz"})
            readNumber(in, a, 0, true);
    }
    for (const TiXmlElement* j = root->FirstChildElement("joint"); j;
         j = j->NextSiblingElement("joint"))
        if (const TiXmlElement* o = j->FirstChildElement("origin")) {
            readTriple(o, "xyz");
            readTriple(o, "rpy");
        }
}

// urdfdom names a missing link but not where it was referenced.
void Reader::checkLinkReferences(const TiXmlElement* root) const {
    std::map<std::string, int> links;
    for (const TiXmlElement* l = root->FirstChildElement("link"); l;
         l = l->NextSiblingElement("link"))
        links[requireAttribute(l, "name")] = l->Row();
    for (const TiXmlElement* j = root->FirstChildElement("joint"); j;
         j = j->NextSiblingElement("joint"))
        for (const char* role : {"parent", "child"}) {
            const TiXmlElement* r = requireChild(j, role);
            std::string name = requireAttribute(r, "link");
            if (!links.count(name))
                fail(r, "joint '" + requireAttribute(j, "name") + "': " + role +
                            " link '" + name + "' is not defined in this file");
        }
}

void Reader::readInertial(const TiXmlElement* link, RigidBodySpec& body) const {
    const TiXmlElement* inertial = link->FirstChildElement("inertial");
    if (!inertial) fail(link, "link '" + body.name + "' has a joint but no <inertial>");
    const TiXmlElement* mass = requireChild(inertial, "mass");
    body.mass_kg = readNumber(mass, "value", 0, true);
    if (!(body.mass_kg > 0))
        fail(mass, "link '" + body.name + "': mass must be positive, got " +
                       std::to_string(body.mass_kg) + " kg");

    const TiXmlElement* in = requireChild(inertial, "inertia");
    Eigen::Matrix3d I;
    I << readNumber(in, "ixx", 0, true), readNumber(in, "ixy", 0, true),
        readNumber(in, "ixz", 0, true), 0, readNumber(in, "iyy", 0, true),
        readNumber(in, "iyz", 0, true), 0, 0, readNumber(in, "izz", 0, true);
    I(1, 0) = I(0, 1);
    I(2, 0) = I(0, 2);
    I(2, 1) = I(1, 2);
    const Eigen::Vector3d p = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(I).eigenvalues();
    if (!(p[0] > 0))
        fail(in, "link '" + body.name + "': inertia is not positive definite (smallest "
                 "principal moment " + std::to_string(p[0]) + " kg m^2)");
    // A rigid body's principal moments obey I1 + I2 >= I3 (p is ascending).
    if (p[0] + p[1] < p[2] * (1 - 1e-12))
        fail(in, "link '" + body.name + "': principal moments " + std::to_string(p[0]) +
                     ", " + std::to_string(p[1]) + ", " + std::to_string(p[2]) +
                     " kg m^2 break the triangle inequality I1 + I2 >= I3: no rigid body "
                     "has them");
}

std::vector<Axis> Reader::readDofs(const TiXmlElement* dofs) const {
    static const std::map<std::string, Axis> kNames{
        {"x", Axis::X},   {"y", Axis::Y},   {"z", Axis::Z},
        {"rx", Axis::RX}, {"ry", Axis::RY}, {"rz", Axis::RZ}};
    std::istringstream in(dofs->GetText() ? dofs->GetText() : "");
    std::vector<Axis> axes;
    for (std::string w; in >> w;) {
        auto it = kNames.find(w);
        if (it == kNames.end())
            fail(dofs, "<dofs>: unknown coordinate '" + w +
                           "', expected any of x y z rx ry rz");
        for (Axis a : axes)
            if (a == it->second) fail(dofs, "<dofs>: coordinate '" + w + "' given twice");
        axes.push_back(it->second);
    }
    if (axes.empty()) fail(dofs, "<dofs> is empty: expected coordinates such as 'y z rx'");
    return axes;
}

int Reader::findBody(const TiXmlElement* e, const char* attr) const {
    const std::string name = requireAttribute(e, attr);
    if (name == track_) return VehicleSpec::kTrack;
    auto it = body_index_.find(name);
    if (it == body_index_.end())
        fail(e, std::string("<") + e->Value() + "> " + attr + "=\"" + name +
                    "\": no such body (the links with a joint are the bodies)");
    return it->second;
}

void Reader::readSpring(const TiXmlElement* e) {
    SpringDamperSpec s;
    s.name = requireAttribute(e, "name");
    s.stage = e->Attribute("stage") ? e->Attribute("stage") : "";
    s.parent = findBody(e, "parent");
    s.child = findBody(e, "child");
    if (s.parent == s.child) fail(e, "spring_damper '" + s.name + "' connects a body to itself");
    s.point_m = readTriple(requireChild(e, "origin"), "xyz");
    const TiXmlElement* k = e->FirstChildElement("stiffness");
    const TiXmlElement* c = e->FirstChildElement("damping");
    if (!k && !c) fail(e, "spring_damper '" + s.name + "' needs <stiffness> or <damping>");
    const char* kAttr[] = {"x_N_m", "y_N_m", "z_N_m"};
    const char* cAttr[] = {"x_Ns_m", "y_Ns_m", "z_Ns_m"};
    for (int i = 0; i < 3; ++i) {
        if (k) s.stiffness_N_m[i] = readNumber(k, kAttr[i], 0, false);
        if (c) s.damping_Ns_m[i] = readNumber(c, cAttr[i], 0, false);
    }
    if ((s.stiffness_N_m.array() < 0).any())
        fail(k, "spring_damper '" + s.name + "': stiffness must not be negative");
    if ((s.damping_Ns_m.array() < 0).any())
        fail(c, "spring_damper '" + s.name + "': damping must not be negative");
    spec_.springs.push_back(s);
}

VehicleSpec Reader::read() {
    const std::string text = readInputText(path_, "the vehicle file");

    TiXmlDocument doc;
    doc.Parse(text.c_str());
    if (doc.Error())
        throw InputError(path_, doc.ErrorRow(), std::string("not valid XML: ") + doc.ErrorDesc());
    const TiXmlElement* root = doc.RootElement();
    if (!root || std::string(root->Value()) != "robot")
        fail(root, "expected a URDF file with a <robot> root element");
    for (const TiXmlNode* n = root->NextSibling(); n; n = n->NextSibling())
        if (n->Type() != TiXmlNode::TINYXML_COMMENT)
            throw InputError(path_, n->Row(), "text after </robot>: a URDF file holds one robot");

    checkVocabulary(root);
    checkNumbers(root);
    checkLinkReferences(root);

    CaptureHandler capture;
    urdf::ModelInterfaceSharedPtr model;
    {
        const ScopedOutputHandler route(&capture);
        model = urdf::parseURDF(text);
    }
    if (!model) fail(root, "urdfdom rejected the model: " + capture.last_error);
    spec_.name = model->getName();
    spec_.file = path_;
    track_ = model->getRoot()->name;

    // Bodies in file order (urdfdom's maps are sorted by name).
    for (const TiXmlElement* j = root->FirstChildElement("joint"); j;
         j = j->NextSiblingElement("joint")) {
        const urdf::JointConstSharedPtr joint = model->getJoint(requireAttribute(j, "name"));
        if (joint->parent_link_name != track_)
            fail(j, "joint '" + joint->name + "': the parent must be the root link '" + track_ +
                        "' (every body moves relative to the track)");
        RigidBodySpec body;
        body.name = joint->child_link_name;
        const urdf::Pose& X = joint->parent_to_joint_origin_transform;
        if (X.rotation.x != 0 || X.rotation.y != 0 || X.rotation.z != 0)
            fail(j, "joint '" + joint->name + "': the joint origin must not be rotated "
                    "(coordinates are along the track axes)");
        body.dofs = readDofs(requireChild(j, "dofs"));
        const TiXmlElement* link = nullptr;
        for (link = root->FirstChildElement("link"); link; link = link->NextSiblingElement("link"))
            if (body.name == link->Attribute("name")) break;
        readInertial(link, body);
        const urdf::Inertial& in = *model->getLink(body.name)->inertial;
        const Eigen::Quaterniond R_JI(in.origin.rotation.w, in.origin.rotation.x,
                                      in.origin.rotation.y, in.origin.rotation.z);
        body.com_m = Eigen::Vector3d(X.position.x, X.position.y, X.position.z) +
                     Eigen::Vector3d(in.origin.position.x, in.origin.position.y,
                                     in.origin.position.z);
        Eigen::Matrix3d I;
        I << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
        const Eigen::Matrix3d R = R_JI.toRotationMatrix();
        body.inertia_kgm2 = R * I * R.transpose();
        body_index_[body.name] = static_cast<int>(spec_.bodies.size());
        spec_.bodies.push_back(body);
    }
    if (spec_.bodies.empty()) fail(root, "the vehicle has no bodies (no <joint> elements)");

    for (const TiXmlElement* w = root->FirstChildElement("wheelset"); w;
         w = w->NextSiblingElement("wheelset")) {
        const int b = findBody(w, "link");
        if (b == VehicleSpec::kTrack) fail(w, "<wheelset> cannot be the track");
        spec_.bodies[b].is_wheelset = true;
    }
    if (std::all_of(spec_.bodies.begin(), spec_.bodies.end(), [](const RigidBodySpec& b) { return b.is_wheelset; }))
        fail(root, "every body is a <wheelset>: a vehicle needs a body they carry (a car body, a bogie frame)");
    for (const TiXmlElement* s = root->FirstChildElement("spring_damper"); s;
         s = s->NextSiblingElement("spring_damper"))
        readSpring(s);
    return spec_;
}

}  // namespace

VehicleSpec readVehicleSpec(const std::string& path) { return Reader(path).read(); }

}  // namespace tb
