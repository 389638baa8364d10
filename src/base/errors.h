// Errors a user can act on. Input problems (files, JSON, glTF, flags) and
// Vulkan failures are thrown as these and reported by main() as one line.
#pragma once

#include <stdexcept>
#include <string>

namespace illum {

// Something went wrong at run time: exit status 1.
class Error : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// The command line is wrong: exit status 2.
class UsageError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

}  // namespace illum
