// What a mode of the viaduct looks like, read from its shape and never from
// its frequency: the kind of motion of the steel box (vertical bending,
// torsion, lateral), its order (half-waves along a span) and the signed
// amplitude of each span, which says whether adjacent spans move in phase
// (the study's "symmetrical" pattern) or against each other.
#pragma once

#include "bridge/fe_assembly.h"
#include "bridge/viaduct_model.h"

#include <Eigen/Core>

#include <string>
#include <vector>

namespace tb {

struct ViaductModeShape {
    std::string kind;  // "vertical bending", "torsion", "lateral bending", "local"
    int order = 0;     // half-waves along the span that moves most
    std::vector<double> span_amplitude;  // signed, largest |.| = 1
    std::string description;
};

ViaductModeShape classifyViaductMode(const ViaductModel& v, const FeSystem& sys,
                                     const Eigen::VectorXd& shape);

// Symmetry score of spans 1-3 (the measured ones): +1 when each span is the
// mirror image of its neighbour about the pier between them (the study's
// "symmetrical" pattern), -1 when it is the negative mirror image
// ("anti-symmetrical"): (-1)^(n+1) 2 (a1 a2 + a2 a3) / (a1^2 + 2 a2^2 + a3^2).
double calcSpans123Phase(const ViaductModeShape& s);

}  // namespace tb
