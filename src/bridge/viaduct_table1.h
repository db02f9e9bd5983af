// The study's Table 1 read off a viaduct's modes: each family (first and
// second vertical bending, first and second torsion) has seven close
// members, one per pattern of the spans' phases; the table quotes two of
// them, the most in-phase over spans 1-3 (the study's "symmetrical") and the
// most alternating ("anti-symmetrical"), by calcSpans123Phase. A single span
// (the study's own model, Table 4) has no phases: both are its lowest member.
#pragma once

#include "bridge/viaduct_mode_shapes.h"

#include <string>
#include <vector>

namespace tb {

struct Table1Family {
    std::string key;   // as written out: "first_vertical_bending", ...
    std::string kind;  // ViaductModeShape::kind of its members
    int order = 0;     // ViaductModeShape::order of its members
    // 0-based indices into the shapes; -1 when no mode of the family was computed.
    int symmetric_mode = -1, antisymmetric_mode = -1;
};

// The four families in Table 1's order, each with its two members among
// `shapes` (ties: the lower mode).
std::vector<Table1Family> findTable1Families(const std::vector<ViaductModeShape>& shapes);

}  // namespace tb
