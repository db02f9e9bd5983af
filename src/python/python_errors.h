// Library calls from Python: the GIL released while they work, and their
// failures raised as the Python exceptions of the module, with the message
// the command line prints (cli/command_line.h classifies both).
#pragma once

#include "cli/command_line.h"

#include <pybind11/pybind11.h>

#include <optional>
#include <utility>

namespace tb::python {

// The module's exceptions, by the command line's exit code: bad input
// (InputError, a ValueError), a run that diverged (DivergedError, a
// RuntimeError), an output not written (OutputError, an OSError); any other
// failure is a RuntimeError saying it is a bug.
void registerExceptions(pybind11::module_& m);
[[noreturn]] void raise(const cli::Outcome& failure);

// work() with the GIL held: for work that reads Python objects (or only checks them).
template <class Work>
auto callGuarded(Work&& work) {
    try {
        return work();
    } catch (const pybind11::error_already_set&) {
        throw;
    } catch (const pybind11::builtin_exception&) {
        throw;
    } catch (...) {
        raise(cli::classifyCurrentException());
    }
}

// work() with the GIL released; what it returns must not touch Python.
template <class Work>
auto callReleased(Work&& work) {
    std::optional<decltype(work())> result;
    std::optional<cli::Outcome> failure;
    {
        pybind11::gil_scoped_release release;
        try {
            result.emplace(work());
        } catch (...) {
            failure = cli::classifyCurrentException();
        }
    }
    if (failure) raise(*failure);
    return std::move(*result);
}

}  // namespace tb::python
