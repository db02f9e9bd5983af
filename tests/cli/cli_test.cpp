// The command as a user meets it: output formats, exit codes, messages.
#include "command_runner.h"
#include "test_paths.h"

#include "common/units.h"

#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <complex>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <sstream>
#include <sys/wait.h>
#include <utility>
#include <vector>

namespace {

using tb::test::Result;
using tb::test::run;
using tb::test::getSourcePath;
using tb::test::getTestData;
using tb::test::getTestDir;
using tb::kmhToMs;
using tb::kPi;
using tb::msToKmh;

TEST(Cli, VehicleModesJson) {
    const Result r = run("vehicle-modes --json " +
                         getSourcePath("vehicles/etr500y_passenger_car.urdf"));
    ASSERT_EQ(r.exit_code, 0) << r.out;
    const nlohmann::json j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j["vehicle"], "etr500y_passenger_car");
    ASSERT_EQ(j["modes"].size(), 15u);
    double last = 0;
    for (const auto& m : j["modes"]) {
        EXPECT_GE(m["frequency_hz"].get<double>(), last);
        last = m["frequency_hz"].get<double>();
        EXPECT_TRUE(m["damping_ratio"].is_number());
        EXPECT_FALSE(m["description"].get<std::string>().empty());
    }
    EXPECT_NEAR(j["modes"][9]["frequency_hz"].get<double>(), 4.0656, 5e-5);
}

TEST(Cli, TrainInfoJson) {
    const Result r = run("train-info --json " + getSourcePath("vehicles/etr500y.toml"));
    ASSERT_EQ(r.exit_code, 0) << r.out;
    const nlohmann::json j = nlohmann::json::parse(r.out);
    ASSERT_EQ(j["axles"].size(), 40u);
    EXPECT_NEAR(j["axles"][0]["static_load_kN"].get<double>(), 176.4, 0.005 * 176.4);
    EXPECT_NEAR(j["axles"][4]["static_load_kN"].get<double>(), 112.9, 0.005 * 112.9);
    EXPECT_NEAR(j["total_axle_load_kN"].get<double>(), j["total_weight_kN"].get<double>(), 1e-6);
}

TEST(Cli, BadVehicleFileExitsTwoWithFileAndLine) {
    const std::string path = getTestData("bad_negative_mass.urdf");
    const Result r = run("vehicle-modes " + path);
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.out.find("error: " + path + ":"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("mass must be positive"), std::string::npos) << r.out;
}

TEST(Cli, EveryBadVehicleFileExitsTwoNamingItsLine) {
    for (const char* f : {"bad_missing_link.urdf", "bad_spring_unknown_link.urdf",
                          "bad_negative_mass.urdf", "bad_inertia_not_pd.urdf",
                          "bad_inertia_triangle.urdf", "bad_malformed_number.urdf",
                          "bad_malformed_mass.urdf", "bad_no_dofs.urdf", "bad_unknown_dof.urdf",
                          "bad_not_xml.urdf"}) {
        const std::string path = getTestData(f);
        const Result r = run("vehicle-modes " + path);
        EXPECT_EQ(r.exit_code, 2) << f;
        EXPECT_EQ(r.out.rfind("error: " + path + ":", 0), 0u) << r.out;  // file:line first
        EXPECT_EQ(r.out.find("internal error"), std::string::npos) << r.out;
    }
}

TEST(Cli, MissingFilesExitTwo) {
    EXPECT_EQ(run("vehicle-modes /nonexistent.urdf").exit_code, 2);
    EXPECT_EQ(run("train-info /nonexistent.toml").exit_code, 2);
    EXPECT_EQ(run("train-info " + getTestData("bad_consist_unknown_type.toml")).exit_code, 2);
}

TEST(Cli, UsageErrorsExitTwoAndHelpZero) {
    EXPECT_EQ(run("").exit_code, 2);
    EXPECT_EQ(run("no-such-command").exit_code, 2);
    EXPECT_EQ(run("vehicle-modes").exit_code, 2);
    for (const char* c : {"", "run ", "compare ", "sweep ", "vehicle-modes ", "train-info ", "bridge-modes ", "oma ",
                          "ambient "})
        EXPECT_EQ(run(std::string(c) + "--help").exit_code, 0) << c;
}

TEST(Cli, BridgeModesJsonHasTable1) {
    const Result r = run("bridge-modes --modes 30 --json " + getSourcePath("bridge/sesia/sesia.toml"));
    ASSERT_EQ(r.exit_code, 0) << r.out;
    const nlohmann::json j = nlohmann::json::parse(r.out);
    ASSERT_EQ(j["modes"].size(), 30u);
    EXPECT_EQ(j["sturm_count"], 30);
    EXPECT_LT(j["max_relative_residual"].get<double>(), 1e-8);
    for (const char* k : {"first_vertical_bending", "first_torsion", "second_vertical_bending"}) {
        ASSERT_TRUE(j["paper_table1"].contains(k)) << k;
        EXPECT_GT(j["paper_table1"][k]["symmetric_hz"].get<double>(), 0) << k;
        EXPECT_GT(j["paper_table1"][k]["antisymmetric_hz"].get<double>(), 0) << k;
    }
    EXPECT_TRUE(j["paper_table1"]["second_torsion"].is_null());  // not within 30 modes
}

TEST(Cli, BridgeModesJsonOfTheStudysSpanModelHasTable4) {
    // One span has no Table 1 patterns: Table 4's four families instead,
    // under the keys other tools read, each within the acceptance's 2%.
    const Result r = run("bridge-modes --modes 16 --json " + getSourcePath("bridge/sesia/span2.toml"));
    ASSERT_EQ(r.exit_code, 0) << r.out;
    const nlohmann::json j = nlohmann::json::parse(r.out);
    EXPECT_FALSE(j.contains("paper_table1"));
    const nlohmann::json& t = j["paper_table4"];
    for (const auto& [key, hz] : {std::pair{"first_vertical_bending_hz", 4.15}, std::pair{"first_torsion_hz", 9.01},
                                  std::pair{"second_vertical_bending_hz", 10.27}, std::pair{"second_torsion_hz", 14.56}})
        EXPECT_NEAR(t[key].get<double>() / hz, 1, 0.02) << key;
    EXPECT_EQ(j["modes"][0]["description"], "lateral bending 1, span 2");  // the far end slides laterally
}

TEST(Cli, BridgeModesExportsMatrixMarket) {
    const std::string dir = getTestDir() + "/tb_matrices";
    const Result r = run("bridge-modes --modes 2 --export-matrices " + dir + " " +
                         getTestData("bridge/beam.toml"));
    ASSERT_EQ(r.exit_code, 0) << r.out;
    for (const char* name : {"/K.mtx", "/M.mtx"}) {
        std::ifstream in(dir + name);
        std::string header;
        std::getline(in, header);
        std::istringstream words(header);
        const std::vector<std::string> w{std::istream_iterator<std::string>(words), {}};
        EXPECT_EQ(w, (std::vector<std::string>{"%%MatrixMarket", "matrix", "coordinate", "real",
                                               "symmetric"}))
            << name;
        int rows, cols, entries;
        in >> rows >> cols >> entries;
        EXPECT_EQ(rows, 32);
        EXPECT_EQ(cols, 32);
    }
}

TEST(Cli, BridgeModesWritesAModalTableThatReadsBack) {
    const std::string csv = getTestDir() + "/tb_modes.csv";
    Result r = run("bridge-modes " + getSourcePath("bridge/verification/simply_supported_beam.toml") +
                   " -o " + csv);
    ASSERT_EQ(r.exit_code, 0) << r.out;
    r = run("bridge-modes --json " + csv);
    ASSERT_EQ(r.exit_code, 0) << r.out;
    const nlohmann::json j = nlohmann::json::parse(r.out);
    ASSERT_EQ(j["modes"].size(), 10u);
    EXPECT_NEAR(j["modes"][0]["frequency_hz"].get<double>(),
                kPi / (2 * 25.0 * 25.0) * std::sqrt(2.87e9 / 2303), 1e-12);
}

TEST(Cli, BridgeModesListsAModalFile) {
    // The modal file solvers read, listed and converted like a modal table.
    const std::string json = getTestDir() + "/tb_modes.json", csv = getTestDir() + "/tb_modes.csv";
    Result r = run("bridge-modes " + getSourcePath("bridge/verification/simply_supported_beam.toml") +
                   " -o " + json);
    ASSERT_EQ(r.exit_code, 0) << r.out;
    r = run("bridge-modes --json " + json + " -o " + csv);
    ASSERT_EQ(r.exit_code, 0) << r.out;
    const nlohmann::json j = nlohmann::json::parse(r.out);
    ASSERT_EQ(j["modes"].size(), 10u);
    EXPECT_NEAR(j["modes"][0]["frequency_hz"].get<double>(),
                kPi / (2 * 25.0 * 25.0) * std::sqrt(2.87e9 / 2303), 1e-12);
    EXPECT_EQ(run("bridge-modes " + csv).exit_code, 0);
}

TEST(Cli, BadBridgeModelsExitTwo) {
    for (const char* f : {"bad_unknown_element.toml", "bad_node_out_of_range.toml",
                          "bad_negative_mass.toml", "bad_no_supports.toml"}) {
        const Result r = run("bridge-modes --modes 3 " + getTestData(std::string("bridge/") + f));
        EXPECT_EQ(r.exit_code, 2) << f << ": " << r.out;
        EXPECT_NE(r.out.find("error: "), std::string::npos) << r.out;
    }
    const Result r = run("bridge-modes --modes 33 " + getTestData("bridge/beam.toml"));
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.out.find("asked for 33 modes, but the model has 32"), std::string::npos) << r.out;
}

TEST(Cli, OmaWritesModesJson) {
    // Records made here from known modes: the free decay of 3 Hz and 7 Hz,
    // both 2% damped, 20 s at 100 Hz on three channels. (tests/testdata/oma/
    // records.csv, undamped 3 Hz and 7 Hz harmonics in noise, gives no stable
    // pole: its damping ratios scatter about zero.)
    const std::string dir = getTestDir() + "/tb_oma";
    const std::string csv = getTestDir() + "/tb_oma_records.csv";
    const double f_hz[2] = {3, 7}, zeta = 0.02;
    const double shape[3][2] = {{1.0, 0.6}, {0.7, -0.8}, {0.4, 1.0}};  // A, B, C
    {
        std::ofstream out(csv);
        out.precision(10);
        out << "time_s,A,B,C\n";
        for (int k = 0; k < 2000; ++k) {
            const double t = 0.01 * k;
            double y[2];
            for (int j = 0; j < 2; ++j) {
                const double w = tb::kTwoPi * f_hz[j];
                y[j] = std::exp(-zeta * w * t) * std::cos(w * std::sqrt(1 - zeta * zeta) * t);
            }
            out << t;
            for (const auto& c : shape) out << "," << c[0] * y[0] + c[1] * y[1];
            out << "\n";
        }
    }
    const Result r = run("oma " + csv + " --refs A,C --orders 2:12 -o " + dir);
    ASSERT_EQ(r.exit_code, 0) << r.out;
    std::ifstream in(dir + "/modes.json");
    const nlohmann::json j = nlohmann::json::parse(in);
    ASSERT_TRUE(j["modes"].is_array());
    ASSERT_EQ(j["modes"].size(), 2u) << r.out;
    // About 3x the measured errors: frequencies -1.1e-4 and -2.2e-5; damping
    // ratios -10.7% and -4.5% (on a free decay the covariances, each averaged
    // over its N - k products, grow with the lag k: damping reads low); MPC
    // and MAC 1 to 3e-15, roundoff.
    const double frequency_tol[2] = {3.5e-4, 7e-5}, damping_tol[2] = {0.32, 0.14};
    for (size_t m = 0; m < 2; ++m) {
        const nlohmann::json& mode = j["modes"][m];
        for (const char* k : {"frequency_hz", "damping_ratio", "mpc"}) ASSERT_TRUE(mode[k].is_number()) << k;
        EXPECT_EQ(mode["shape"]["B"].size(), 2u);  // [re, im]
        std::complex<double> dot = 0;
        double ours = 0, made = 0;
        for (int c = 0; c < 3; ++c) {
            const nlohmann::json& v = mode["shape"][std::string(1, char('A' + c))];
            const std::complex<double> phi(v[0].get<double>(), v[1].get<double>());
            dot += std::conj(phi) * shape[c][m];
            ours += std::norm(phi);
            made += shape[c][m] * shape[c][m];
        }
        EXPECT_NEAR(mode["frequency_hz"].get<double>() / f_hz[m], 1, frequency_tol[m]) << m;
        EXPECT_NEAR(mode["damping_ratio"].get<double>() / zeta, 1, damping_tol[m]) << m;
        EXPECT_GT(mode["mpc"].get<double>(), 1 - 1e-12) << m;
        EXPECT_GT(std::norm(dot) / (ours * made), 1 - 1e-12) << m;  // MAC with the shape made
    }
    EXPECT_TRUE(std::ifstream(dir + "/stabilisation.json").good());
}

TEST(Cli, BadRecordsExitTwoNamingTheLine) {
    struct Case {
        const char* file;
        const char* expected;
    };
    for (const Case& c : {Case{"bad_ragged.csv", ":11: ragged row"},
                          Case{"bad_not_a_number.csv", ":21: column 3 ('B'): 'abc' is not a number"},
                          Case{"bad_nan.csv", ":31: column 2 ('A'): NaN"},
                          Case{"bad_short.csv", "too few samples"},
                          Case{"bad_channel_twice.csv", ":1: channel 3 'A': every channel needs a name of its own"},
                          Case{"bad_time_constant.csv", "time_s must increase"}}) {
        const Result r = run("oma " + getTestData(std::string("oma/") + c.file) + " --refs A -o " +
                             getTestDir() + "/tb_bad");
        EXPECT_EQ(r.exit_code, 2) << c.file;
        EXPECT_NE(r.out.find(c.expected), std::string::npos) << r.out;
    }
    const Result r = run("oma " + getTestData("oma/records.csv") + " --refs Q -o " +
                         getTestDir() + "/tb_bad");
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.out.find("no channel named 'Q'"), std::string::npos) << r.out;
}

// Writes records of sines at 100 Hz: `columns` names the channels, each a
// sine of amplitude amplitudes[i] at frequencies[i]; with a time_s column when `with_time`.
void writeSineRecords(const std::string& path, const std::vector<std::string>& columns,
                      const std::vector<double>& amplitudes, const std::vector<double>& frequencies,
                      double duration_s, bool with_time) {
    std::ofstream out(path);
    out.precision(10);
    if (with_time) out << "time_s,";
    for (size_t c = 0; c < columns.size(); ++c) out << (c ? "," : "") << columns[c];
    out << "\n";
    for (int k = 0; k < static_cast<int>(duration_s * 100); ++k) {
        if (with_time) out << 0.01 * k << ",";
        for (size_t c = 0; c < columns.size(); ++c)
            out << (c ? "," : "") << amplitudes[c] * std::sin(tb::kTwoPi * frequencies[c] * 0.01 * k);
        out << "\n";
    }
}

TEST(Cli, ComfortWritesIndicesAndSpectra) {
    const std::string csv = getTestDir() + "/tb_comfort.csv", dir = getTestDir() + "/tb_comfort";
    writeSineRecords(csv, {"v3_floor_centre_vertical_mps2", "v3_floor_centre_lateral_mps2", "speed_kmh"},
                     {0.5, 0.2, 1}, {4, 1, 0.1}, 20, true);
    const Result r = run("comfort " + csv + " -o " + dir);
    ASSERT_EQ(r.exit_code, 0) << r.out;
    std::ifstream in(dir + "/comfort.json");
    const nlohmann::json j = nlohmann::json::parse(in);
    EXPECT_DOUBLE_EQ(j["fs_hz"].get<double>(), 100);
    ASSERT_EQ(j["channels"].size(), 2u);  // speed_kmh is not an acceleration
    const nlohmann::json& v = j["channels"]["v3_floor_centre_vertical_mps2"];
    EXPECT_EQ(v["axis"], "vertical");
    EXPECT_EQ(v["weighting"], "Wb");
    EXPECT_NEAR(v["max_abs_mps2"].get<double>(), 0.5, 2e-3);  // the samples miss the crest
    EXPECT_NEAR(v["rms_mps2"].get<double>(), 0.5 / std::sqrt(2.0), 1e-6);
    // Wb at 4 Hz is 0.822; the RMS includes the first second's transient.
    EXPECT_NEAR(v["weighted_rms_mps2"].get<double>(), 0.5 / std::sqrt(2.0) * 0.822, 0.02);
    EXPECT_NEAR(v["cc_max"].get<double>(), 4 * 0.5 / std::sqrt(2.0) * 0.822, 0.1);
    EXPECT_GT(v["sperling_wz"].get<double>(), 2);
    EXPECT_EQ(v["en1990_comfort_level"], "very good");
    const nlohmann::json& l = j["channels"]["v3_floor_centre_lateral_mps2"];
    EXPECT_EQ(l["axis"], "lateral");
    EXPECT_EQ(l["weighting"], "Wd");
    EXPECT_FALSE(l.contains("en1990_comfort_level"));
    // 20 s is no 5 min zone: no N_MV, and why.
    const nlohmann::json& p = j["points"]["v3_floor_centre"];
    EXPECT_TRUE(p["n_mv"].is_null());
    EXPECT_NE(p["n_mv_reason"].get<std::string>().find("N_MV needs 300 s"), std::string::npos);
    EXPECT_EQ(p["missing_axes"], nlohmann::json::array({"longitudinal"}));
    std::ifstream bands(dir + "/third_octave.csv");
    std::string header, row;
    std::getline(bands, header);
    EXPECT_EQ(header, "band_centre_hz,v3_floor_centre_vertical_mps2,v3_floor_centre_lateral_mps2");
    // The ISO 2631-4 variant on request.
    const Result iso = run("comfort " + csv + " --vertical-weighting Wb_iso2631 -o " + dir + "_iso");
    ASSERT_EQ(iso.exit_code, 0) << iso.out;
    std::ifstream in_iso(dir + "_iso/comfort.json");
    EXPECT_EQ(nlohmann::json::parse(in_iso)["channels"]["v3_floor_centre_vertical_mps2"]["weighting"], "Wb_iso2631");
}

TEST(Cli, ComfortRefusesRecordsItCannotReadNamingTheFile) {
    const std::string dir = getTestDir();
    const std::string no_time = dir + "/no_time.csv", no_channel = dir + "/no_channel.csv",
                      uneven = dir + "/uneven.csv";
    writeSineRecords(no_time, {"a_vertical_mps2"}, {0.1}, {2}, 2, false);
    writeSineRecords(no_channel, {"A", "B"}, {0.1, 0.1}, {2, 3}, 2, true);
    {
        std::ofstream out(uneven);
        out << "time_s,a_vertical_mps2\n0,0\n0.01,1\n0.03,0\n";
    }
    struct Case {
        std::string args, expected;
    };
    for (const Case& c : {Case{no_time, no_time + ": give --fs HZ"},
                          Case{no_time + " --fs 100", ""},
                          Case{no_channel, no_channel + ": no acceleration channel"},
                          Case{no_channel + " --fs 50", "disagrees with time_s"},
                          Case{uneven, uneven + ": time_s is not uniformly sampled"},
                          Case{no_time + " --vertical-weighting Wd --fs 100", "Wd"}}) {
        const Result r = run("comfort " + c.args + " -o " + dir + "/out");
        if (c.expected.empty()) {
            EXPECT_EQ(r.exit_code, 0) << r.out;
            continue;
        }
        EXPECT_EQ(r.exit_code, 2) << c.args << "\n" << r.out;
        EXPECT_NE(r.out.find(c.expected), std::string::npos) << r.out;
    }
}

TEST(Cli, AmbientRecordsFeedOma) {
    const std::string csv = getTestDir() + "/tb_ambient.csv";
    Result r = run("ambient " + getSourcePath("bridge/verification/seven_spans.toml") +
                   " --duration 120 --fs 50 --channels span1_midspan,span2_midspan -o " + csv);
    ASSERT_EQ(r.exit_code, 0) << r.out;
    const std::string dir = getTestDir() + "/tb_oma2";
    r = run("oma " + csv + " --refs span1_midspan --orders 2:20 -o " + dir + " --model " +
            getSourcePath("bridge/verification/seven_spans.toml"));
    ASSERT_EQ(r.exit_code, 0) << r.out;
    std::ifstream in(dir + "/modes.json");
    const nlohmann::json j = nlohmann::json::parse(in);
    ASSERT_FALSE(j["modes"].empty());
    // The first bending of the spans (3.62 Hz) is found and matched to the model.
    const auto& first = j["modes"][0];
    EXPECT_NEAR(first["frequency_hz"].get<double>() / 3.62, 1, 0.01);
    EXPECT_NEAR(first["model"]["frequency_hz"].get<double>(), 3.62, 0.01);
    EXPECT_GT(first["model"]["mac"].get<double>(), 0.95);
    EXPECT_EQ(run("ambient " + getSourcePath("bridge/verification/seven_spans.toml") +
                  " --duration 10 --fs 50 --channels nowhere -o " + csv).exit_code, 2);
}

TEST(Cli, RunWritesSummaryAndHistories) {
    const std::string dir = getTestDir() + "/tb_run";
    const Result r = run("run " + getTestData("coupling/quarter_car_scenario.toml") + " -o " + dir);
    ASSERT_EQ(r.exit_code, 0) << r.out;
    std::ifstream in(dir + "/summary.json");
    const nlohmann::json j = nlohmann::json::parse(in);
    EXPECT_EQ(j["solver"], "monolithic");
    EXPECT_DOUBLE_EQ(j["speed_kmh"].get<double>(), 100);
    EXPECT_EQ(j["modes"], 10);
    // 25 m + 2 m of approach at 100 km/h, then 0.5 s of free vibration.
    EXPECT_NEAR(j["simulated_time_s"].get<double>(), 27 / kmhToMs(100) + 0.5, 1e-3);
    const auto& p = j["points"]["midspan"];
    for (const char* k : {"max_abs_displacement_m", "max_abs_acceleration_mps2",
                          "max_abs_acceleration_filtered_mps2"})
        EXPECT_GT(p[k].get<double>(), 0) << k;
    // Static P L^3 / 48 EI = 2.21 mm, amplified a little at 100 km/h.
    EXPECT_NEAR(p["max_abs_displacement_m"].get<double>(), 2.4e-3, 0.1e-3);
    EXPECT_LE(p["max_abs_acceleration_filtered_mps2"].get<double>(),
              p["max_abs_acceleration_mps2"].get<double>());
    const auto& v = j["vehicles"][0];
    EXPECT_EQ(v["index"], 1);
    EXPECT_EQ(v["type"], "car");
    EXPECT_GT(v["max_abs_carbody_vertical_acceleration_mps2"].get<double>(), 0);
    EXPECT_TRUE(v["max_abs_carbody_lateral_acceleration_mps2"].is_number());
    EXPECT_GT(v["min_wheel_load_ratio"].get<double>(), 0.5);
    EXPECT_LT(v["min_wheel_load_ratio"].get<double>(), 1);
    for (const auto& [file, header] :
         {std::pair{"bridge.csv", "time_s,midspan_displacement_m,midspan_acceleration_mps2,"
                                  "midspan_acceleration_filtered_mps2"},
          // The quarter car's floor: its body's centre (no bogies).
          std::pair{"vehicles.csv", "time_s,v1_carbody_vertical_acceleration_mps2,"
                                    "v1_carbody_lateral_acceleration_mps2,v1_floor_centre_vertical_acceleration_mps2,"
                                    "v1_floor_centre_lateral_acceleration_mps2"},
          std::pair{"third_octave.csv", "band_centre_hz,midspan_acceleration_mps2,"
                                        "v1_floor_centre_vertical_acceleration_mps2,v1_floor_centre_lateral_acceleration_mps2"},
          std::pair{"wheel_rail.csv", "time_s,v1_ws1_left_normal_N,v1_ws1_left_lateral_N,"
                                      "v1_ws1_right_normal_N,v1_ws1_right_lateral_N"}}) {
        std::ifstream csv(dir + "/" + file);
        std::string first;
        std::getline(csv, first);
        EXPECT_EQ(first, header) << file;
    }
}

// A scenario written to a temporary file: the quarter-car one with `from`
// replaced by `to` (or `to` put first), its paths made absolute.
std::string writeScenario(const std::string& name, const std::string& from, const std::string& to) {
    std::ifstream in(getTestData("coupling/quarter_car_scenario.toml"));
    std::string text((std::istreambuf_iterator<char>(in)), {});
    const std::string data = getTestData("coupling/");
    for (const char* f : {"quarter_car_train.toml", "yang_yau_beam.toml"}) {
        const std::string quoted = std::string("\"") + f + "\"";
        text.replace(text.find(quoted), quoted.size(), "\"" + data + f + "\"");
    }
    if (from.empty()) text = to + "\n" + text;
    else text.replace(text.find(from), from.size(), to);
    const std::string path = getTestDir() + "/tb_" + name + ".toml";
    std::ofstream(path) << text;
    return path;
}

TEST(Cli, BadScenariosExitTwoNamingTheKey) {
    struct Case {
        const char* name;
        std::string from, to, expected;
    };
    const std::vector<Case> cases = {
        {"unknown_key", "", "speed_mph = 60", ".toml:1: unknown key 'speed_mph' in the scenario"},
        {"missing_train", "quarter_car_train.toml", "no_such_train.toml", "no_such_train.toml"},
        {"zero_speed", "speed_kmh = 100", "speed_kmh = 0", ":4: the scenario.speed_kmh must be positive"},
        {"negative_speed", "speed_kmh = 100", "speed_kmh = -50", "speed_kmh must be positive"},
        {"too_many_modes", "modes = 10", "modes = 11", ":5: modes = 11, but the bridge"},
        {"bad_integrator", "\"rk-merson\"", "\"euler\"", ":14: [solver] integrator: expected"},
        {"integrator_not_a_name", "\"rk-merson\"", "3", ":14: [solver] integrator: expected rk-merson, rk3, rk-feldberg or verlet"},
        {"law_not_a_name", "law = \"hertz\"", "law = 1", ":11: [contact] law: expected \"hertz\", \"linear\" or \"rigid\""},
        {"huge_step", "max_step_s = 1e-3", "max_step_s = 0.5", ":16: [solver] max_step_s: a step above 0.1 s"},
        {"bad_accuracy", "accuracy = 1e-6", "accuracy = 2", ":15: [solver] accuracy: expected a relative error from 1e-12 up to 1"},
        {"unknown_point", "[\"midspan\"]", "[\"quarter\"]", ":20: [output] points: the bridge"},
        {"strain_of_a_displacement", "strains = []", "strains = [\"midspan\"]",
         ":21: [output] strains: 'midspan' of"},
        {"point_twice", "[\"midspan\"]", "[\"midspan\", \"midspan\"]", ":20: [output] points: 'midspan' given twice"},
        {"lowpass_above_nyquist", "strains = []", "strains = []\nlowpass_hz = 600", "half of [output] rate_hz"},
        {"unknown_solver_key", "[solver]", "[solver]\nintegrater = 1", "unknown key 'integrater' in [solver]"},
        {"damping_list_too_short", "", "damping_ratio = [0.02, 0.03]", ":1: damping_ratio: 2 ratios for modes = 10"},
        {"no_such_track", "track = 1", "track = 2", ":6: track = 2: the bridge"},
        {"damping_above_one", "", "damping_ratio = 1.5", ":1: damping_ratio: every ratio must be >= 0 and below 1"},
        {"unknown_solver", "[solver]", "[solver]\nname = \"newmark\"",
         ":14: solver: expected \"monolithic\", \"staggered\" or \"moving-load\", not \"newmark\""},
        {"staggered_step_not_dividing", "studs = []", "studs = []\n[staggered]\nstep_s = 3e-4",
         ":24: [staggered] step_s: a step of 0.0003 s does not divide the output interval of 0.001 s"},
        {"staggered_tolerance", "studs = []", "studs = []\n[staggered]\ntolerance = 1",
         "[staggered] tolerance must be below 1"},
        {"staggered_iterations", "studs = []", "studs = []\n[staggered]\nmax_iterations = 0",
         "[staggered] max_iterations: expected an integer from 1 to 10000"},
        {"staggered_unknown_key", "studs = []", "studs = []\n[staggered]\nbeta = 0.3",
         "unknown key 'beta' in [staggered]"},
        {"moving_load_step", "studs = []", "studs = []\n[moving_load]\nstep_s = 0.5",
         "[moving_load] step_s: a step above 0.1 s"},
        {"spectrum_point", "strains = []", "strains = []\nspectrum_point = \"quarter\"",
         "[output] spectrum_point: 'quarter' is not one of [output] points"},
        {"unknown_contact_law", "law = \"hertz\"", "law = \"glued\"",
         "[contact] law: expected \"hertz\", \"linear\" or \"rigid\""},
        {"rigid_with_a_spring", "law = \"hertz\"", "law = \"rigid\"\nlateral_stiffness_N_m = 1e8",
         "[contact] lateral_stiffness_N_m is for the contact springs; law = \"rigid\" has none"}};
    for (const Case& c : cases) {
        const std::string dir = getTestDir() + "/tb_bad_" + c.name;
        const Result r = run("run " + writeScenario(c.name, c.from, c.to) + " -o " + dir);
        EXPECT_EQ(r.exit_code, 2) << c.name << ": " << r.out;
        EXPECT_NE(r.out.find(c.expected), std::string::npos) << c.name << ": " << r.out;
        EXPECT_FALSE(std::ifstream(dir + "/summary.json").good()) << c.name;
    }
    // compare reads the same scenario, and fails the same way before running anything.
    const std::string dir = getTestDir() + "/tb_bad_compare";
    const Result r = run("compare " + writeScenario("bad_compare", "speed_kmh = 100", "speed_kmh = 0") + " -o " + dir);
    EXPECT_EQ(r.exit_code, 2) << r.out;
    EXPECT_FALSE(std::ifstream(dir + "/compare.json").good());
    EXPECT_EQ(run("run --solver newmark " + getTestData("coupling/quarter_car_scenario.toml")).exit_code, 2);
}

TEST(Cli, NonFiniteSpeedAndATrackTheBridgeLacksExitTwo) {
    // TOML's nan and inf literals are numbers; a speed must be a finite one.
    for (const char* v : {"nan", "inf", "-inf"}) {
        const std::string dir = getTestDir() + "/tb_speed_" + v;
        const Result r = run("run " + writeScenario(std::string("speed_") + v, "speed_kmh = 100",
                                                    std::string("speed_kmh = ") + v) + " -o " + dir);
        EXPECT_EQ(r.exit_code, 2) << v << ": " << r.out;
        EXPECT_NE(r.out.find(":4: the scenario.speed_kmh: expected a finite number"), std::string::npos) << r.out;
        EXPECT_FALSE(std::ifstream(dir + "/summary.json").good()) << v;
    }
    // The Sesia viaduct has tracks 1 and 2 (its modes from the tests' shared cache).
    const std::string path = getTestDir() + "/tb_track3.toml";
    std::ofstream(path) << "train = \"" << getTestData("coupling/locomotive_train.toml") << "\"\n"
                        << "bridge = \"" << getSourcePath("bridge/sesia/sesia.toml") << "\"\n"
                        << "cache_dir = \"" << tb::test::getModalCacheDir() << "\"\n"
                        << "speed_kmh = 288\nmodes = 20\ntrack = 3\n";
    const std::string dir = getTestDir() + "/tb_track3";
    const Result r = run("run " + path + " -o " + dir);
    EXPECT_EQ(r.exit_code, 2) << r.out;
    EXPECT_NE(r.out.find(path + ":6: track = 3: the bridge"), std::string::npos) << r.out;
    EXPECT_FALSE(std::ifstream(dir + "/summary.json").good());
}

TEST(Cli, RunTakesEachSolver) {
    for (const char* solver : {"staggered", "moving-load"}) {
        const std::string dir = getTestDir() + "/tb_run_" + solver;
        const Result r = run(std::string("run --solver ") + solver + " " +
                             getTestData("coupling/quarter_car_scenario.toml") + " -o " + dir);
        ASSERT_EQ(r.exit_code, 0) << r.out;
        std::ifstream in(dir + "/summary.json");
        const nlohmann::json j = nlohmann::json::parse(in);
        EXPECT_EQ(j["solver"], solver);
        // Static P L^3 / 48 EI = 2.21 mm, amplified a little at 100 km/h (as the monolithic run).
        EXPECT_NEAR(j["points"]["midspan"]["max_abs_displacement_m"].get<double>(), 2.4e-3, 0.1e-3) << solver;
        if (std::string(solver) == "staggered") {
            EXPECT_EQ(j["iterations"]["unconverged_steps"], 0);
            EXPECT_GE(j["iterations"]["mean_per_step"].get<double>(), 1);
            EXPECT_EQ(j["vehicles"].size(), 1u);
        } else {  // constant loads: no vehicles
            EXPECT_TRUE(j["vehicles"].empty());
            EXPECT_FALSE(std::ifstream(dir + "/vehicles.csv").good());
        }
    }
    // The name in the scenario as a plain key, in place of the [solver] table.
    const std::string path = writeScenario(
        "named", "[solver]\nintegrator = \"rk-merson\"\naccuracy = 1e-6\nmax_step_s = 1e-3\n", "");
    std::ifstream in(path);
    const std::string text((std::istreambuf_iterator<char>(in)), {});
    std::ofstream(path) << "solver = \"staggered\"\n" << text;
    const std::string dir = getTestDir() + "/tb_run_named";
    ASSERT_EQ(run("run " + path + " -o " + dir).exit_code, 0);
    std::ifstream summary(dir + "/summary.json");
    EXPECT_EQ(nlohmann::json::parse(summary)["solver"], "staggered");
}

TEST(Cli, SweepFindsTheResonanceOfEquallySpacedCars) {
    // Ten cars 24 m apart on Yang & Yau's undamped beam: resonant at l0 f1 = 413 km/h.
    const std::string scenario = writeScenario("sweep", "quarter_car_train.toml", "quarter_car_ten_train.toml");
    const std::string dir = getTestDir() + "/tb_sweep";
    const Result r = run("sweep " + scenario + " --solver moving-load --from-kmh 370 --to-kmh 455 --step-kmh 5 -o " + dir);
    ASSERT_EQ(r.exit_code, 0) << r.out;
    std::ifstream in(dir + "/sweep.json");
    const nlohmann::json j = nlohmann::json::parse(in);
    EXPECT_EQ(j["solver"], "moving-load");
    ASSERT_EQ(j["speeds_kmh"].size(), 18u);
    EXPECT_EQ(j["points"]["midspan"]["max_abs_displacement_m"].size(), 18u);
    EXPECT_NEAR(j["regular_spacing_m"].get<double>(), 24, 1e-9);
    const double v_critical = msToKmh(24 * 4.7779);
    EXPECT_NEAR(j["resonance"]["speed_kmh"].get<double>(), v_critical, 5.0);
    EXPECT_FALSE(j["resonance"]["at_range_end"].get<bool>());
    ASSERT_FALSE(j["critical_speeds"].empty());
    EXPECT_EQ(j["critical_speeds"][0]["mode"], 1);
    EXPECT_NEAR(j["critical_speeds"][0]["speed_kmh"].get<double>(), v_critical, 0.5);
    std::ifstream csv(dir + "/sweep.csv");
    std::string header;
    std::getline(csv, header);
    EXPECT_EQ(header.rfind("speed_kmh,midspan_max_abs_acceleration_filtered_mps2,", 0), 0u) << header;
    EXPECT_EQ(run("sweep " + scenario + " --from-kmh 300 --to-kmh 200 -o " + dir + "_bad").exit_code, 2);
    EXPECT_EQ(run("sweep " + scenario + " --step-kmh 0 -o " + dir + "_bad").exit_code, 2);
    EXPECT_FALSE(std::ifstream(dir + "_bad/sweep.json").good());
}

TEST(Cli, CompareWritesTheThreeSolversAndTheirDifferences) {
    const std::string dir = getTestDir() + "/tb_compare";
    const Result r = run("compare " + getTestData("coupling/quarter_car_scenario.toml") + " -o " + dir);
    ASSERT_EQ(r.exit_code, 0) << r.out;
    std::ifstream in(dir + "/compare.json");
    const nlohmann::json j = nlohmann::json::parse(in);
    for (const char* solver : {"monolithic", "staggered", "moving-load"}) {
        EXPECT_EQ(j["solvers"][solver]["solver"], solver);
        EXPECT_GT(j["solvers"][solver]["wall_time_s"].get<double>(), 0) << solver;
        EXPECT_TRUE(std::ifstream(dir + "/" + solver + "/summary.json").good()) << solver;
    }
    // Two formulations of the same physics on Yang & Yau's beam: within 1%;
    // the moving load leaves out the vehicle's inertia, a few per cent.
    const auto& d = j["differences"]["staggered_vs_monolithic"];
    EXPECT_EQ(d["relative_to"], "monolithic");
    EXPECT_LT(std::abs(d["points"]["midspan"]["max_abs_displacement_m"].get<double>()), 0.01);
    EXPECT_LT(std::abs(d["vehicles"]["max_abs_carbody_vertical_acceleration_mps2"].get<double>()), 0.01);
    EXPECT_LT(std::abs(j["differences"]["moving-load_vs_monolithic"]["points"]["midspan"]["max_abs_displacement_m"].get<double>()), 0.1);
    EXPECT_TRUE(j["differences"]["moving-load_vs_monolithic"]["vehicles"].empty());
    const auto& sd = j["spectral_difference"];
    EXPECT_EQ(sd["point"], "midspan");
    // What the moving load leaves out shows at the beam's first frequency
    // (4.78 Hz), to the resolution of a 1.47 s record (0.68 Hz).
    for (const char* pair : {"moving-load_vs_monolithic", "moving-load_vs_staggered"})
        EXPECT_NEAR(sd[pair]["peak_frequency_hz"].get<double>(), 4.778, 0.7) << pair;
    // The interaction shows where the moving load differs: more than between the two interaction solvers.
    EXPECT_GT(sd["moving-load_vs_monolithic"]["rms_ratio"].get<double>(),
              sd["staggered_vs_monolithic"]["rms_ratio"].get<double>());
    std::ifstream csv(dir + "/spectrum_midspan.csv");
    std::string header;
    std::getline(csv, header);
    EXPECT_EQ(header, "frequency_hz,monolithic_amplitude_mps2,staggered_amplitude_mps2,"
                      "moving-load_amplitude_mps2,staggered_minus_monolithic_amplitude_mps2,"
                      "moving-load_minus_monolithic_amplitude_mps2,moving-load_minus_staggered_amplitude_mps2");
}

TEST(Cli, FreeVibrationOfARunFeedsOma) {
    // After the sprung mass has left the beam (27 m at 100 km/h: 0.97 s), the
    // beam rings at its first frequency, (pi/L)^2 sqrt(EI/mu) / 2pi = 4.778 Hz.
    const std::string dir = getTestDir() + "/tb_free";
    const std::string scenario = writeScenario(
        "free", "free_vibration_s = 0.5", "free_vibration_s = 4\ndamping_ratio = 0.025");
    Result r = run("run " + scenario + " -o " + dir);
    ASSERT_EQ(r.exit_code, 0) << r.out;
    r = run("oma " + dir + "/records.csv --refs midspan --from 1.0 --decimate 10 --orders 2:20 -o " +
            dir + "/oma");
    ASSERT_EQ(r.exit_code, 0) << r.out;
    std::ifstream in(dir + "/oma/modes.json");
    const nlohmann::json j = nlohmann::json::parse(in);
    ASSERT_FALSE(j["modes"].empty()) << r.out;
    EXPECT_NEAR(j["modes"][0]["frequency_hz"].get<double>() / 4.7779, 1, 0.005);
    // A free decay is not the stationary response covariance SSI assumes:
    // its damping comes out low (2.0% of 2.5%), so only its range is checked.
    EXPECT_GT(j["modes"][0]["damping_ratio"].get<double>(), 0.015);
    EXPECT_LT(j["modes"][0]["damping_ratio"].get<double>(), 0.035);
    EXPECT_EQ(run("oma " + dir + "/records.csv --refs midspan --from 100 -o " + dir + "/oma").exit_code, 2);
}

TEST(Cli, ADivergingRunSaysWhenAndWritesNothing) {
    // A fixed 20 ms step is far beyond the stability of the 5 kg wheelset on
    // its Hertz spring (about 3 kHz).
    const std::string dir = getTestDir() + "/tb_diverge";
    const Result r = run("run " + writeScenario("diverge", "accuracy = 1e-6", "fixed_step_s = 0.02") +
                         " -o " + dir);
    EXPECT_EQ(r.exit_code, 3) << r.out;
    EXPECT_NE(r.out.find("diverged at t = "), std::string::npos) << r.out;
    EXPECT_FALSE(std::ifstream(dir + "/summary.json").good());
    EXPECT_FALSE(std::ifstream(dir + "/bridge.csv").good());
}

// The quarter-car scenario on an irregular track: `keys` in its [irregularity] table (line 23).
std::string writeRoughScenario(const std::string& name, const std::string& keys,
                               const std::string& from = "approach_m = 2", const std::string& to = "approach_m = 2") {
    const std::string path = writeScenario(name, "studs = []", "studs = []\n[irregularity]\n" + keys);
    std::ifstream in(path);
    std::string text((std::istreambuf_iterator<char>(in)), {});
    text.replace(text.find(from), from.size(), to);
    std::ofstream(path) << text;
    return path;
}

TEST(Cli, BadIrregularitiesExitTwoNamingTheKey) {
    const std::string profile = getTestDir() + "/profile_nan.csv";
    std::ofstream(profile) << "x_m,left_vertical_m\n-10,0\n0,0\n10,nan\n20,0\n30,0\n";
    const std::string short_profile = getTestDir() + "/profile_short.csv";
    std::ofstream(short_profile) << "x_m,left_vertical_m\n-10,0\n0,0\n10,0\n20,0\n";
    struct Case {
        const char* name;
        std::string keys, expected, from = "approach_m = 2", to = "approach_m = 2";
    };
    const std::vector<Case> cases = {
        {"unknown_spectrum", "spectrum = \"swiss\"\nfade_in_m = 1",
         ":24: [irregularity] spectrum: expected \"german-low\", \"german-high\", \"fra-1\""},
        {"inverted_band", "spectrum = \"german-low\"\nband_m = [80, 1]\nfade_in_m = 1",
         ":25: [irregularity] band_m: expected [shortest, longest] wavelengths in m, 0 < shortest < longest"},
        {"empty_band", "spectrum = \"german-low\"\nband_m = [5, 5]\nfade_in_m = 1", ":25: [irregularity] band_m"},
        {"unresolved_band", "spectrum = \"german-low\"\nband_m = [0.05, 10]\nfade_in_m = 1",
         ":25: [irregularity] band_m: the shortest wavelength, 0.05 m, passes at 555.556 Hz at 100 km/h; "
         "[output] rate_hz = 1000 resolves up to 500 Hz"},
        {"both_sources", "spectrum = \"german-low\"\nprofile = \"p.csv\"", ":23: [irregularity]: give either spectrum"},
        {"negative_seed", "spectrum = \"german-low\"\nseed = -1\nfade_in_m = 1", ":25: [irregularity] seed must be >= 0"},
        {"seed_with_profile", "profile = \"p.csv\"\nseed = 3", ":25: [irregularity] seed is for a random profile"},
        {"nan_in_profile", "profile = \"" + profile + "\"\nfade_in_m = 1", profile + ":4: column 'left_vertical_m': 'nan'"},
        {"profile_too_short", "profile = \"" + short_profile + "\"\nfade_in_m = 1",
         ":24: [irregularity] profile: " + short_profile + " covers x = -10 to 20 m; the wheels run over x = -2 to"},
        {"approach_shorter_than_fade_in", "spectrum = \"german-low\"",
         ":7: approach_m: the irregularity fades in over the approach's first 120"}};
    for (const Case& c : cases) {
        const std::string dir = getTestDir() + "/tb_rough_" + c.name;
        const Result r = run("run " + writeRoughScenario(c.name, c.keys, c.from, c.to) + " -o " + dir);
        EXPECT_EQ(r.exit_code, 2) << c.name << ": " << r.out;
        EXPECT_NE(r.out.find(c.expected), std::string::npos) << c.name << ": " << r.out;
        EXPECT_FALSE(std::ifstream(dir + "/summary.json").good()) << c.name;
        EXPECT_FALSE(std::ifstream(dir + "/irregularity.csv").good()) << c.name;
    }
    // The moving-load model has no vehicles to feel the track.
    const Result r = run("run --solver moving-load " +
                         writeRoughScenario("moving_load", "spectrum = \"german-low\"\nband_m = [1, 20]\nfade_in_m = 1") +
                         " -o " + getTestDir() + "/tb_rough_moving_load");
    EXPECT_EQ(r.exit_code, 2) << r.out;
    EXPECT_NE(r.out.find(".toml:23: moving-load: the model has no vehicles"), std::string::npos) << r.out;
}

TEST(Cli, RoughRunsWriteTheirProfileAndTheCarsComfort) {
    const std::string rough = writeRoughScenario("rough", "spectrum = \"german-high\"\nband_m = [1, 20]\nseed = 5",
                                                 "approach_m = 2", "approach_m = 40");
    const std::string smooth = writeScenario("smooth", "approach_m = 2", "approach_m = 40");
    auto comfortOf = [](const std::string& dir) {
        std::ifstream s(dir + "/summary.json");
        return nlohmann::json::parse(s);
    };
    const std::string dir = getTestDir() + "/tb_rough", smooth_dir = getTestDir() + "/tb_smooth";
    for (const auto& [scenario, out] : {std::pair{rough, dir}, std::pair{smooth, smooth_dir}}) {
        const Result r = run("run --solver staggered " + scenario + " -o " + out);
        ASSERT_EQ(r.exit_code, 0) << r.out;
    }
    std::ifstream in(dir + "/irregularity.csv");
    std::string header;
    std::getline(in, header);
    EXPECT_EQ(header, "x_m,left_vertical_m,right_vertical_m,left_lateral_m,right_lateral_m");
    EXPECT_FALSE(std::ifstream(smooth_dir + "/irregularity.csv").good());
    const nlohmann::json j = comfortOf(dir), j0 = comfortOf(smooth_dir);
    EXPECT_EQ(j["track"], "irregular");
    EXPECT_EQ(j0["track"], "smooth");
    // The quarter car's body is its floor. The rough track, not the beam, is what shakes it.
    const nlohmann::json& c = j["vehicles"][0]["comfort"];
    const double rough_rms = c["floor_points"]["v1_floor_centre"]["vertical"]["weighted_rms_mps2"].get<double>();
    const double smooth_rms =
        j0["vehicles"][0]["comfort"]["floor_points"]["v1_floor_centre"]["vertical"]["weighted_rms_mps2"].get<double>();
    EXPECT_GT(rough_rms, 3 * smooth_rms) << rough_rms << " vs " << smooth_rms;
    // A run of seconds is too short for N_MV (5 min).
    EXPECT_TRUE(c["n_mv"].is_null());
    EXPECT_NE(c["n_mv_reason"].get<std::string>().find("N_MV needs 300 s"), std::string::npos) << c.dump();
    EXPECT_EQ(j["comfort"]["worst_vehicle"]["index"], 1);
    EXPECT_EQ(c["floor_points"]["v1_floor_centre"]["vertical"]["weighting"], "Wb");
    EXPECT_EQ(c["floor_points"]["v1_floor_centre"]["lateral"]["weighting"], "Wd");
    // ISO 2631-4's Wb for the same record: its other Q factors weigh 4-8 Hz otherwise.
    const std::string iso_dir = getTestDir() + "/tb_rough_iso";
    std::ifstream rough_in(rough);
    const std::string rough_text((std::istreambuf_iterator<char>(rough_in)), {});
    const std::string iso = getTestDir() + "/tb_rough_iso.toml";
    const size_t studs = rough_text.find("studs = []");
    ASSERT_NE(studs, std::string::npos);
    std::ofstream(iso) << std::string(rough_text).replace(studs, 10, "studs = []\nvertical_weighting = \"Wb_iso2631\"");
    const Result iso_run = run("run --solver staggered " + iso + " -o " + iso_dir);
    ASSERT_EQ(iso_run.exit_code, 0) << iso_run.out;
    const nlohmann::json ji = comfortOf(iso_dir);
    const nlohmann::json& vi = ji["vehicles"][0]["comfort"]["floor_points"]["v1_floor_centre"]["vertical"];
    EXPECT_EQ(vi["weighting"], "Wb_iso2631");
    EXPECT_NE(vi["weighted_rms_mps2"].get<double>(), rough_rms);

    // compare: one profile for the two solvers with vehicles, the moving load on smooth rails.
    const std::string cdir = getTestDir() + "/tb_rough_compare";
    const Result compared = run("compare " + rough + " -o " + cdir);
    ASSERT_EQ(compared.exit_code, 0) << compared.out;
    std::ifstream cs(cdir + "/compare.json");
    const nlohmann::json cj = nlohmann::json::parse(cs);
    EXPECT_EQ(cj["solvers"]["monolithic"]["track"], "irregular");
    EXPECT_EQ(cj["solvers"]["staggered"]["track"], "irregular");
    EXPECT_EQ(cj["solvers"]["moving-load"]["track"], "smooth");
    EXPECT_TRUE(std::ifstream(cdir + "/irregularity.csv").good());

    // sweep: the worst vehicle's comfort at every speed, on one profile.
    const std::string sdir = getTestDir() + "/tb_rough_sweep";
    const Result swept = run("sweep --solver staggered --from-kmh 80 --to-kmh 100 --step-kmh 20 " + rough + " -o " + sdir);
    ASSERT_EQ(swept.exit_code, 0) << swept.out;
    std::ifstream ss(sdir + "/sweep.json");
    const nlohmann::json sj = nlohmann::json::parse(ss);
    EXPECT_EQ(sj["comfort"]["worst_vehicle"].size(), 2u);
    EXPECT_EQ(sj["comfort"]["sperling_wz_vertical"].size(), 2u);
    std::ifstream csv(sdir + "/sweep.csv");
    std::string columns;
    std::getline(csv, columns);
    EXPECT_NE(columns.find(",worst_vehicle_index,worst_vehicle_peak_floor_vertical_acceleration_mps2,"
                           "worst_vehicle_floor_centre_weighted_rms_mps2_vertical"), std::string::npos) << columns;
    const std::string level = sj["comfort"]["en1990_comfort_level"][1];
    EXPECT_TRUE(level == "very good" || level == "good" || level == "acceptable" || level == "none") << level;
}

TEST(Cli, IrregularityCommandIsReproducibleAndRefusesBadBands) {
    const std::string a = getTestDir() + "/a.csv", b = getTestDir() + "/b.csv", psd = getTestDir() + "/psd.csv";
    const std::string args = " --spectrum german-low --band-m 1:80 --length-m 300 --seed 4 ";
    ASSERT_EQ(run("irregularity" + args + "-o " + a + " --target-psd " + psd).exit_code, 0);
    ASSERT_EQ(run("irregularity" + args + "-o " + b).exit_code, 0);
    auto slurp = [](const std::string& path) {
        std::ifstream in(path);
        return std::string((std::istreambuf_iterator<char>(in)), {});
    };
    EXPECT_EQ(slurp(a), slurp(b));
    EXPECT_EQ(slurp(psd).substr(0, slurp(psd).find('\n')),
              "wavenumber_rad_m,vertical_psd_m2_per_rad_m,alignment_psd_m2_per_rad_m,cross-level_psd_m2_per_rad_m");
    for (const char* bad : {"--spectrum german-medium", "--spectrum german-low --band-m 80:1",
                            "--spectrum german-low --band-m 1-80", "--spectrum german-low --length-m 50 --band-m 1:80"}) {
        const Result r = run(std::string("irregularity ") + bad + " -o " + getTestDir() + "/bad.csv");
        EXPECT_EQ(r.exit_code, 2) << bad << ": " << r.out;
        EXPECT_FALSE(std::ifstream(getTestDir() + "/bad.csv").good()) << bad;
    }
}

}  // namespace
