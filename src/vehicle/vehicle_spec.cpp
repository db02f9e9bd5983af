#include "vehicle/vehicle_spec.h"

namespace tb {

const char* getAxisName(Axis axis) {
    switch (axis) {
        case Axis::X: return "x";
        case Axis::Y: return "y";
        case Axis::Z: return "z";
        case Axis::RX: return "rx";
        case Axis::RY: return "ry";
        case Axis::RZ: return "rz";
    }
    return "?";
}

double VehicleSpec::calcTotalMass() const {
    double m = 0;
    for (const auto& b : bodies) m += b.mass_kg;
    return m;
}

int VehicleSpec::findCarBody() const {
    int heaviest = 0;
    for (int b = 1; b < static_cast<int>(bodies.size()); ++b)
        if (bodies[b].mass_kg > bodies[heaviest].mass_kg) heaviest = b;
    return heaviest;
}

std::vector<int> VehicleSpec::findWheelsets() const {
    std::vector<int> w;
    for (int i = 0; i < static_cast<int>(bodies.size()); ++i)
        if (bodies[i].is_wheelset) w.push_back(i);
    return w;
}

}  // namespace tb
