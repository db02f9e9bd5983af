// One realization of the bridge element (calcForce, then realizeAcceleration)
// allocates no heap memory: its scratch is sized once, in cache entries, and
// its modal vectors are views into the state. Simbody's own integrator
// allocates as it steps, so the element is called here directly. malloc is
// counted (Eigen allocates through it, operator new ends in it), so this
// executable replaces glibc's malloc family with counting wrappers.
#include "beam_references.h"
#include "coupling/train_on_bridge.h"
#include "track/profile_generator.h"
#include "test_paths.h"

#include <gtest/gtest.h>

#include <atomic>
#include <cerrno>
#include <cstddef>
#include <limits>
#include <vector>

extern "C" {
void* __libc_malloc(std::size_t);
void* __libc_calloc(std::size_t, std::size_t);
void* __libc_realloc(void*, std::size_t);
void* __libc_memalign(std::size_t, std::size_t);
void __libc_free(void*);
}

namespace {

std::atomic<long> g_allocations{0};
std::atomic<bool> g_counting{false};

void note() {
    if (g_counting.load(std::memory_order_relaxed)) g_allocations.fetch_add(1, std::memory_order_relaxed);
}

}  // namespace

extern "C" {
void* malloc(std::size_t n) {
    note();
    return __libc_malloc(n);
}
void* calloc(std::size_t count, std::size_t n) {
    note();
    return __libc_calloc(count, n);
}
void* realloc(void* p, std::size_t n) {
    note();
    return __libc_realloc(p, n);
}
void* memalign(std::size_t alignment, std::size_t n) {
    note();
    return __libc_memalign(alignment, n);
}
void* aligned_alloc(std::size_t alignment, std::size_t n) {
    note();
    return __libc_memalign(alignment, n);
}
int posix_memalign(void** out, std::size_t alignment, std::size_t n) {
    note();
    *out = __libc_memalign(alignment, n);
    return *out ? 0 : ENOMEM;
}
void free(void* p) { __libc_free(p); }
}

namespace tb {
namespace {

// Allocations made by f().
template <class F>
long countAllocations(F&& f) {
    const long before = g_allocations.load();
    g_counting = true;
    f();
    g_counting = false;
    return g_allocations.load() - before;
}

TEST(RealizationAllocation, CountingSeesEigenAndTheStandardLibrary) {
    volatile int n = 1000;  // keeps the compiler from eliding the allocations
    const long count = countAllocations([&] {
        std::vector<double> v(n);
        Eigen::VectorXd e(n);
        v[0] = e.size();
    });
    EXPECT_EQ(count, 2);
}

// Allocations of `times` realizations of the bridge element on a state
// realized to Stage::Acceleration (the forces' vectors made beforehand).
long countRealizationAllocations(const TrainOnBridge& system, const SimTK::State& s, int times) {
    SimTK::Vector_<SimTK::SpatialVec> body_forces(system.getSystem().getMatterSubsystem().getNumBodies(),
                                                  SimTK::SpatialVec(SimTK::Vec3(0), SimTK::Vec3(0)));
    SimTK::Vector_<SimTK::Vec3> particle_forces;
    SimTK::Vector mobility_forces(s.getNU(), 0.0);
    const ModalBridgeForce& bridge = system.getBridgeForce();
    return countAllocations([&] {
        for (int k = 0; k < times; ++k) {
            bridge.calcForce(s, body_forces, particle_forces, mobility_forces);
            bridge.realizeAcceleration(s);
        }
    });
}

// At several times along the crossing, on a state realized there; on smooth
// rails or on an irregularity profile; with the modes above a cut-off kept quasi-statically.
void expectNoAllocation(const Train& train, const ModalBridge& bridge, ContactLaw law, bool rough = false,
                        double quasi_static_above_hz = std::numeric_limits<double>::infinity()) {
    SCOPED_TRACE(train.name + ", " + getNameIn(kContactLawNames, law) + (rough ? ", rough" : "") + ", modes above " +
                 std::to_string(quasi_static_above_hz) + " Hz quasi-static");
    ContactSettings contact;
    contact.law = law;
    TrainPlacement p;
    p.speed_m_s = kSpeed;
    p.front_x0_m = -5;
    std::shared_ptr<const IrregularityProfile> profile;
    if (rough) {
        ProfileRequest request;
        request.min_wavelength_m = 2;
        request.max_wavelength_m = 20;
        request.start_x_m = -300;
        request.length_m = 500;
        profile = std::make_shared<const IrregularityProfile>(makeRandomProfile(request));
    }
    const TrainOnBridge system(train, bridge, p, contact, profile, quasi_static_above_hz);
    SimTK::State s = system.makeInitialState();
    for (double t : {0.1, 0.5, 1.3, 2.9}) {
        s.updTime() = t;
        system.getSystem().realize(s, SimTK::Stage::Acceleration);
        EXPECT_EQ(countRealizationAllocations(system, s, 3), 0) << "t = " << t << " s";
    }
}

TEST(RealizationAllocation, TheBridgeElementAllocatesNothing) {
    // Ten quarter cars 24 m apart on the 25 m beam: at these times some are
    // on it, some before it, some past it (both branches of every loop). The
    // ETR500Y mixes two vehicle types of different body counts.
    const ModalBridge beam = makeBeam(0.02);
    for (const ContactLaw law : {ContactLaw::Rigid, ContactLaw::Hertz})
        for (const bool rough : {false, true}) expectNoAllocation(readTestTrain("quarter_car_ten_train.toml"), beam, law, rough);
    expectNoAllocation(readTrain(test::getSourcePath("vehicles/etr500y.toml")), beam, ContactLaw::Rigid);
    // Modes 5-10 (119-478 Hz) quasi-static: their fixed-point passes too.
    for (const ContactLaw law : {ContactLaw::Rigid, ContactLaw::Hertz})
        expectNoAllocation(readTestTrain("quarter_car_ten_train.toml"), beam, law, false, 100);
}

}  // namespace
}  // namespace tb
