#include "bridge/fe_model_reader.h"

#include "bridge/material_reader.h"
#include "bridge/shell_element.h"
#include "bridge/solid_element.h"

#include <algorithm>
#include <map>

namespace tb {
namespace {

const std::vector<std::string> kDofNames{"ux", "uy", "uz", "rx", "ry", "rz"};

class FeModelReader : public TomlReader {
public:
    using TomlReader::TomlReader;
    FeModel read();

private:
    int readNode(const toml::node* n, const std::string& where) const;
    DofMask readDofs(const toml::table& t, const char* key, const std::string& where) const;
    Eigen::Vector3d readVector(const toml::table& t, const char* key, const Eigen::Vector3d& fallback,
                               const std::string& where) const;
    void readSection(const toml::table& t, const std::string& where);
    void readMaterialTable(const toml::table& t, const std::string& where);
    int findMaterial(const toml::table& t, const std::string& where) const;
    template <size_t N>
    std::array<int, N> readNodes(const toml::table& t, const std::string& where) const;
    void readElement(const toml::table& t, const std::string& where);

    FeModel model_;
    std::map<std::string, int> section_index_;
    std::map<std::string, int> material_index_;  // into model_.solid_materials
    std::map<std::pair<int, double>, int> shell_section_index_;  // material, thickness
};

int FeModelReader::readNode(const toml::node* n, const std::string& where) const {
    const std::optional<int64_t> i = n ? n->value_exact<int64_t>() : std::nullopt;
    if (!i) fail(n, where + ": expected a node number");
    if (*i < 0 || *i >= static_cast<int64_t>(model_.nodes_m.size()))
        fail(n, where + ": node " + std::to_string(*i) + " out of range (nodes are 0 to " +
                    std::to_string(model_.nodes_m.size() - 1) + ")");
    return static_cast<int>(*i);
}

DofMask FeModelReader::readDofs(const toml::table& t, const char* key,
                                const std::string& where) const {
    DofMask mask{};
    const toml::array* a = t[key].as_array();
    if (!a) fail(&t, where + " needs " + key + " = [\"ux\", \"uy\", ...]");
    for (const toml::node& n : *a) {
        const std::optional<std::string> name = n.value<std::string>();
        auto it = name ? std::find(kDofNames.begin(), kDofNames.end(), *name) : kDofNames.end();
        if (it == kDofNames.end())
            fail(&n, where + "." + key + ": expected dof names among ux uy uz rx ry rz");
        mask[it - kDofNames.begin()] = true;
    }
    return mask;
}

Eigen::Vector3d FeModelReader::readVector(const toml::table& t, const char* key,
                                          const Eigen::Vector3d& fallback,
                                          const std::string& where) const {
    const std::vector<double> v = getNumbers(t, key, 3, where);
    return v.empty() ? fallback : Eigen::Vector3d(v[0], v[1], v[2]);
}

void FeModelReader::readSection(const toml::table& t, const std::string& where) {
    checkKeys(t, {"name", "E_Pa", "G_Pa", "density_kg_m3", "A_m2", "Iy_m4", "Iz_m4", "J_m4",
                  "shear_area_y_m2", "shear_area_z_m2", "added_mass_kg_m"},
              where);
    BeamSection s;
    s.name = require<std::string>(t, "name", where);
    s.E_Pa = requirePositive(t, "E_Pa", where);
    s.G_Pa = requirePositive(t, "G_Pa", where);
    s.density_kg_m3 = requirePositive(t, "density_kg_m3", where, true);
    s.A_m2 = requirePositive(t, "A_m2", where);
    s.Iy_m4 = requirePositive(t, "Iy_m4", where);
    s.Iz_m4 = requirePositive(t, "Iz_m4", where);
    s.J_m4 = requirePositive(t, "J_m4", where);
    if (t.get("shear_area_y_m2")) s.shear_area_y_m2 = requirePositive(t, "shear_area_y_m2", where);
    if (t.get("shear_area_z_m2")) s.shear_area_z_m2 = requirePositive(t, "shear_area_z_m2", where);
    if (t.get("added_mass_kg_m"))
        s.added_mass_kg_m = requirePositive(t, "added_mass_kg_m", where, true);
    if (section_index_.count(s.name)) fail(&t, where + ": section '" + s.name + "' defined twice");
    section_index_[s.name] = model_.sections.size();
    model_.sections.push_back(s);
}

void FeModelReader::readMaterialTable(const toml::table& t, const std::string& where) {
    checkKeys(t, {"name", "E_Pa", "poisson", "density_kg_m3"}, where);
    SolidMaterial m;
    m.name = require<std::string>(t, "name", where);
    static_cast<Material&>(m) = readMaterial(*this, t, where);
    if (material_index_.count(m.name)) fail(&t, where + ": material '" + m.name + "' defined twice");
    material_index_[m.name] = model_.solid_materials.size();
    model_.solid_materials.push_back(m);
}

int FeModelReader::findMaterial(const toml::table& t, const std::string& where) const {
    const std::string name = require<std::string>(t, "material", where);
    auto it = material_index_.find(name);
    if (it == material_index_.end())
        fail(t.get("material"), where + ": no material named '" + name + "'");
    return it->second;
}

template <size_t N>
std::array<int, N> FeModelReader::readNodes(const toml::table& t, const std::string& where) const {
    const toml::array* a = t["nodes"].as_array();
    if (!a || a->size() != N)
        fail(t.get("nodes") ? t.get("nodes") : &t,
             where + " needs nodes = [" + std::to_string(N) + " node numbers]");
    std::array<int, N> nodes;
    for (size_t i = 0; i < N; ++i) nodes[i] = readNode(a->get(i), where + ".nodes");
    return nodes;
}

void FeModelReader::readElement(const toml::table& t, const std::string& where) {
    const std::string type = require<std::string>(t, "type", where);
    auto twoNodes = [&](int& a, int& b) {
        const toml::array* n = t["nodes"].as_array();
        if (!n || n->size() != 2) fail(&t, where + " needs nodes = [first, second]");
        a = readNode(n->get(0), where + ".nodes");
        b = readNode(n->get(1), where + ".nodes");
        if (a == b) fail(&t, where + ": both nodes are " + std::to_string(a));
    };
    if (type == "beam") {
        checkKeys(t, {"type", "nodes", "section", "offset1_m", "offset2_m", "up"}, where);
        FeBeam b;
        twoNodes(b.node1, b.node2);
        const std::string section = require<std::string>(t, "section", where);
        auto it = section_index_.find(section);
        if (it == section_index_.end())
            fail(t.get("section"), where + ": no section named '" + section + "'");
        b.section = it->second;
        b.offset1_m = readVector(t, "offset1_m", Eigen::Vector3d::Zero(), where);
        b.offset2_m = readVector(t, "offset2_m", Eigen::Vector3d::Zero(), where);
        b.up = readVector(t, "up", Eigen::Vector3d::UnitZ(), where);
        model_.beams.push_back(b);
    } else if (type == "shell") {
        checkKeys(t, {"type", "nodes", "material", "thickness_m"}, where);
        FeShell sh;
        sh.nodes = readNodes<4>(t, where);
        const int material = findMaterial(t, where);
        const double thickness = requirePositive(t, "thickness_m", where);
        std::array<Eigen::Vector3d, 4> x;
        for (int i = 0; i < 4; ++i) x[i] = model_.nodes_m[sh.nodes[i]];
        const std::string bad = checkShellGeometry(x);
        if (!bad.empty()) fail(t.get("nodes"), where + " (shell): " + bad);
        auto [it, added] = shell_section_index_.try_emplace({material, thickness},
                                                            model_.shell_sections.size());
        if (added) {
            const SolidMaterial& m = model_.solid_materials[material];
            model_.shell_sections.push_back({m.name, m.E_Pa, m.poisson, m.density_kg_m3, thickness});
        }
        sh.section = it->second;
        model_.shells.push_back(sh);
    } else if (type == "solid") {
        checkKeys(t, {"type", "nodes", "material"}, where);
        FeSolid so;
        so.nodes = readNodes<8>(t, where);
        so.material = findMaterial(t, where);
        std::array<Eigen::Vector3d, 8> x;
        for (int i = 0; i < 8; ++i) x[i] = model_.nodes_m[so.nodes[i]];
        const std::string bad = checkSolidGeometry(x);
        if (!bad.empty()) fail(t.get("nodes"), where + " (solid): " + bad);
        model_.solids.push_back(so);
    } else if (type == "spring") {
        checkKeys(t, {"type", "nodes", "stiffness_N_m", "rotational_stiffness_Nm_rad"}, where);
        FeSpring s;
        twoNodes(s.node1, s.node2);
        const std::vector<double> k = getNumbers(t, "stiffness_N_m", 3, where);
        const std::vector<double> r = getNumbers(t, "rotational_stiffness_Nm_rad", 3, where);
        bool any = false;
        for (int d = 0; d < 3; ++d) {
            s.stiffness[d] = k.empty() ? 0 : k[d];
            s.stiffness[d + 3] = r.empty() ? 0 : r[d];
        }
        const toml::node* at = t.get("stiffness_N_m") ? t.get("stiffness_N_m") : &t;
        for (double v : s.stiffness) {
            if (v < 0) fail(at, where + ": stiffness must not be negative");
            any = any || v > 0;
        }
        if (!any) fail(at, where + ": zero stiffness in every direction");
        model_.springs.push_back(s);
    } else if (type == "mass") {
        checkKeys(t, {"type", "node", "mass_kg", "rotary_inertia_kgm2"}, where);
        FePointMass m;
        m.node = readNode(t.get("node"), where + ".node");
        m.mass_kg = requirePositive(t, "mass_kg", where);
        m.rotary_inertia_kgm2 = readVector(t, "rotary_inertia_kgm2", Eigen::Vector3d::Zero(), where);
        if ((m.rotary_inertia_kgm2.array() < 0).any())
            fail(&t, where + ": rotary inertia must not be negative");
        model_.masses.push_back(m);
    } else if (type == "rigid_link" || type == "coupled_dofs") {
        FeLink l;
        l.rigid = type == "rigid_link";
        checkKeys(t, {"type", "nodes", "dofs"}, where);
        twoNodes(l.master, l.slave);
        if (!l.rigid || t.get("dofs")) l.dofs = readDofs(t, "dofs", where);  // rigid: all by default
        model_.links.push_back(l);
    } else {
        fail(t.get("type"), where + ": unknown element type '" + type +
                                "', expected beam, shell, solid, spring, mass, rigid_link or "
                                "coupled_dofs");
    }
}

FeModel FeModelReader::read() {
    const toml::table root = parse();
    checkKeys(root, {"type", "nodes", "sections", "materials", "elements", "supports"},
              "the model");
    if (require<std::string>(root, "type", "the model") != "fe")
        fail(root.get("type"), "this reader takes type = \"fe\"");
    model_.source = getPath();
    const toml::array* nodes = root["nodes"].as_array();
    if (!nodes || nodes->empty()) fail(&root, "expected nodes = [[x, y, z], ...] in metres");
    for (const toml::node& n : *nodes) {
        const toml::array* xyz = n.as_array();
        std::optional<double> c[3];
        if (xyz && xyz->size() == 3)
            for (int i = 0; i < 3; ++i) c[i] = xyz->get(i)->value<double>();
        if (!c[0] || !c[1] || !c[2]) fail(&n, "nodes: expected [x, y, z] in metres");
        model_.nodes_m.emplace_back(*c[0], *c[1], *c[2]);
    }
    auto forEachTable = [&](const char* key, auto&& f) {
        const toml::node* n = root.get(key);
        if (!n) return;
        const toml::array* a = n->as_array();
        if (!a) fail(n, std::string(key) + ": expected an array of tables ([[" + key + "]])");
        for (size_t i = 0; i < a->size(); ++i) {
            const toml::table* t = a->get(i)->as_table();
            const std::string where = std::string(key) + "[" + std::to_string(i) + "]";
            if (!t) fail(a->get(i), where + ": expected a table");
            f(*t, where);
        }
    };
    forEachTable("sections", [&](const toml::table& t, const std::string& w) { readSection(t, w); });
    forEachTable("materials",
                 [&](const toml::table& t, const std::string& w) { readMaterialTable(t, w); });
    forEachTable("elements", [&](const toml::table& t, const std::string& w) { readElement(t, w); });
    forEachTable("supports", [&](const toml::table& t, const std::string& w) {
        checkKeys(t, {"node", "fixed"}, w);
        model_.supports.push_back({readNode(t.get("node"), w + ".node"), readDofs(t, "fixed", w)});
    });
    return model_;
}

}  // namespace

FeModel readFeModel(const std::string& path) { return FeModelReader(path).read(); }

}  // namespace tb
