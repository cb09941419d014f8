#include "wvc/rendering/GlDriverPin.h"

#include <dlfcn.h>
#include <link.h>

#include <string>
#include <vector>

namespace wvc {

namespace {

std::vector<std::string> loadedDriverPaths() {
    std::vector<std::string> paths;
    dl_iterate_phdr(
        [](dl_phdr_info* info, size_t, void* out) {
            const std::string name = info->dlpi_name ? info->dlpi_name : "";
            const std::string suffix = "_dri.so";
            if (name.size() > suffix.size() &&
                name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0)
                static_cast<std::vector<std::string>*>(out)->push_back(name);
            return 0;
        },
        &paths);
    return paths;
}

} // namespace

void GlDriverPin::pinLoadedDrivers() {
    // Opened again without loading (it is loaded), never closed: NODELETE holds even after
    // libGL's own dlclose. The handles are deliberately kept.
    for (const std::string& path : loadedDriverPaths())
        dlopen(path.c_str(), RTLD_LAZY | RTLD_NOLOAD | RTLD_NODELETE);
}

} // namespace wvc
