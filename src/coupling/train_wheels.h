// Where a train's wheels are: every wheel of every vehicle, with its rail
// line, its place in the frame that travels with the train and its static
// load. One layout serves every solver (monolithic, staggered, moving load),
// so they load the bridge at the same points with the same forces.
#pragma once

#include "bridge/modal_bridge.h"
#include "vehicle/consist.h"
#include "vehicle/linear_model.h"
#include "vehicle/static_equilibrium.h"

#include <string>
#include <vector>

namespace tb {

struct TrainWheel {
    int vehicle = 0;         // from the front; -1 in a train of axle loads
    int wheelset = 0;        // body index in the vehicle's spec; the axle in a train of axle loads
    int rail_line = 0;       // in ModalBridge::rail_lines
    bool left_rail = true;   // which rail's irregularity it feels (track/irregularity_profile.h)
    double x_ref_m = 0;      // travelling frame: the leading axle at 0, x forward
    double y_m = 0;          // contact point, lateral (y left), track frame
    double static_load_N = 0;
    std::string name;        // vN_wsK_left / _right; aK_left / _right in a train of axle loads
};

struct TrainLayout {
    std::vector<TrainWheel> wheels;        // vehicle by vehicle, wheelset by wheelset, left first
    std::vector<double> vehicle_origin_m;  // each vehicle's frame origin in the travelling frame
    std::vector<LinearVehicleModel> models;       // per vehicle type
    std::vector<StaticEquilibrium> equilibria;    // per vehicle type
    double last_axle_m = 0;                // behind the leading axle, >= 0
};

// The train on `track` (rail lines trackN_left/right, or a bridge's only line
// twice with contact points 1.5 m apart). InputError when the bridge lacks them.
TrainLayout calcTrainLayout(const Train& train, const ModalBridge& bridge, int track);

}  // namespace tb
