#pragma once
/// @file ParseError.h
/// @brief Test helper: the InputError sentence a parse function throws for some arguments.

#include "wvc/core/Error.h"

#include <string>
#include <vector>

namespace wvc::test {

/// The message of the wvc::InputError `parse(args)` throws; "" when it throws none.
template <class Parse> std::string parseError(Parse parse, const std::vector<std::string>& args) {
    try {
        parse(args);
    } catch (const InputError& e) {
        return e.what();
    }
    return "";
}

} // namespace wvc::test
