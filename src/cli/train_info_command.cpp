#include "cli/commands.h"

#include "vehicle/consist.h"
#include "vehicle/linear_model.h"
#include "vehicle/static_equilibrium.h"

#include <nlohmann/json.hpp>

#include <cstdio>
#include <iostream>

namespace tb::cli {
namespace {

struct Options {
    std::string file;
    bool json = false;
};

void runTrainInfo(const Options& o) {
    const Train train = readTrain(o.file);
    std::vector<StaticEquilibrium> statics;
    for (const VehicleType& t : train.types)
        statics.push_back(calcStaticEquilibrium(t.spec, assembleLinearModel(t.spec)));

    nlohmann::json j;
    j["train"] = train.name;
    j["length_m"] = train.calcLength();
    double mass = 0;
    for (const TrainVehicle& v : train.vehicles) mass += train.types[v.type].spec.calcTotalMass();
    j["total_mass_kg"] = mass;
    j["vehicles"] = nlohmann::json::array();
    for (size_t i = 0; i < train.vehicles.size(); ++i) {
        const VehicleType& t = train.types[train.vehicles[i].type];
        j["vehicles"].push_back({{"index", i},
                                 {"type", t.name},
                                 {"length_m", t.length_m},
                                 {"mass_kg", t.spec.calcTotalMass()},
                                 {"front_m", train.vehicles[i].front_m}});
    }
    j["axles"] = nlohmann::json::array();
    double total_load = 0;
    for (const AxleLoad& a : train.axle_loads) {
        total_load += a.static_load_N;
        j["axles"].push_back({{"distance_from_front_m", a.distance_from_front_m},
                              {"static_load_kN", a.static_load_N / 1000}});
    }
    for (const Axle& a : train.hasVehicles() ? train.findAxles() : std::vector<Axle>{}) {
        const int type = train.vehicles[a.vehicle].type;
        const std::vector<int> w = train.types[type].spec.findWheelsets();
        const int k = std::find(w.begin(), w.end(), a.wheelset) - w.begin();
        const double load = statics[type].axle_load_N[k];
        total_load += load;
        j["axles"].push_back({{"vehicle", a.vehicle},
                              {"wheelset", train.types[type].spec.bodies[a.wheelset].name},
                              {"distance_from_front_m", a.distance_from_front_m},
                              {"static_load_kN", load / 1000}});
    }
    j["total_axle_load_kN"] = total_load / 1000;
    // A train of axle loads weighs what its axles carry.
    if (!train.hasVehicles()) j["total_mass_kg"] = mass = total_load / kStandardGravity_m_s2;
    j["total_weight_kN"] = mass * kStandardGravity_m_s2 / 1000;
    j["axle_count"] = j["axles"].size();

    if (o.json) {
        std::cout << j.dump(2) << "\n";
        return;
    }
    if (!train.hasVehicles()) {
        std::printf("%s: a train of axle loads, %zu axles over %.3f m, %.2f kN\n\n%4s %14s %10s\n",
                    train.name.c_str(), train.axle_loads.size(), train.calcLength(), total_load / 1000, "axle",
                    "from_front_m", "load_kN");
        for (size_t k = 0; k < train.axle_loads.size(); ++k)
            std::printf("%4zu %14.4f %10.2f\n", k + 1, train.axle_loads[k].distance_from_front_m,
                        train.axle_loads[k].static_load_N / 1000);
        return;
    }
    std::printf("%s: %zu vehicles, %.1f m, %.1f t; static equilibrium on a rigid track\n"
                "(g = %.5f m/s^2): axle loads sum to %.2f kN, the train weighs %.2f kN\n\n",
                train.name.c_str(), train.vehicles.size(), train.calcLength(), mass / 1000,
                kStandardGravity_m_s2, total_load / 1000, mass * kStandardGravity_m_s2 / 1000);
    std::printf("%4s %8s %-16s %-12s %14s %10s\n", "axle", "vehicle", "type", "wheelset",
                "from_front_m", "load_kN");
    int n = 0;
    for (const auto& a : j["axles"]) {
        const auto& v = j["vehicles"][a["vehicle"].get<int>()];
        std::printf("%4d %8d %-16s %-12s %14.3f %10.2f\n", ++n, a["vehicle"].get<int>(),
                    v["type"].get<std::string>().c_str(),
                    a["wheelset"].get<std::string>().c_str(),
                    a["distance_from_front_m"].get<double>(), a["static_load_kN"].get<double>());
    }
}

}  // namespace

void addTrainInfoCommand(CLI::App& app) {
    auto o = std::make_shared<Options>();
    CLI::App* cmd = app.add_subcommand(
        "train-info", "Vehicles, axle positions and static axle loads of a train (a consist or a train of axle loads)");
    cmd->add_option("file", o->file, "Train file (TOML), e.g. vehicles/etr500y.toml or vehicles/hslm_a1.toml")
        ->required();
    cmd->add_flag("--json", o->json, "Print JSON");
    cmd->callback([o] { runTrainInfo(*o); });
}

}  // namespace tb::cli
