#include "bridge/material_reader.h"

namespace tb {

Material readMaterial(const TomlReader& r, const toml::table& t, const std::string& where,
                      const char* E, const char* nu, const char* rho) {
    const double poisson = r.require<double>(t, nu, where);
    if (!(poisson > -1 && poisson < 0.5))
        r.fail(t.get(nu), where + "." + nu + " must lie in (-1, 0.5)");
    return {r.requirePositive(t, E, where), poisson, r.requirePositive(t, rho, where)};
}

}  // namespace tb
