// The one way an input file is read: whole, or InputError naming the file
// and what is wrong with it (missing, a directory, unreadable: the system's
// reason; a NUL byte or text that is not UTF-8, with its line).
#pragma once

#include <string>

namespace tb {

// `what` names the file's role in the message ("the vehicle file").
std::string readInputText(const std::string& path, const std::string& what);

}  // namespace tb
