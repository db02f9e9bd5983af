#include "fuzz/fuzz_harnesses.h"

#include "campaign/campaign.h"
#include "cli/command_line.h"
#include "cli/commands.h"
#include "cli/exit_codes.h"
#include "oma/records_reader.h"
#include "track/irregularity_profile.h"

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

namespace tb::fuzz {
namespace fs = std::filesystem;
namespace {

// The harness's scratch tree: the shipped folders as real directories whose
// files are symbolic links to the source tree's, so that an input's relative
// paths (a consist's URDF files, a scenario's train and bridge) resolve.
struct ScratchTree {
    fs::path root;
    ~ScratchTree() {
        std::error_code ec;
        fs::remove_all(root, ec);
    }
};

const fs::path& getScratchTree() {
    static const ScratchTree tree{[] {
        const char* tmp = std::getenv("TMPDIR");
        const fs::path r = fs::path(tmp && *tmp ? tmp : "/tmp") / ("trainbridge-fuzz-" + std::to_string(::getpid()));
        const fs::path source = TRAINBRIDGE_SOURCE_DIR;
        for (const char* folder : {"vehicles", "bridge", "tests/testdata"})
            for (const fs::directory_entry& e : fs::recursive_directory_iterator(source / folder)) {
                const fs::path to = r / fs::relative(e.path(), source);
                if (e.is_directory()) fs::create_directories(to);
                else {
                    fs::create_directories(to.parent_path());
                    fs::create_symlink(e.path(), to);
                }
            }
        fs::create_directories(r / "work/out");
        if (const char* cache = std::getenv("TRAINBRIDGE_FUZZ_CACHE")) {
            fs::create_directories(cache);
            fs::create_directory_symlink(fs::absolute(cache), r / "work/out/cache");
        }
        return r;
    }()};
    return tree.root;
}

// The command line a harness runs; {input} and {work} are replaced.
using Run = std::vector<std::string>;

struct HarnessRun {
    Harness harness;
    Run command;                                   // a command line, or
    void (*read)(const std::string& path) = nullptr;  // a reader called directly
};

void readRecordsAndRate(const std::string& path) {
    const Records r = readRecords(path);
    findRecordsSampleRate(r, 0, path);
}
void readProfile(const std::string& path) { readProfileCsv(path); }
void planCampaign(const std::string& path) { cli::prepareCampaign(readCampaign(path)); }

const std::vector<HarnessRun>& getRuns() {
    static const std::vector<HarnessRun> runs = {
        {{"vehicle", "vehicles", "fuzz.urdf", {"vehicles/*.urdf", "tests/testdata/*.urdf", "tests/testdata/coupling/*.urdf"}},
         {"vehicle-modes", "{input}", "--json"}},
        {{"train", "vehicles", "fuzz.toml", {"vehicles/*.toml", "tests/testdata/*consist*.toml", "tests/testdata/coupling/*_train.toml"}},
         {"train-info", "{input}", "--json"}},
        // The moving-load solver: every key is read and checked, and the run is cheap.
        {{"scenario", "bridge/sesia", "fuzz.toml", {"tests/fuzz/seeds/scenario/*.toml"}, 600},
         {"run", "{input}", "--solver", "moving-load", "-o", "{work}/run"}},
        {{"bridge", "bridge/sesia", "fuzz.toml", {"bridge/sesia/span2-beam.toml", "bridge/sesia/sesia.toml", "bridge/verification/*.toml", "tests/testdata/bridge/*.toml"}, 600},
         {"bridge-modes", "{input}", "--modes", "6", "--json"}},
        {{"modal_file", "bridge/sesia", "fuzz.json", {"tests/fuzz/seeds/modal_file/*.json"}},
         {"bridge-modes", "{input}", "--json"}},
        {{"modal_table", "bridge/sesia", "fuzz.csv", {"tests/fuzz/seeds/modal_table/*.csv"}},
         {"bridge-modes", "{input}", "--json"}},
        {{"records_csv", "tests/testdata/oma", "fuzz.csv", {"tests/testdata/oma/*.csv"}}, {}, readRecordsAndRate},
        {{"records_uff58", "tests/testdata/oma", "fuzz.uff", {"tests/testdata/oma/*.uff"}}, {}, readRecordsAndRate},
        {{"profile", "bridge/sesia", "fuzz.csv", {"tests/fuzz/seeds/profile/*.csv"}}, {}, readProfile},
        {{"campaign", "tests/testdata/campaign", "fuzz.toml", {"tests/testdata/campaign/*.toml"}, 600},
         {}, planCampaign},
    };
    return runs;
}

const HarnessRun& findRun(const Harness& h) {
    for (const HarnessRun& r : getRuns())
        if (r.harness.name == h.name) return r;
    throw std::logic_error("no harness " + h.name);
}

}  // namespace

const std::vector<Harness>& getHarnesses() {
    static const std::vector<Harness> harnesses = [] {
        std::vector<Harness> h;
        for (const HarnessRun& r : getRuns()) h.push_back(r.harness);
        return h;
    }();
    return harnesses;
}

const Harness* findHarness(const std::string& name) {
    for (const Harness& h : getHarnesses())
        if (h.name == name) return &h;
    return nullptr;
}

Outcome runHarness(const Harness& h, std::string_view input) {
    const HarnessRun& run = findRun(h);
    const fs::path root = getScratchTree(), work = root / "work";
    const fs::path path = root / h.directory / h.file_name;
    std::ofstream(path, std::ios::binary).write(input.data(), static_cast<std::streamsize>(input.size()));

    // Each input starts from an empty scratch directory, and from it: a
    // relative cache_dir or output lands there. The modal cache is kept, so
    // that a shipped bridge is solved once.
    for (const fs::directory_entry& e : fs::directory_iterator(work))
        if (e.path().filename() != "out") fs::remove_all(e.path());
    const fs::path cwd = fs::current_path();
    fs::current_path(work);

    std::ostringstream err;
    std::streambuf* const cerr = std::cerr.rdbuf(err.rdbuf());
    Outcome o;
    if (run.read) {
        o.exit_code = cli::runGuarded([&] { run.read(path.string()); });
    } else {
        std::vector<std::string> args;
        for (std::string a : run.command) {
            if (a == "{input}") a = path.string();
            if (a.rfind("{work}", 0) == 0) a = (work / a.substr(7)).string();
            args.push_back(a);
        }
        o.exit_code = cli::runCommandLine(args);
    }
    std::cerr.rdbuf(cerr);
    fs::current_path(cwd);
    o.message = err.str();
    return o;
}

bool isFinding(const Outcome& o) {
    return o.exit_code != cli::kExitOk && o.exit_code != cli::kExitBadInput && o.exit_code != cli::kExitDiverged;
}

}  // namespace tb::fuzz
