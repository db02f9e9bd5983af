#include "python/python_errors.h"

#include "cli/exit_codes.h"

namespace py = pybind11;

namespace tb::python {
namespace {

PyObject* input_error = nullptr;
PyObject* diverged_error = nullptr;
PyObject* output_error = nullptr;

// A new exception class on the module, which keeps it alive.
PyObject* addException(py::module_& m, const char* name, PyObject* base, const char* doc) {
    PyObject* type = PyErr_NewExceptionWithDoc((std::string("trainbridge.") + name).c_str(), doc, base, nullptr);
    if (!type) throw py::error_already_set();
    m.add_object(name, py::reinterpret_steal<py::object>(type));
    return type;
}

}  // namespace

void registerExceptions(py::module_& m) {
    input_error = addException(m, "InputError", PyExc_ValueError,
                               "Bad input: the message names the file or key and what was expected "
                               "(the command line's exit code 2).");
    diverged_error = addException(m, "DivergedError", PyExc_RuntimeError,
                                  "A run that diverged or a solver short of its tolerance (exit code 3).");
    output_error = addException(m, "OutputError", PyExc_OSError,
                                "An output that could not be written: its path and why (exit code 4).");
}

void raise(const cli::Outcome& failure) {
    // The command line's message without its "error: ", which Python's traceback says.
    std::string message = failure.message;
    if (message.rfind("error: ", 0) == 0) message.erase(0, 7);
    if (message.empty()) message = "failed (exit code " + std::to_string(failure.exit_code) + ")";
    PyObject* type = PyExc_RuntimeError;
    if (failure.exit_code == cli::kExitBadInput) type = input_error;
    if (failure.exit_code == cli::kExitDiverged) type = diverged_error;
    if (failure.exit_code == cli::kExitOutputFailed) type = output_error;
    PyErr_SetString(type, message.c_str());
    throw py::error_already_set();
}

}  // namespace tb::python
