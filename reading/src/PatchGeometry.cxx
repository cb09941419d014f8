#include "PatchGeometry.h"

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <glm/vec2.hpp>

#include <algorithm>
#include <cmath>
#include <utility>

namespace wvc {

namespace {

/// Eigenvectors of a symmetric 3x3 matrix (columns), by Jacobi rotations; eigenvalues out.
glm::dmat3 symmetricEigen(glm::dmat3 a, glm::dvec3& values) {
    glm::dmat3 v(1.0);
    for (int sweep = 0; sweep < 50; ++sweep) {
        const double off = a[0][1] * a[0][1] + a[0][2] * a[0][2] + a[1][2] * a[1][2];
        if (off < 1e-20)
            break;
        for (int p = 0; p < 2; ++p)
            for (int q = p + 1; q < 3; ++q) {
                if (std::abs(a[p][q]) < 1e-300)
                    continue;
                const double theta = (a[q][q] - a[p][p]) / (2.0 * a[p][q]);
                const double t =
                    (theta >= 0 ? 1.0 : -1.0) / (std::abs(theta) + std::sqrt(theta * theta + 1.0));
                const double c = 1.0 / std::sqrt(t * t + 1.0), s = t * c;
                glm::dmat3 r(1.0);
                r[p][p] = c;
                r[q][q] = c;
                r[q][p] = s;  // column q, row p
                r[p][q] = -s; // column p, row q
                a = glm::transpose(r) * a * r;
                v = v * r;
            }
    }
    values = {a[0][0], a[1][1], a[2][2]};
    return v;
}

double cross(const glm::dvec2& o, const glm::dvec2& a, const glm::dvec2& b) {
    return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x);
}

/// Convex hull, counter-clockwise, no repeated points (Andrew's monotone chain).
std::vector<glm::dvec2> convexHull(std::vector<glm::dvec2> p) {
    std::sort(p.begin(), p.end(), [](const glm::dvec2& a, const glm::dvec2& b) {
        return a.x < b.x || (a.x == b.x && a.y < b.y);
    });
    p.erase(std::unique(p.begin(), p.end()), p.end());
    if (p.size() < 3)
        return p;
    std::vector<glm::dvec2> hull(2 * p.size());
    std::size_t k = 0;
    for (const auto& q : p) {
        while (k >= 2 && cross(hull[k - 2], hull[k - 1], q) <= 0.0)
            --k;
        hull[k++] = q;
    }
    for (std::size_t i = p.size() - 1, lower = k + 1; i-- > 0;) {
        while (k >= lower && cross(hull[k - 2], hull[k - 1], p[i]) <= 0.0)
            --k;
        hull[k++] = p[i];
    }
    hull.resize(k - 1);
    return hull;
}

/// Smallest and largest caliper widths of a convex polygon (rotating calipers).
std::pair<double, double> caliperWidths(const std::vector<glm::dvec2>& h) {
    if (h.size() == 1)
        return {0.0, 0.0};
    if (h.size() == 2)
        return {0.0, glm::distance(h[0], h[1])};
    const std::size_t n = h.size();
    double minWidth = 1e300, maxWidth = 0.0;
    std::size_t j = 1;
    for (std::size_t i = 0; i < n; ++i) {
        const glm::dvec2& a = h[i];
        const glm::dvec2& b = h[(i + 1) % n];
        const double len = glm::distance(a, b);
        if (len <= 0.0)
            continue;
        while (std::abs(cross(a, b, h[(j + 1) % n])) > std::abs(cross(a, b, h[j])))
            j = (j + 1) % n;
        minWidth = std::min(minWidth, std::abs(cross(a, b, h[j])) / len);
        maxWidth = std::max({maxWidth, glm::distance(a, h[j]), glm::distance(b, h[j])});
    }
    return {minWidth == 1e300 ? 0.0 : minWidth, maxWidth};
}

} // namespace

PatchGeometry PatchGeometry::of(const std::vector<glm::dvec3>& points,
                                const std::vector<double>& weights) {
    PatchGeometry g;
    if (points.empty())
        return g;
    double total = 0.0;
    glm::dvec3 sum(0.0);
    for (std::size_t i = 0; i < points.size(); ++i) {
        sum += weights[i] * points[i];
        total += weights[i];
    }
    if (!(total > 0.0)) {
        total = double(points.size());
        sum = glm::dvec3(0.0);
        for (const auto& p : points)
            sum += p;
    }
    g.centroid = sum / total;
    glm::dmat3 cov(0.0);
    for (std::size_t i = 0; i < points.size(); ++i) {
        const glm::dvec3 d = points[i] - g.centroid;
        const double w = weights[i] > 0.0 ? weights[i] : 0.0;
        for (int r = 0; r < 3; ++r)
            for (int c = 0; c < 3; ++c)
                cov[c][r] += w * d[r] * d[c];
    }
    glm::dvec3 values;
    const glm::dmat3 axes = symmetricEigen(cov, values);
    int order[3] = {0, 1, 2};
    std::sort(order, order + 3, [&](int a, int b) { return values[a] > values[b]; });
    const glm::dvec3 u = axes[order[0]], v = axes[order[1]];
    std::vector<glm::dvec2> flat;
    flat.reserve(points.size());
    for (const auto& p : points)
        flat.emplace_back(glm::dot(p - g.centroid, u), glm::dot(p - g.centroid, v));
    const auto widths = caliperWidths(convexHull(std::move(flat)));
    g.minWidth = widths.first;
    g.maxWidth = widths.second;
    return g;
}

} // namespace wvc
