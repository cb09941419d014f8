#pragma once
/// @file FieldChecks.h
/// @brief Private: range checks shared by the encoder (throws) and the parser (BadField).

#include "wvc/protocol/Messages.h"

#include <string>

namespace wvc::protocol {

/// Empty when the Hello's fields are in range, else what is wrong.
std::string helloProblem(const Hello& h);
/// Empty when every fraction is a number in 0..1, else what is wrong.
std::string readingStatusProblem(const ReadingStatus& s);
/// Empty when the Command's fields (for its kind) are in range, else what is wrong.
std::string commandProblem(const Command& c);
/// Empty when the Frame's fields are in range, else what is wrong.
std::string frameProblem(const Frame& f);

bool validView(std::uint8_t v);
bool validSizeMode(std::uint8_t v);

} // namespace wvc::protocol
