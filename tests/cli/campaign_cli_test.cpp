// `campaign` as a user meets it: killed at a random moment and resumed, it
// ends with the same files as an uninterrupted run; -j 2 and two MPI ranks
// write the same bytes as one thread; an edited campaign recomputes only
// the cases it changed; bad input names the campaign's line before any case runs.
#include "command_runner.h"
#include "test_paths.h"

#include <gtest/gtest.h>

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <thread>

extern char** environ;

namespace tb {
namespace {

using test::getTestData;
using test::getTestDir;
using test::Result;
using test::run;

std::string readFile(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

std::string campaignArgs(const std::string& file, const std::string& dir, int jobs = 1) {
    return "campaign " + getTestData("campaign/" + file) + " -o " + dir + " -j " + std::to_string(jobs);
}

// Both outputs, byte for byte, against a reference directory's.
void expectSameOutputs(const std::string& dir, const std::string& reference) {
    for (const char* f : {"cases.csv", "campaign.json"}) {
        const std::string got = readFile(dir + "/" + f), want = readFile(reference + "/" + f);
        EXPECT_FALSE(want.empty()) << reference << "/" << f;
        EXPECT_TRUE(got == want) << dir << "/" << f << " differs from " << reference << "/" << f;
    }
}

// No temporary file left anywhere in the output.
int countLeftovers(const std::string& dir) {
    int n = 0;
    for (const auto& e : std::filesystem::recursive_directory_iterator(dir))
        if (e.path().filename().string().find(".tmp-") != std::string::npos) ++n;
    return n;
}

int countStoredCases(const std::string& dir) {
    int n = 0;
    for (const auto& e : std::filesystem::directory_iterator(dir + "/cases")) n += e.path().extension() == ".json";
    return n;
}

// How many cases the run found stored before it started, from its last progress line: "(N stored before)".
int findStoredBefore(const std::string& out) {
    const size_t end = out.rfind(" stored before)");
    if (end == std::string::npos) return -1;
    const size_t begin = out.rfind('(', end);
    return std::stoi(out.substr(begin + 1, end - begin - 1));
}

// The text with every `from` replaced (std::regex trips GCC 12's
// maybe-uninitialized warning under the sanitizers).
std::string replaceAll(std::string text, const std::string& from, const std::string& to) {
    for (size_t at = 0; (at = text.find(from, at)) != std::string::npos; at += to.size()) text.replace(at, from.size(), to);
    return text;
}

constexpr int kCases = 3 * 61;  // hslm_beam.toml: three trains, 200 to 440 km/h by 4

TEST(CampaignCli, KilledAtARandomMomentAndResumedEndsAsAnUninterruptedRun) {
    const std::string reference = getTestDir() + "/reference";
    const auto start = std::chrono::steady_clock::now();
    const Result whole = run(campaignArgs("hslm_beam.toml", reference));
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    ASSERT_EQ(whole.exit_code, 0) << whole.out;
    EXPECT_EQ(countStoredCases(reference), kCases);

    std::mt19937 random(std::random_device{}());
    for (int attempt = 0; attempt < 3; ++attempt) {
        const std::string dir = getTestDir() + "/killed" + std::to_string(attempt);
        // SIGKILL somewhere between the start and the end of the cases.
        const double at = std::uniform_real_distribution<double>(0.1, 0.9)(random) * seconds;
        const std::string binary = TRAINBRIDGE_BINARY, file = getTestData("campaign/hslm_beam.toml");
        const char* argv[] = {binary.c_str(), "campaign", file.c_str(), "-o", dir.c_str(), "-j", "1", nullptr};
        posix_spawn_file_actions_t quiet;
        posix_spawn_file_actions_init(&quiet);
        posix_spawn_file_actions_addopen(&quiet, STDERR_FILENO, "/dev/null", O_WRONLY, 0);
        pid_t pid;
        ASSERT_EQ(posix_spawn(&pid, argv[0], &quiet, nullptr, const_cast<char**>(argv), environ), 0);
        posix_spawn_file_actions_destroy(&quiet);
        std::this_thread::sleep_for(std::chrono::duration<double>(at));
        kill(pid, SIGKILL);
        int status = 0;
        waitpid(pid, &status, 0);
        RecordProperty("killed_after_s_" + std::to_string(attempt), std::to_string(at));
        const int kept = std::filesystem::exists(dir + "/cases") ? countStoredCases(dir) : 0;

        const Result resumed = run(campaignArgs("hslm_beam.toml", dir));
        ASSERT_EQ(resumed.exit_code, 0) << resumed.out;
        EXPECT_EQ(findStoredBefore(resumed.out), kept) << resumed.out;  // nothing lost
        EXPECT_EQ(countStoredCases(dir), kCases);                       // nothing duplicated
        EXPECT_EQ(countLeftovers(dir), 0);
        expectSameOutputs(dir, reference);
    }
}

TEST(CampaignCli, TwoThreadsAndTwoMpiRanksWriteWhatOneThreadWrites) {
    const std::string one = getTestDir() + "/one", two = getTestDir() + "/two";
    const Result r1 = run(campaignArgs("hslm_beam.toml", one, 1));
    ASSERT_EQ(r1.exit_code, 0) << r1.out;
    const Result r2 = run(campaignArgs("hslm_beam.toml", two, 2));
    ASSERT_EQ(r2.exit_code, 0) << r2.out;
    expectSameOutputs(two, one);
#ifdef TRAINBRIDGE_MPI
    const std::string ranks = getTestDir() + "/ranks";
    // Under LeakSanitizer, Open MPI's own allocations that outlive MPI_Finalize (its
    // plugins, unloaded by then, cannot be named in a suppression) would fail every
    // rank: leaks are not checked for the ranks alone; memory errors still are.
    const Result r3 = run(campaignArgs("hslm_beam.toml", ranks, 1),
                          "ASAN_OPTIONS=\"$ASAN_OPTIONS:detect_leaks=0\" " + std::string(TRAINBRIDGE_MPIEXEC) +
                              " -n 2 --oversubscribe " + (geteuid() == 0 ? "--allow-run-as-root " : ""));
    ASSERT_EQ(r3.exit_code, 0) << r3.out;
    EXPECT_NE(r3.out.find("2 MPI ranks"), std::string::npos) << r3.out;
    expectSameOutputs(ranks, one);
#else
    GTEST_SKIP() << "built without MPI (TRAINBRIDGE_MPI=OFF): the threads agree; the ranks are not tried";
#endif
}

TEST(CampaignCli, AnEditedCampaignRecomputesOnlyTheCasesItChanged) {
    const std::string dir = getTestDir() + "/out";
    ASSERT_EQ(run(campaignArgs("hslm_beam.toml", dir, 2)).exit_code, 0);
    // Two more speeds per train and one train fewer: 2 x 61 cases kept, 2 x 2 new.
    std::string text = readFile(getTestData("campaign/hslm_beam.toml"));
    text = replaceAll(text, "to_kmh = 440", "to_kmh = 448");
    text = replaceAll(text, R"(["A1", "A5", "A10"])", R"(["A1", "A10"])");
    const std::string edited = getTestDir() + "/edited.toml";
    std::ofstream(edited) << replaceAll(text, R"(file = "beam)", "file = \"" + getTestData("campaign/beam"));
    const Result r = run("campaign " + edited + " -o " + dir + " -j 2");
    ASSERT_EQ(r.exit_code, 0) << r.out;
    EXPECT_EQ(findStoredBefore(r.out), 2 * 61) << r.out;
    // Another damping changes every case.
    std::string damped = readFile(edited);
    damped = replaceAll(damped, R"(damping = "en1991-2")", "damping_ratio = 0.01");
    std::ofstream(edited) << damped;
    const Result d = run("campaign " + edited + " -o " + dir + " -j 2");
    ASSERT_EQ(d.exit_code, 0) << d.out;
    EXPECT_EQ(findStoredBefore(d.out), 0) << d.out;
}

struct BadCampaign {
    const char* name;
    const char* from;  // replaced in hslm_beam.toml by `to`
    const char* to;
    const char* marker;  // the line the error must name holds this
    const char* expected;
};

class CampaignBadInput : public ::testing::TestWithParam<BadCampaign> {};

TEST_P(CampaignBadInput, ExitsTwoNamingTheLineBeforeAnyCaseRuns) {
    const BadCampaign b = GetParam();
    std::string text = readFile(getTestData("campaign/hslm_beam.toml"));
    ASSERT_NE(text.find(b.from), std::string::npos) << b.from;
    text.replace(text.find(b.from), std::string(b.from).size(), b.to);
    text = replaceAll(text, R"(file = "beam)", "file = \"" + getTestData("campaign/beam"));
    const std::string path = getTestDir() + "/bad.toml", dir = getTestDir() + "/out";
    std::ofstream(path) << text;
    const Result r = run("campaign " + path + " -o " + dir);
    EXPECT_EQ(r.exit_code, 2) << r.out;
    const int line = test::findLine(path, b.marker);
    ASSERT_GT(line, 0) << b.marker;
    EXPECT_NE(r.out.find(path + ":" + std::to_string(line) + ": "), std::string::npos) << r.out;
    EXPECT_NE(r.out.find(b.expected), std::string::npos) << r.out;
    EXPECT_FALSE(std::filesystem::exists(dir + "/cases")) << "a case ran";
}

INSTANTIATE_TEST_SUITE_P(
    Cases, CampaignBadInput,
    ::testing::Values(
        BadCampaign{"unknown_hslm_train", R"("A5")", R"("A11")", "hslm =", "no HSLM train 'A11'"},
        BadCampaign{"unknown_train_file", R"(hslm = ["A1", "A5", "A10"])", R"(file = "no_such_train.toml")",
                    "no_such_train", "trains[1].file: no file"},
        BadCampaign{"inverted_speeds", "to_kmh = 440", "to_kmh = 100", "to_kmh", "is below from_kmh"},
        BadCampaign{"empty_speed_step", "step_kmh = 4", "step_kmh = 0", "step_kmh", "step_kmh must be positive"},
        BadCampaign{"unknown_output_point", R"(points = ["midspan"])", R"(points = ["quarter"])", "points =",
                    "has no output 'quarter'"},
        BadCampaign{"unknown_damping_rule", R"(damping = "en1991-2")", R"(damping = "rayleigh")", "damping =",
                    "expected \"en1991-2\""},
        BadCampaign{"unknown_span_type", R"(type = "steel-composite")", R"(type = "timber")", "type =",
                    "expected one of \"steel-composite\", \"prestressed-concrete\", \"reinforced-concrete\""},
        BadCampaign{"modes_below_the_cutoff", R"(file = "beam_5hz.toml")", R"(file = "beam_5hz_two_modes.toml")",
                    "[[bridges]]", "its modes stop at 20"},
        BadCampaign{"axle_loads_on_a_vehicle_solver", "[speeds]", "solver = \"monolithic\"\n\n[speeds]", "[[trains]]",
                    "only the moving-load solver runs it"}),
    [](const ::testing::TestParamInfo<BadCampaign>& i) { return std::string(i.param.name); });

}  // namespace
}  // namespace tb
