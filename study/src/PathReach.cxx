/// @file PathReach.cxx
/// @brief The cameras' nodes, then a bounded multi-source search over the lumen.

#include "PathReach.h"

#include <algorithm>

namespace wvc {

double PathReach::fraction(const CenterlineGraph& graph, const std::vector<CenterlineVec>& cameras,
                           double slackMm) {
    std::vector<int> sources;
    for (const CenterlineVec& c : cameras) {
        const int node = graph.nodeAt(c);
        if (node >= 0)
            sources.push_back(node);
    }
    if (sources.empty() || graph.nodeCount() == 0)
        return 0.0;
    std::sort(sources.begin(), sources.end());
    sources.erase(std::unique(sources.begin(), sources.end()), sources.end());
    std::vector<int> all(size_t(graph.nodeCount()));
    for (int n = 0; n < graph.nodeCount(); ++n)
        all[size_t(n)] = n;
    return double(graph.coveredBy(sources, all, slackMm, {})) / double(all.size());
}

} // namespace wvc
