#include "BodyModel.h"

#include <cmath>

namespace wvc {

namespace {

bool inEllipse(double x, double y, double a, double b) {
    return (x * x) / (a * a) + (y * y) / (b * b) <= 1.0;
}

bool inSpine(double x, double y) {
    const double dyBody = y - BodyModel::kVertebraY;
    if (x * x + dyBody * dyBody <= BodyModel::kVertebraRadius * BodyModel::kVertebraRadius)
        return true;
    if (std::fabs(x) <= BodyModel::kSpinousHalfX && y >= BodyModel::kSpinousY0 &&
        y <= BodyModel::kSpinousY1)
        return true;
    const double dyLamina = y - BodyModel::kLaminaY;
    return x * x + dyLamina * dyLamina <= BodyModel::kLaminaRadius * BodyModel::kLaminaRadius &&
           y >= BodyModel::kLaminaY;
}

bool inCanal(double x, double y) {
    const double dy = y - BodyModel::kCanalY;
    return x * x + dy * dy <= BodyModel::kCanalRadius * BodyModel::kCanalRadius;
}

bool inLung(double x, double y, double z) {
    if (z < BodyModel::kLungFloorZ)
        return false;
    const double dx = (std::fabs(x) - BodyModel::kLungCenterX) / BodyModel::kLungSemiX;
    const double dy = (y - BodyModel::kLungCenterY) / BodyModel::kLungSemiY;
    const double q = dx * dx + dy * dy;
    if (q >= 1.0)
        return false;
    return z >= BodyModel::kLungFloorZ + BodyModel::kLungDomeRise * (1.0 - q);
}

} // namespace

bool BodyModel::insideInterior(double x, double y, double margin) {
    return inEllipse(x, y, kBodySemiX - kFatRim - margin, kBodySemiY - kFatRim - margin);
}

std::int16_t BodyModel::background(double x, double y, double z) {
    if (!inEllipse(x, y, kBodySemiX, kBodySemiY))
        return kAir;
    if (inCanal(x, y))
        return kSpinalCanal;
    if (inSpine(x, y))
        return kBone;
    if (!inEllipse(x, y, kBodySemiX - kFatRim, kBodySemiY - kFatRim))
        return kFat;
    if (inLung(x, y, z))
        return kLung;
    return kSoftTissue;
}

} // namespace wvc
