#include "vehicle/consist.h"

#include "io/toml_reader.h"
#include "vehicle/urdf_reader.h"

#include <algorithm>
#include <filesystem>
#include <cmath>
#include <map>

namespace tb {
namespace {

class ConsistReader : public TomlReader {
public:
    using TomlReader::TomlReader;
    Train read();

private:
    Train readConsist(const toml::table& root);
    Train readAxleLoads(const toml::table& root);
};

Train ConsistReader::read() {
    const toml::table root = parse();
    return root.get("axles") ? readAxleLoads(root) : readConsist(root);
}

Train ConsistReader::readAxleLoads(const toml::table& root) {
    checkKeys(root, {"name", "axles"}, "the train of axle loads");
    Train train;
    train.name = require<std::string>(root, "name", "the train of axle loads");
    const toml::array* axles = root["axles"].as_array();
    if (!axles || axles->empty())
        fail(root.get("axles"), "expected axles = [{ distance_from_front_m = ..., static_load_kN = ... }, ...], "
                                "the first axle at 0");
    for (const toml::node& n : *axles) {
        const std::string where = "axles[" + std::to_string(train.axle_loads.size() + 1) + "]";
        const toml::table* t = n.as_table();
        if (!t) fail(&n, where + ": expected { distance_from_front_m = ..., static_load_kN = ... }");
        checkKeys(*t, {"distance_from_front_m", "static_load_kN"}, where);
        AxleLoad a;
        a.distance_from_front_m = requireInRange(*t, "distance_from_front_m", where, 0, 1e4, true);
        a.static_load_N = 1e3 * requireInRange(*t, "static_load_kN", where, 0, 1e4);
        if (train.axle_loads.empty() && a.distance_from_front_m != 0)
            fail(t->get("distance_from_front_m"), where + ": the first axle is the train's front, at 0 m");
        if (!train.axle_loads.empty() && a.distance_from_front_m <= train.axle_loads.back().distance_from_front_m)
            fail(t->get("distance_from_front_m"), where + ": expected a distance beyond the axle before it (" +
                                                      std::to_string(train.axle_loads.back().distance_from_front_m) +
                                                      " m), the axles in order from the front");
        train.axle_loads.push_back(a);
    }
    return train;
}

Train ConsistReader::readConsist(const toml::table& root) {
    checkKeys(root, {"name", "types", "consist"}, "the consist file (or axles = [...] for a train of axle loads)");
    Train train;
    train.name = require<std::string>(root, "name", "the consist file");

    const toml::table* types = root["types"].as_table();
    if (!types || types->empty())
        fail(&root, "expected a [types.NAME] table for each vehicle type");
    std::map<std::string, int> index;
    const std::filesystem::path dir = std::filesystem::path(getPath()).parent_path();
    for (const auto& [key, node] : *types) {
        const std::string where = "types." + std::string(key.str());
        const toml::table* t = node.as_table();
        if (!t) fail(&node, where + ": expected a table with 'file' and 'length_m'");
        checkKeys(*t, {"file", "length_m", "floor_height_m"}, where);
        VehicleType type;
        type.name = std::string(key.str());
        type.length_m = requireInRange(*t, "length_m", where, 0, 1000);
        type.file = (dir / require<std::string>(*t, "file", where)).string();
        type.spec = readVehicleSpec(type.file);
        if (t->get("floor_height_m")) type.floor_height_m = requireInRange(*t, "floor_height_m", where, 0, 10);
        if (type.spec.findWheelsets().empty())
            fail(t->get("file"), where + ": " + type.file + " has no <wheelset>: nothing of the vehicle rests on the rails");
        for (int w : type.spec.findWheelsets()) {
            const double x = type.spec.bodies[w].com_m.x();
            if (std::abs(x) > type.length_m / 2)
                fail(t->get("length_m"), where + ": wheelset '" + type.spec.bodies[w].name +
                                             "' at x = " + std::to_string(x) +
                                             " m lies outside the vehicle's length");
        }
        index[type.name] = train.types.size();
        train.types.push_back(std::move(type));
    }

    const toml::array* consist = root["consist"].as_array();
    if (!consist || consist->empty())
        fail(&root, "expected consist = [\"TYPE\", ...], the vehicles from the front");
    double front = 0;
    for (const toml::node& n : *consist) {
        std::optional<std::string> name = n.value<std::string>();
        if (!name) fail(&n, "consist: expected the name of a vehicle type");
        auto it = index.find(*name);
        if (it == index.end()) fail(&n, "consist: no vehicle type '" + *name + "' in [types]");
        train.vehicles.push_back({it->second, front});
        front += train.types[it->second].length_m;
    }
    return train;
}

}  // namespace

double Train::calcLength() const {
    if (!hasVehicles()) return axle_loads.back().distance_from_front_m;
    double l = 0;
    for (const TrainVehicle& v : vehicles) l += types[v.type].length_m;
    return l;
}

double Train::calcLastAxleOffset() const {
    const std::vector<Axle> axles = findAxles();
    return axles.back().distance_from_front_m - axles.front().distance_from_front_m;
}

std::vector<Axle> Train::findAxles() const {
    std::vector<Axle> axles;
    for (int i = 0; i < static_cast<int>(axle_loads.size()); ++i)
        axles.push_back({-1, i, axle_loads[i].distance_from_front_m});
    for (int i = 0; i < static_cast<int>(vehicles.size()); ++i) {
        const VehicleType& t = types[vehicles[i].type];
        // The vehicle frame's origin is at its centre, x forward.
        for (int w : t.spec.findWheelsets())
            axles.push_back({i, w, vehicles[i].front_m + t.length_m / 2 - t.spec.bodies[w].com_m.x()});
    }
    std::stable_sort(axles.begin(), axles.end(), [](const Axle& a, const Axle& b) {
        return a.distance_from_front_m < b.distance_from_front_m;
    });
    return axles;
}

Train readTrain(const std::string& path) {
    Train train = ConsistReader(path).read();
    train.file = path;
    return train;
}

}  // namespace tb
