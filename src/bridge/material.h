// An isotropic linear-elastic material, shared by the viaduct's description
// and the solid elements of a model written element by element.
#pragma once

namespace tb {

struct Material {
    double E_Pa = 0, poisson = 0, density_kg_m3 = 0;
    double getG() const { return E_Pa / (2 * (1 + poisson)); }
    // Lame's first parameter: sigma = lambda tr(eps) I + 2 G eps.
    double getLambda() const { return E_Pa * poisson / ((1 + poisson) * (1 - 2 * poisson)); }
};

}  // namespace tb
