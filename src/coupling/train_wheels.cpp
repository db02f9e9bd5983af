#include "coupling/train_wheels.h"

#include "io/input_error.h"

namespace tb {
namespace {

// Contact points 1.5 m apart (standard gauge) when the bridge has one rail line.
constexpr double kHalfContactSpacing_m = 0.75;

}  // namespace

TrainLayout calcTrainLayout(const Train& train, const ModalBridge& bridge, int track) {
    const auto [left, right] = bridge.findTrackRails(track);
    if (left < 0)
        throw InputError(bridge.name, 0, "the bridge has no rail lines track" +
                                             std::to_string(track) + "_left/_right");
    if (left != right && bridge.rail_lines[left].y_m <= bridge.rail_lines[right].y_m)
        throw InputError(bridge.name, 0, "rail line " + bridge.rail_lines[left].name +
                                             " must lie left of (y above) " + bridge.rail_lines[right].name);
    const double half_spacing = left != right
                                    ? 0.5 * (bridge.rail_lines[left].y_m - bridge.rail_lines[right].y_m)
                                    : kHalfContactSpacing_m;
    TrainLayout t;
    for (const VehicleType& type : train.types) {
        t.models.push_back(assembleLinearModel(type.spec));
        t.equilibria.push_back(calcStaticEquilibrium(type.spec, t.models.back()));
    }
    const std::vector<Axle> axles = train.findAxles();
    const double lead = axles.front().distance_from_front_m;
    t.last_axle_m = train.calcLastAxleOffset();
    for (int a = 0; a < static_cast<int>(train.axle_loads.size()); ++a)
        for (int side : {+1, -1}) {
            TrainWheel w;
            w.vehicle = -1;
            w.wheelset = a;
            w.rail_line = side > 0 ? left : right;
            w.left_rail = side > 0;
            w.x_ref_m = -train.axle_loads[a].distance_from_front_m;
            w.y_m = side * half_spacing;
            w.static_load_N = 0.5 * train.axle_loads[a].static_load_N;
            w.name = "a" + std::to_string(a + 1) + (side > 0 ? "_left" : "_right");
            t.wheels.push_back(w);
        }
    for (int v = 0; v < static_cast<int>(train.vehicles.size()); ++v) {
        const VehicleType& type = train.types[train.vehicles[v].type];
        const double origin = lead - (train.vehicles[v].front_m + type.length_m / 2);
        t.vehicle_origin_m.push_back(origin);
        const StaticEquilibrium& eq = t.equilibria[train.vehicles[v].type];
        const std::vector<int> wheelsets = type.spec.findWheelsets();
        for (size_t k = 0; k < wheelsets.size(); ++k)
            for (int side : {+1, -1}) {
                TrainWheel w;
                w.vehicle = v;
                w.wheelset = wheelsets[k];
                w.rail_line = side > 0 ? left : right;
                w.left_rail = side > 0;
                w.x_ref_m = origin + type.spec.bodies[wheelsets[k]].com_m.x();
                w.y_m = side * half_spacing;
                w.static_load_N = 0.5 * eq.axle_load_N[k];
                w.name = "v" + std::to_string(v + 1) + "_ws" + std::to_string(k + 1) +
                         (side > 0 ? "_left" : "_right");
                t.wheels.push_back(w);
            }
    }
    return t;
}

}  // namespace tb
