// What a solver hands to the outputs, the same for every solver: samples in
// time of the modal coordinates and accelerations (every bridge output is a
// recovery row times these), the car bodies' accelerations and the
// wheel-rail forces.
#pragma once

#include "solvers/solver_kind.h"

#include <Eigen/Core>

#include <string>
#include <vector>

namespace tb {

struct Results {
    SolverKind solver = SolverKind::Monolithic;
    double speed_m_s = 0;
    double output_rate_hz = 0;              // of the samples
    bool irregular_track = false;           // the wheels ran over an irregularity profile
    double wall_time_s = 0;
    Eigen::VectorXd time_s;                 // samples
    Eigen::MatrixXd q, qddot;               // samples x modes
    Eigen::MatrixXd carbody_vertical_mps2;  // samples x vehicles, at the centre of mass
    Eigen::MatrixXd carbody_lateral_mps2;
    // Comfort: every vehicle's floor points (vehicle/floor_points.h),
    // vehicle by vehicle; empty for a solver without vehicles.
    Eigen::MatrixXd floor_vertical_mps2;    // samples x floor points
    Eigen::MatrixXd floor_lateral_mps2;
    std::vector<std::string> floor_point_names;  // v1_floor_centre, v1_floor_bogie_front, ...
    std::vector<int> floor_point_vehicle;
    Eigen::MatrixXd wheel_normal_N;         // samples x wheels, total (static + dynamic)
    Eigen::MatrixXd wheel_lateral_N;        // rail on wheel, y left
    std::vector<double> wheel_static_N;     // per wheel
    std::vector<int> wheel_vehicle;         // per wheel
    std::vector<std::string> wheel_names;   // per wheel: v1_ws1_left, ...
    std::vector<std::string> vehicle_type;  // per vehicle
    int lost_contact_samples = 0;           // samples with at least one wheel off its rail
    long steps = 0, realizations = 0;       // the integrator's cost
    int quasi_static_modes = 0;             // monolithic: modes kept quasi-statically,
    double quasi_static_above_hz = 0;       // those above this frequency
    // Staggered: iterations between the subsystems, in all and at most in a
    // step, and the steps that reached the iteration limit unconverged.
    long iterations = 0, unconverged_steps = 0;
    int max_step_iterations = 0;
    double first_unconverged_time_s = -1;   // < 0: none
};

struct Train;
struct TrainLayout;

// Results with every history sized (samples x modes, vehicles, wheels) for
// a solver to fill in: the modal histories left for it to write, the others zero.
Results allocateResults(SolverKind solver, double speed_m_s, double output_rate_hz, int samples,
                        int modes, int vehicles, int wheels);

// The wheels' names, vehicles and static loads from the train's layout.
void describeWheels(const TrainLayout& layout, Results& r);
// The same, each vehicle's type and its floor points, their histories
// sized: for solvers that move the vehicles.
void describeTrain(const Train& train, const TrainLayout& layout, Results& r);

}  // namespace tb
