// A multi-span composite railway viaduct built from its description
// (type = "composite-viaduct", e.g. bridge/sesia/sesia.toml): simply
// supported steel-concrete spans whose ballast and rails run on over the
// piers. Layout of the generated model in docs/bridge.md.
//
// Two representations of the steel box (key girder_model): "shell", its
// webs and bottom flange as shells, cross-frames as bars, the slab as shells
// tied to the web tops through stud springs; or "beam", one Timoshenko beam
// on the bearing line with the slab, ballast and panels as beams on offsets.
// In both the ballast and the four rails, on pads over sleeper seats, run on
// over the piers.
#pragma once

#include "bridge/fe_model.h"

#include <array>
#include <string>
#include <vector>

namespace tb {

struct ViaductStation {
    int span;          // 0-based
    double x_m;        // along the viaduct, from the first abutment
    // Per girder A, B, C (webs at y = +s, 0, -s): the bottom flange under the
    // web (the sensor points), and the two ends of the stud line over it,
    // on the steel and on the slab.
    std::array<int, 3> girder, stud_steel, stud_slab;
    std::vector<int> rails;  // per rail
    // The section's nodes: the closed cells (steel box, slab over it), the whole deck.
    std::vector<int> box, deck;
};

struct ViaductModel {
    std::string name;
    FeModel fe;
    int spans = 0;
    int first_span_number = 1;  // sensors, gauges and studs are named after the viaduct's span numbers
    double span_length_m = 0, pier_gap_m = 0;
    // The deck section's centre of mass above the bottom flange's mid-plane,
    // and its radius of gyration about the x axis through it.
    double mass_centre_z_m = 0, radius_of_gyration_m = 0;
    double box_axis_z_m = 0;  // mid-height of the box's closed cells, above the same origin
    double stud_stiffness_N_m = 0;  // one stud
    double strain_gauge_m = 1.0;    // SOFO gauge length
    std::vector<double> rail_y_m;
    std::vector<ViaductStation> stations;
    std::vector<double> span_mass_kg;  // per span, gap elements shared half and half
    std::vector<double> node_mass_kg;  // each element's mass shared by its nodes (for reading shapes)
};

ViaductModel readViaductModel(const std::string& path);

}  // namespace tb
