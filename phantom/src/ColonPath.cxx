#include "ColonPath.h"

#include <algorithm>
#include <cmath>

namespace wvc {

namespace {

constexpr int kDensePerSpan = 400;
constexpr double kSmoothingSigmaMm = 10.0;

/// Centripetal Catmull-Rom point between p1 and p2 at u in [0, 1] (Barry-Goldman).
Vec3 catmullRom(const Vec3& p0, const Vec3& p1, const Vec3& p2, const Vec3& p3, double u) {
    const double t0 = 0;
    const double t1 = t0 + std::sqrt(std::max((p1 - p0).norm(), 1e-6));
    const double t2 = t1 + std::sqrt(std::max((p2 - p1).norm(), 1e-6));
    const double t3 = t2 + std::sqrt(std::max((p3 - p2).norm(), 1e-6));
    const double t = t1 + (t2 - t1) * u;
    const auto mix = [](const Vec3& a, const Vec3& b, double ta, double tb, double tt) {
        return a * ((tb - tt) / (tb - ta)) + b * ((tt - ta) / (tb - ta));
    };
    const Vec3 a1 = mix(p0, p1, t0, t1, t);
    const Vec3 a2 = mix(p1, p2, t1, t2, t);
    const Vec3 a3 = mix(p2, p3, t2, t3, t);
    const Vec3 b1 = mix(a1, a2, t0, t2, t);
    const Vec3 b2 = mix(a2, a3, t1, t3, t);
    return mix(b1, b2, t1, t2, t);
}

double smoothstep(double u) {
    return u * u * (3.0 - 2.0 * u);
}

} // namespace

ColonPath::ColonPath(const std::vector<PathControlPoint>& points, double stepMm) : step_(stepMm) {
    const int n = static_cast<int>(points.size());
    if (n < 2)
        return;
    std::vector<Vec3> dense;
    std::vector<double> radius;
    std::vector<int> segment;
    for (int span = 0; span + 1 < n; ++span) {
        const Vec3& p1 = points[span].p;
        const Vec3& p2 = points[span + 1].p;
        const Vec3 p0 = span > 0 ? points[span - 1].p : p1 * 2.0 - p2;
        const Vec3 p3 = span + 2 < n ? points[span + 2].p : p2 * 2.0 - p1;
        const int last = span + 2 == n ? kDensePerSpan : kDensePerSpan - 1;
        for (int q = 0; q <= last; ++q) {
            const double u = static_cast<double>(q) / kDensePerSpan;
            dense.push_back(catmullRom(p0, p1, p2, p3, u));
            const double w = smoothstep(u);
            radius.push_back(points[span].radiusMm * (1 - w) + points[span + 1].radiusMm * w);
            segment.push_back(points[span].segment);
        }
    }
    resample(dense, radius, segment);
    smoothAndResample();
    computeFrames();
}

ColonPath ColonPath::fromSamples(const std::vector<PathSample>& samples, double stepMm) {
    ColonPath path;
    path.step_ = stepMm;
    if (samples.size() < 2)
        return path;
    std::vector<Vec3> dense;
    std::vector<double> radius;
    std::vector<int> segment;
    for (const PathSample& s : samples) {
        dense.push_back(s.p);
        radius.push_back(s.radiusMm);
        segment.push_back(s.segment);
    }
    path.resample(dense, radius, segment);
    path.computeFrames();
    return path;
}

void ColonPath::smoothAndResample() {
    // Gaussian smoothing along the arc length rounds off tight bends between control points;
    // ends are extended by point reflection so that they keep their direction.
    const int n = static_cast<int>(samples_.size());
    const int radius = static_cast<int>(std::ceil(3 * kSmoothingSigmaMm / step_));
    std::vector<double> w(radius + 1);
    for (int d = 0; d <= radius; ++d)
        w[d] = std::exp(-0.5 * std::pow(d * step_ / kSmoothingSigmaMm, 2));
    const auto at = [&](int i) {
        if (i < 0)
            return samples_[0].p * 2.0 - samples_[std::min(-i, n - 1)].p;
        if (i >= n)
            return samples_[n - 1].p * 2.0 - samples_[std::max(2 * (n - 1) - i, 0)].p;
        return samples_[i].p;
    };
    std::vector<Vec3> smooth(n);
    std::vector<double> radiusMm(n);
    std::vector<int> segment(n);
    for (int i = 0; i < n; ++i) {
        Vec3 acc = at(i) * w[0];
        double total = w[0];
        for (int d = 1; d <= radius; ++d) {
            acc = acc + (at(i - d) + at(i + d)) * w[d];
            total += 2 * w[d];
        }
        smooth[i] = acc * (1.0 / total);
        radiusMm[i] = samples_[i].radiusMm;
        segment[i] = samples_[i].segment;
    }
    resample(smooth, radiusMm, segment);
}

void ColonPath::resample(const std::vector<Vec3>& dense, const std::vector<double>& radius,
                         const std::vector<int>& segment) {
    std::vector<double> arc(dense.size(), 0.0);
    for (std::size_t i = 1; i < dense.size(); ++i)
        arc[i] = arc[i - 1] + (dense[i] - dense[i - 1]).norm();
    const double total = arc.back();
    const int count = static_cast<int>(std::floor(total / step_)) + 1;
    samples_.resize(count);
    std::size_t j = 0;
    for (int i = 0; i < count; ++i) {
        const double s = i * step_;
        while (j + 2 < dense.size() && arc[j + 1] < s)
            ++j;
        const double len = arc[j + 1] - arc[j];
        const double w = len > 0 ? std::clamp((s - arc[j]) / len, 0.0, 1.0) : 0.0;
        PathSample& out = samples_[i];
        out.p = dense[j] * (1 - w) + dense[j + 1] * w;
        out.s = s;
        out.radiusMm = radius[j] * (1 - w) + radius[j + 1] * w;
        out.segment = w < 0.5 ? segment[j] : segment[j + 1];
    }
}

void ColonPath::computeFrames() {
    const int n = static_cast<int>(samples_.size());
    for (int i = 0; i < n; ++i) {
        const Vec3& a = samples_[std::max(i - 1, 0)].p;
        const Vec3& b = samples_[std::min(i + 1, n - 1)].p;
        samples_[i].tangent = (b - a).normalized();
    }
    if (n == 0)
        return;
    const Vec3 t0 = samples_[0].tangent;
    const Vec3 up = std::fabs(t0.y) < 0.9 ? Vec3(0, 1, 0) : Vec3(1, 0, 0);
    Vec3 normal = (up - t0 * up.dot(t0)).normalized();
    for (int i = 0; i < n; ++i) {
        const Vec3& t = samples_[i].tangent;
        normal = (normal - t * normal.dot(t)).normalized();
        samples_[i].normal = normal;
        samples_[i].binormal = t.cross(normal);
    }
}

int ColonPath::indexAt(double s) const {
    if (samples_.empty())
        return -1;
    const int i = static_cast<int>(std::lround(s / step_));
    return std::clamp(i, 0, static_cast<int>(samples_.size()) - 1);
}

double ColonPath::minCurvatureRadiusMm() const {
    const int stride = std::max(1, static_cast<int>(std::lround(2.0 / step_)));
    double best = 1e30;
    for (std::size_t i = stride; i + stride < samples_.size(); ++i) {
        const Vec3 d = samples_[i + stride].tangent - samples_[i - stride].tangent;
        const double ds = samples_[i + stride].s - samples_[i - stride].s;
        const double kappa = d.norm() / ds;
        if (kappa > 0)
            best = std::min(best, 1.0 / kappa);
    }
    return best;
}

} // namespace wvc
