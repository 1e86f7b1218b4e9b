#include "sim/odometry_model.hpp"

#include <cmath>

namespace waymark {

OdometryModel::OdometryModel(const OdometryError& error, unsigned seed)
    : error_(error), rng_(seed) {}

std::pair<double, double> OdometryModel::measure(double left, double right) {
    // Independent wheel noise of sd noise*sqrt(2|d|) gives the centre distance (mean of both
    // wheels) a standard deviation of noise*sqrt(d); the heading noise follows from the
    // difference of the two wheels.
    const double k = error_.noise * std::sqrt(2.0);
    const double nl = k * std::sqrt(std::abs(left)) * unit_(rng_);
    const double nr = k * std::sqrt(std::abs(right)) * unit_(rng_);
    return {left * error_.left_scale + nl, right * error_.right_scale + nr};
}

} // namespace waymark
