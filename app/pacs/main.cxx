/// @file main.cxx
/// @brief `wvc-pacs echo|find|get|store ...`: wvc and a PACS from the command line (see
/// PacsCommands.cxx for each verb). A failure is one line on stderr and the exit code of
/// its kind: 2 bad arguments, 4 a file, 5 the PACS (down, refused, timeout, incomplete).

#include "PacsCommands.h"

#include "wvc/core/Error.h"

#include <iostream>
#include <new>
#include <string>
#include <vector>

namespace {

int fail(const std::string& message, int code) {
    std::string line = message;
    for (char& c : line)
        if (c == '\n' || c == '\r')
            c = ' ';
    std::cerr << "wvc-pacs: " << line << std::endl;
    return code;
}

} // namespace

int main(int argc, char** argv) {
    const std::vector<std::string> all(argv + 1, argv + argc);
    if (all.empty())
        return fail("no verb given: echo, find, get or store (wvc-pacs --help)", 2);
    if (all[0] == "-h" || all[0] == "--help") {
        std::cout << wvc::pacs::app::usage() << "\n";
        return 0;
    }
    try {
        return wvc::pacs::app::runVerb(all[0], {all.begin() + 1, all.end()});
    } catch (const wvc::Error& e) {
        return fail(e.what(), e.exitCode());
    } catch (const std::bad_alloc&) {
        return fail("out of memory", 70);
    } catch (const std::exception& e) {
        return fail(std::string("internal error: ") + e.what(), 70);
    }
}
