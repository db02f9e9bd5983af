#include "vehicle/multibody_linearization.h"

namespace tb {

LinearizedSystem linearizeHeldVehicle(const MultibodyVehicle& vehicle,
                                      const LinearVehicleModel& model,
                                      const std::vector<int>& coordinates) {
    const SimTK::MultibodySystem& system = vehicle.getSystem();
    SimTK::State state = vehicle.makeHeldState();
    const int n = coordinates.size();
    std::vector<SimTK::UIndex> u(n);
    std::vector<SimTK::QIndex> q(n);
    for (int i = 0; i < n; ++i) {
        const Dof d = model.dofs[coordinates[i]];
        u[i] = vehicle.getUIndex(state, d.body, d.local);
        q[i] = vehicle.getQIndex(state, d.body, d.local);
    }

    LinearizedSystem lin;
    system.realize(state, SimTK::Stage::Position);
    SimTK::Matrix Mfull;
    vehicle.getMatter().calcM(state, Mfull);
    lin.M.resize(n, n);
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) lin.M(i, j) = Mfull(u[i], u[j]);

    // Central differences: error ~ h^2 times the third derivative, ~1e-12 here.
    const double h = 1e-6;
    auto calcUDot = [&](SimTK::State& s) {
        system.realize(s, SimTK::Stage::Acceleration);
        Eigen::VectorXd a(n);
        for (int i = 0; i < n; ++i) a[i] = s.getUDot()[u[i]];
        return a;
    };
    Eigen::MatrixXd dA_dq(n, n), dA_du(n, n);
    for (int j = 0; j < n; ++j) {
        for (const bool position : {true, false}) {
            SimTK::State plus = state, minus = state;
            if (position) {
                plus.updQ()[q[j]] += h;
                minus.updQ()[q[j]] -= h;
            } else {
                plus.updU()[u[j]] += h;
                minus.updU()[u[j]] -= h;
            }
            const Eigen::VectorXd col = (calcUDot(plus) - calcUDot(minus)) / (2 * h);
            (position ? dA_dq : dA_du).col(j) = col;
        }
    }
    // M u' = f(q, u) about an equilibrium where u' = 0: K = -df/dq, C = -df/du.
    lin.K = -lin.M * dA_dq;
    lin.C = -lin.M * dA_du;
    return lin;
}

std::vector<VehicleMode> calcHeldVehicleModes(const VehicleSpec& spec) {
    const LinearVehicleModel model = assembleLinearModel(spec);
    const MultibodyVehicle vehicle(spec);
    const LinearizedSystem lin = linearizeHeldVehicle(vehicle, model, model.free);
    std::vector<Dof> dofs;
    for (int i : model.free) dofs.push_back(model.dofs[i]);
    return calcVehicleModes(spec, dofs, lin.M, lin.C, lin.K);
}

}  // namespace tb
