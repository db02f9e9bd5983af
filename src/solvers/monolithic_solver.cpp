#include "solvers/monolithic_solver.h"

#include "coupling/quasi_static_modes.h"
#include "coupling/train_on_bridge.h"
#include "signal/second_derivative.h"

#include <chrono>
#include <cmath>
#include <memory>
#include <sstream>

namespace tb {
namespace {

std::unique_ptr<SimTK::Integrator> makeIntegrator(const IntegratorSettings& s,
                                                  const SimTK::MultibodySystem& system) {
    std::unique_ptr<SimTK::Integrator> i;
    switch (s.method) {
    case IntegratorMethod::RkMerson: i = std::make_unique<SimTK::RungeKuttaMersonIntegrator>(system); break;
    case IntegratorMethod::Rk3: i = std::make_unique<SimTK::RungeKutta3Integrator>(system); break;
    case IntegratorMethod::RkFeldberg: i = std::make_unique<SimTK::RungeKuttaFeldbergIntegrator>(system); break;
    case IntegratorMethod::Verlet: i = std::make_unique<SimTK::VerletIntegrator>(system); break;
    }
    if (s.fixed_step_s > 0) {
        i->setFixedStepSize(s.fixed_step_s);
    } else {
        i->setAccuracy(s.accuracy);
        i->setMaximumStepSize(s.max_step_s);
    }
    return i;
}

// The first state that is not finite, named for the message.
std::string findBadState(const SimTK::State& s, const TrainOnBridge& system) {
    const ModalBridgeForce& bridge = system.getBridgeForce();
    const Eigen::VectorXd q = bridge.getModalCoordinates(s), qdot = bridge.getModalVelocities(s);
    for (int i = 0; i < q.size(); ++i)
        if (!std::isfinite(q[i]) || !std::isfinite(qdot[i]))
            return "bridge mode " + std::to_string(system.getIntegratedModes()[i] + 1);
    // NQ and NU differ where a mobilizer's orientation is a quaternion.
    for (int i = 0; i < s.getNQ(); ++i)
        if (!std::isfinite(s.getQ()[i])) return "vehicle coordinate q" + std::to_string(i) + " (Simbody index)";
    for (int i = 0; i < s.getNU(); ++i)
        if (!std::isfinite(s.getU()[i])) return "vehicle speed u" + std::to_string(i) + " (Simbody index)";
    return "";
}

}  // namespace

Results runMonolithic(const Train& train, const ModalBridge& bridge, const RunSettings& settings,
                      const std::function<void(double, double)>& progress) {
    const auto start = std::chrono::steady_clock::now();
    // The stiff modes leave the integrated system (coupling/quasi_static_modes.h).
    const double cutoff_hz = settings.integrator.quasi_static_above_hz;
    if (cutoff_hz > 0 && findDynamicModes(bridge, cutoff_hz).empty()) {
        std::ostringstream m;
        m << "[solver] quasi_static_above_hz = " << cutoff_hz << " Hz is below every mode of bridge '" << bridge.name
          << "' (the lowest at " << bridge.frequency_hz.minCoeff() << " Hz): the monolithic system needs a mode to integrate";
        throw UnusableSettings(m.str());
    }
    const TrainOnBridge system(train, bridge, settings.placement, settings.contact, settings.irregularity, cutoff_hz);
    const std::vector<int>& integrated = system.getIntegratedModes();
    const ModalBridgeForce& force = system.getBridgeForce();
    const double t_end = calcEndTime(settings, system.getLayout().last_axle_m, bridge.length_m);
    const int samples = calcSampleCount(settings, t_end);
    const IntegratorSettings& integration = settings.integrator;
    if (integration.fixed_step_s > 0) checkStepCount(t_end, integration.fixed_step_s, "[solver] fixed_step_s");
    else checkStepCount(t_end, integration.max_step_s, "[solver] max_step_s");
    checkIrregularityCoverage(settings, system.getLayout().last_axle_m, t_end);
    const int n = bridge.getModeCount(), vehicles = system.getVehicleCount();
    const int wheels = force.getWheelCount();

    Results r = allocateResults(SolverKind::Monolithic, settings.placement.speed_m_s, settings.output_rate_hz, samples, n, vehicles, wheels);
    describeTrain(train, system.getLayout(), r);
    r.irregular_track = settings.irregularity != nullptr;

    SimTK::State state = system.makeInitialState();
    std::unique_ptr<SimTK::Integrator> integrator = makeIntegrator(settings.integrator, system.getSystem());
    SimTK::TimeStepper stepper(system.getSystem(), *integrator);
    stepper.initialize(state);
    auto last_report = start;
    const QuasiStaticModes* stiff = force.getQuasiStaticModes();
    Eigen::VectorXd q_stiff;
    for (int k = 0; k < samples; ++k) {
        const double t = k / settings.output_rate_hz;
        if (k > 0) {
            // Simbody's own failures (a step too small, a step that failed) are the run's
            // divergence; ours pass on as what they are.
            try {
                stepper.stepTo(t);
            } catch (const SimTK::Exception::Base& e) {
                std::ostringstream m;
                m << "the simulation diverged at t = " << integrator->getTime()
                  << " s: the integrator failed (" << e.what() << ")";
                throw SimulationDiverged(m.str());
            }
        }
        const SimTK::State& s = integrator->getState();
        system.getSystem().realize(s, SimTK::Stage::Acceleration);
        const std::string bad = findBadState(s, system);
        if (!bad.empty()) {
            std::ostringstream m;
            m << "the simulation diverged at t = " << s.getTime() << " s: " << bad
              << " is not finite (try a smaller step or accuracy in [solver])";
            throw SimulationDiverged(m.str());
        }
        r.time_s[k] = s.getTime();
        r.q(k, integrated) = force.getModalCoordinates(s).transpose();
        r.qddot(k, integrated) = force.getModalAccelerations(s).transpose();
        for (int v = 0; v < vehicles; ++v) {
            const SimTK::Vec3 a = system.getCarBody(v).getBodyOriginAcceleration(s);
            r.carbody_vertical_mps2(k, v) = a[2];
            r.carbody_lateral_mps2(k, v) = a[1];
        }
        const std::vector<SpringEnd>& floor = system.getFloorStations();
        for (size_t i = 0; i < floor.size(); ++i) {
            const SimTK::Vec3 a = system.getSystem().getMatterSubsystem().getMobilizedBody(floor[i].body)
                                      .findStationAccelerationInGround(s, floor[i].station);
            r.floor_vertical_mps2(k, i) = a[2];
            r.floor_lateral_mps2(k, i) = a[1];
        }
        const WheelForces& c = force.getWheelForces(s);
        if (stiff) {
            force.calcQuasiStaticCoordinates(s, q_stiff);
            r.q(k, stiff->getModes()) = q_stiff.transpose();
        }
        for (int w = 0; w < wheels; ++w) {
            r.wheel_normal_N(k, w) = c.normal_N[w];
            r.wheel_lateral_N(k, w) = c.lateral_N[w];
        }
        if (c.wheels_off > 0) ++r.lost_contact_samples;
        const auto now = std::chrono::steady_clock::now();
        if (progress && now - last_report > std::chrono::seconds(1)) {
            progress(t, t_end);
            last_report = now;
        }
    }
    if (stiff && samples >= 4)
        r.qddot(Eigen::all, stiff->getModes()) =
            calcSecondDerivative(r.q(Eigen::all, stiff->getModes()), 1 / settings.output_rate_hz);
    r.quasi_static_modes = stiff ? stiff->getModeCount() : 0;
    r.quasi_static_above_hz = system.getQuasiStaticCutoffHz();
    r.steps = integrator->getNumStepsTaken();
    r.realizations = integrator->getNumRealizations();
    r.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return r;
}

}  // namespace tb
