/// @file SliceConsistency.cxx
/// @brief Pearson correlation of neighbouring slices on a sparse pixel grid.

#include "SliceConsistency.h"

#include <vtkDataArray.h>
#include <vtkPointData.h>

#include <algorithm>
#include <cmath>

namespace wvc {

namespace {

constexpr int kStride = 4; ///< every 4th pixel each way: enough samples, little time
/// Sparse samples of slice k.
std::vector<double> samples(vtkDataArray* values, const int* dims, int k) {
    std::vector<double> out;
    for (int j = 0; j < dims[1]; j += kStride)
        for (int i = 0; i < dims[0]; i += kStride)
            out.push_back(values->GetComponent((vtkIdType(k) * dims[1] + j) * dims[0] + i, 0));
    return out;
}

double correlation(const std::vector<double>& a, const std::vector<double>& b) {
    double ma = 0, mb = 0;
    for (size_t n = 0; n < a.size(); ++n)
        ma += a[n], mb += b[n];
    ma /= double(a.size());
    mb /= double(b.size());
    double ab = 0, aa = 0, bb = 0;
    for (size_t n = 0; n < a.size(); ++n) {
        ab += (a[n] - ma) * (b[n] - mb);
        aa += (a[n] - ma) * (a[n] - ma);
        bb += (b[n] - mb) * (b[n] - mb);
    }
    if (aa <= 0 && bb <= 0)
        return 1.0; // two blank slices are alike
    if (aa <= 0 || bb <= 0)
        return 0.0; // a blank slice beside a textured one
    return ab / std::sqrt(aa * bb);
}

} // namespace

std::vector<SliceConsistency::Outlier> SliceConsistency::outliers(vtkImageData* image) {
    std::vector<Outlier> found;
    int dims[3];
    image->GetDimensions(dims);
    vtkDataArray* values = image->GetPointData() ? image->GetPointData()->GetScalars() : nullptr;
    if (!values || dims[2] < 3 || dims[0] < kStride * 4 || dims[1] < kStride * 4)
        return found;
    std::vector<std::vector<double>> slices;
    for (int k = 0; k < dims[2]; ++k)
        slices.push_back(samples(values, dims, k));
    std::vector<double> next(size_t(dims[2] - 1));
    for (int k = 0; k + 1 < dims[2]; ++k)
        next[size_t(k)] = correlation(slices[size_t(k)], slices[size_t(k) + 1]);
    for (int k = 0; k < dims[2]; ++k) {
        const double before = k > 0 ? next[size_t(k) - 1] : -1.0;
        const double after = k + 1 < dims[2] ? next[size_t(k)] : -1.0;
        double across = 0;
        if (k > 0 && k + 1 < dims[2])
            across = correlation(slices[size_t(k) - 1], slices[size_t(k) + 1]);
        else if (k == 0)
            across = next[1]; // the two after it
        else
            across = next[size_t(k) - 2];
        const double best = std::max(before, after);
        if (best < kLowCorrelation && across > kHighCorrelation)
            found.push_back({k, best, across});
    }
    return found;
}

} // namespace wvc
