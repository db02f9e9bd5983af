#include "solvers/results.h"

#include "coupling/train_wheels.h"
#include "solvers/run_settings.h"
#include "vehicle/floor_points.h"

#ifdef __linux__
#include <sys/mman.h>

#include <cstdint>
#endif

#include <sstream>

namespace tb {
namespace {

// The modal histories are the run's largest memory (300 modes at 500 Hz:
// 11 MB each). Touching fresh 4 KiB pages costs ~13 us each on the virtual
// machines we measure, most of a moving-load run; transparent huge pages,
// where the kernel offers them, make that a few faults.
void adviseHugePages(Eigen::MatrixXd& m) {
#ifdef __linux__
    constexpr std::uintptr_t kPage = 4096;
    std::uintptr_t begin = reinterpret_cast<std::uintptr_t>(m.data());
    std::uintptr_t end = begin + m.size() * sizeof(double);
    begin = (begin + kPage - 1) & ~(kPage - 1);
    end &= ~(kPage - 1);
    if (end > begin) madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);
#else
    (void)m;
#endif
}

}  // namespace

Results allocateResults(SolverKind solver, double speed_m_s, double output_rate_hz, int samples,
                        int modes, int vehicles, int wheels) {
    const double values = static_cast<double>(samples) * (2.0 * modes + 2.0 * vehicles + 2.0 * wheels + 1);
    if (values > kMaxHistoryValues) {
        std::ostringstream m;
        m << samples << " samples of " << modes << " modes, " << vehicles << " vehicles and " << wheels
          << " wheels: " << values << " values, more than the " << kMaxHistoryValues << " a run may hold";
        throw UnusableSettings(m.str());
    }
    Results r;
    r.solver = solver;
    r.speed_m_s = speed_m_s;
    r.output_rate_hz = output_rate_hz;
    r.time_s.resize(samples);
    r.q.resize(samples, modes);
    r.qddot.resize(samples, modes);
    adviseHugePages(r.q);
    adviseHugePages(r.qddot);
    r.carbody_vertical_mps2.setZero(samples, vehicles);
    r.carbody_lateral_mps2.setZero(samples, vehicles);
    r.wheel_normal_N.setZero(samples, wheels);
    r.wheel_lateral_N.setZero(samples, wheels);
    return r;
}

void describeWheels(const TrainLayout& layout, Results& r) {
    for (const TrainWheel& w : layout.wheels) {
        r.wheel_vehicle.push_back(w.vehicle);
        r.wheel_names.push_back(w.name);
        r.wheel_static_N.push_back(w.static_load_N);
    }
}

void describeTrain(const Train& train, const TrainLayout& layout, Results& r) {
    describeWheels(layout, r);
    for (int v = 0; v < static_cast<int>(train.vehicles.size()); ++v) {
        const VehicleType& type = train.types[train.vehicles[v].type];
        r.vehicle_type.push_back(type.name);
        for (const FloorPoint& p : findFloorPoints(type)) {
            r.floor_point_names.push_back("v" + std::to_string(v + 1) + "_" + p.name);
            r.floor_point_vehicle.push_back(v);
        }
    }
    r.floor_vertical_mps2.setZero(r.time_s.size(), r.floor_point_names.size());
    r.floor_lateral_mps2.setZero(r.time_s.size(), r.floor_point_names.size());
}

}  // namespace tb
