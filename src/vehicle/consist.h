// A train, in one of two files (TOML, docs/vehicles.md): a consist naming
// vehicle types, their URDF files and lengths, and their order from the
// front (axle positions follow from the vehicle lengths and the wheelset
// positions in each URDF); or a train of axle loads, each axle's distance
// behind the first and its static load, without vehicles (EN 1991-2's HSLM
// trains, a real train's axle list from a line's register), which only the
// moving-load solver runs.
#pragma once

#include "vehicle/vehicle_spec.h"

#include <string>
#include <vector>

namespace tb {

// A passenger coach's floor above the rail (high-speed and intercity
// coaches: 1.1 to 1.3 m), for a vehicle type whose file gives none.
inline constexpr double kDefaultFloorHeight_m = 1.2;

struct VehicleType {
    std::string name;
    std::string file;  // its URDF
    double length_m = 0;
    // Height of the passengers' floor above the rail, where comfort is
    // measured (vehicle/floor_points.h); key floor_height_m.
    double floor_height_m = kDefaultFloorHeight_m;
    VehicleSpec spec;
};

struct TrainVehicle {
    int type;            // index into Train::types
    double front_m = 0;  // distance of its front end behind the train's front
};

struct Axle {
    int vehicle;                  // index into Train::vehicles; -1 in a train of axle loads
    int wheelset;                 // body index in the vehicle's spec; the axle's index in a train of axle loads
    double distance_from_front_m; // behind the train's front
};

struct AxleLoad {
    double distance_from_front_m = 0;  // behind the first axle
    double static_load_N = 0;
};

struct Train {
    std::string name;
    std::string file;  // the train file it was read from
    std::vector<VehicleType> types;
    std::vector<TrainVehicle> vehicles;
    std::vector<AxleLoad> axle_loads;  // a train of axle loads: no types, no vehicles

    bool hasVehicles() const { return !vehicles.empty(); }
    // Front to back; a train of axle loads from its first axle to its last.
    double calcLength() const;
    // Every axle of the train, front to back.
    std::vector<Axle> findAxles() const;
    // How far the last axle runs behind the first.
    double calcLastAxleOffset() const;
};

// Throws InputError naming the file, the line and the key.
Train readTrain(const std::string& path);

}  // namespace tb
