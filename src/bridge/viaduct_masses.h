// A viaduct model's mass bookkeeping, from its finite elements: the mass of
// each span and the deck section's centre of mass and radius of gyration.
#pragma once

#include "bridge/viaduct_model.h"

namespace tb {

// Fills v.span_mass_kg, v.node_mass_kg, v.mass_centre_z_m and v.radius_of_gyration_m from v.fe.
void calcViaductMasses(ViaductModel& v);

}  // namespace tb
