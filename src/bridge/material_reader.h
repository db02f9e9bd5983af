// Reads a Material from a TOML table: positive E and density, Poisson's
// ratio in (-1, 0.5) (where the elasticity is positive definite); errors name
// the key's line.
#pragma once

#include "bridge/material.h"
#include "io/toml_reader.h"

#include <string>

namespace tb {

Material readMaterial(const TomlReader& r, const toml::table& t, const std::string& where,
                      const char* E = "E_Pa", const char* nu = "poisson",
                      const char* rho = "density_kg_m3");

}  // namespace tb
