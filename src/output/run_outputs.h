// What a run writes: DIR/summary.json (peak values; field names are read by
// other tools, keep them) and the time histories as CSV, each column named
// with its unit: bridge.csv (sensor displacements, raw and low-passed
// accelerations, strains, stud forces), vehicles.csv (car-body
// accelerations at the centre of mass and the floor points), wheel_rail.csv
// (contact forces), records.csv (the raw accelerations under their sensor
// names, for `oma`), third_octave.csv (one-third-octave band RMS of the
// bridge's and the floors' accelerations); with an irregular track, irregularity.csv (the profile
// the wheels ran over, faded in).
#pragma once

#include "bridge/modal_bridge.h"
#include "output/output_settings.h"
#include "solvers/results.h"

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace tb {

struct Series {
    std::string column;  // header, with its unit
    Eigen::VectorXd values;
};

// The bridge's outputs over time, made from the modal histories once and
// both summarised and written from the same values.
struct BridgeHistories {
    struct Point {
        std::string name;
        Eigen::VectorXd displacement, acceleration, filtered;
    };
    std::vector<Point> points;
    std::vector<Series> strains, studs;  // named by their output
};
BridgeHistories calcBridgeHistories(const Results& r, const ModalBridge& b, const OutputSettings& o);

// What summary.json holds: peak values of the bridge outputs, the car bodies
// and the wheel loads, and the solver's cost.
nlohmann::json summariseRun(const Results& r, const BridgeHistories& h, const OutputSettings& o);

// The columns after time_s of bridge.csv, vehicles.csv and wheel_rail.csv,
// named as the files and the Python module name them.
std::vector<Series> listBridgeSeries(const BridgeHistories& h);
std::vector<Series> listVehicleSeries(const Results& r);  // empty without vehicles
std::vector<Series> listWheelSeries(const Results& r);

// Every file is written whole or not at all.
void writeRunOutputs(const Results& r, const ModalBridge& bridge, const OutputSettings& o,
                     const std::string& dir);
// The same from histories already made.
void writeRunOutputs(const Results& r, const BridgeHistories& h, const OutputSettings& o, const std::string& dir);

// PATH: band_centre_hz, then the one-third-octave band RMS
// (signal/third_octave.h) of each series, a row per band; nothing for
// records of fewer than two samples.
void writeThirdOctave(const std::string& path, double sample_rate_hz, const std::vector<Series>& series);

class IrregularityProfile;
// DIR/irregularity.csv: the profile's samples (track/irregularity_profile.h's format).
void writeIrregularity(const IrregularityProfile& profile, const std::string& dir);

}  // namespace tb
