// All spring-dampers of a vehicle as one Simbody force element: per element,
// the relative displacement of two body stations along the track axes,
// times the per-axis stiffness and damping. One element instead of one
// Simbody Force per spring keeps the force loop flat and cheap.
#pragma once

#include <Simbody.h>

#include <vector>

namespace tb {

// A spring-damper's force on its child end, per track axis: -k d - c v for
// the stretch d (child minus parent) and its rate v; and its energy.
inline SimTK::Vec3 calcSpringDamperForce(const SimTK::Vec3& k, const SimTK::Vec3& c,
                                         const SimTK::Vec3& d, const SimTK::Vec3& v) {
    return SimTK::Vec3(-k[0] * d[0] - c[0] * v[0], -k[1] * d[1] - c[1] * v[1], -k[2] * d[2] - c[2] * v[2]);
}
inline double calcSpringEnergy(const SimTK::Vec3& k, const SimTK::Vec3& d) {
    return 0.5 * (k[0] * d[0] * d[0] + k[1] * d[1] * d[1] + k[2] * d[2] * d[2]);
}

class SuspensionForce : public SimTK::Force::Custom::Implementation {
public:
    struct Element {
        SimTK::MobilizedBodyIndex parent, child;
        SimTK::Vec3 station_on_parent, station_on_child;  // coincide in the reference
        SimTK::Vec3 stiffness_N_m, damping_Ns_m;          // along track x, y, z
    };

    SuspensionForce(const SimTK::SimbodyMatterSubsystem& matter, std::vector<Element> elements)
        : matter_(matter), elements_(std::move(elements)) {}

    void calcForce(const SimTK::State& state, SimTK::Vector_<SimTK::SpatialVec>& body_forces,
                   SimTK::Vector_<SimTK::Vec3>& particle_forces,
                   SimTK::Vector& mobility_forces) const override;
    SimTK::Real calcPotentialEnergy(const SimTK::State& state) const override;

private:
    SimTK::Vec3 calcStretch(const SimTK::State& state, const Element& e) const;

    const SimTK::SimbodyMatterSubsystem& matter_;
    std::vector<Element> elements_;
};

}  // namespace tb
