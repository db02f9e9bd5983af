#include "coupling/rail_fit.h"

#include "io/input_error.h"

#include <Eigen/QR>

namespace tb {

Eigen::MatrixXd calcRailFit(const VehicleSpec& spec, const LinearVehicleModel& model,
                            const std::vector<int>& wheelsets, const std::vector<double>& contact_y_m) {
    const std::vector<int>& held = model.held;
    const int wheels = wheelsets.size();
    // Contact Jacobian: rail-level contact points' (z, y) per held coordinate.
    Eigen::MatrixXd contact(2 * wheels, held.size());
    for (int j = 0; j < wheels; ++j) {
        const RigidBodySpec& ws = spec.bodies[wheelsets[j]];
        const Eigen::MatrixXd J =
            calcPointJacobian(spec, model, wheelsets[j], Eigen::Vector3d(ws.com_m.x(), contact_y_m[j], 0));
        for (size_t h = 0; h < held.size(); ++h) {
            contact(2 * j, h) = J(2, held[h]);
            contact(2 * j + 1, h) = J(1, held[h]);
        }
    }
    // Every wheelset coordinate must move a contact point, or the rail could not hold it.
    for (size_t h = 0; h < held.size(); ++h)
        if (contact.col(h).isZero(0)) {
            const Dof d = model.dofs[held[h]];
            throw InputError(spec.file, 0, "wheelset '" + spec.bodies[d.body].name + "', coordinate " +
                                               getAxisName(d.axis) +
                                               ": the rail cannot hold it (perfect contact keeps "
                                               "wheelsets on the rail through y, z and rx only; the "
                                               "monolithic solver's [contact] law = \"hertz\" lets "
                                               "a wheelset move freely)");
        }
    const Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd> fit(contact);
    if (fit.rank() < static_cast<int>(held.size()))
        throw InputError(spec.file, 0, "the wheelsets' coordinates are not independent at the rails");
    return fit.pseudoInverse();
}

}  // namespace tb
