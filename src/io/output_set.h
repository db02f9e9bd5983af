// A command's output files as one set, whole or absent: after any
// interruption the output directory holds the previous complete set or the
// new one, never a mixture (docs/development.md, "Output sets").
//
// How: each file of DIR's set is a symbolic link DIR/NAME ->
// .trainbridge/current/NAME, and .trainbridge/current is itself a link to the
// directory of the set in force (.trainbridge/set-...). A new set is written
// into a directory of its own, and committing it replaces the one link
// `current` by a rename, which is atomic (the pattern of Kubernetes'
// AtomicWriter). So the names of an earlier set that this one does not write
// no longer resolve, and are then removed; files in DIR that are no set's
// (a user's, the modal cache, a campaign's case store) are left alone.
//
// Signals that end the process (INT, TERM, HUP, QUIT) are held from the
// moment the set is opened until it is committed or dropped, then delivered:
// a run stopped while writing ends with one set or the other. They are held
// in the calling thread, which is the whole process when the commands write
// (the campaign joins its workers first); a library's own threads, such as
// Open MPI's under `mpirun`, could still take one. SIGKILL cannot be held: it
// leaves its unfinished set in .trainbridge/, removed by the next commit
// into DIR.
#pragma once

#include <signal.h>

#include <string>

namespace tb {

// PATH as the user sees it: DIR/NAME for a file written into a set's
// directory (DIR/.trainbridge/set-.../NAME), any other path unchanged.
std::string findVisiblePath(const std::string& path);

class OutputSet {
public:
    // Makes DIR (and its parents) and the new set's directory; OutputError
    // names the path and the system's reason when it cannot.
    explicit OutputSet(std::string dir);
    ~OutputSet();  // a set not committed is removed
    OutputSet(const OutputSet&) = delete;
    OutputSet& operator=(const OutputSet&) = delete;

    // Where the set's files are written (the writers take it as their directory).
    const std::string& getDir() const { return set_dir_; }

    // The new set replaces DIR's previous one.
    void commit();

private:
    std::string dir_, set_dir_;
    sigset_t held_{}, previous_mask_{};
    bool committed_ = false;
    bool made_dir_ = false;  // DIR did not exist before this set
};

}  // namespace tb
