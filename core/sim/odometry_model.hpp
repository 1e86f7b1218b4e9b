#pragma once

#include "sim/scenario.hpp"

#include <random>

namespace waymark {

// Turns true wheel travel into what the encoders report: each wheel's distance is scaled by its
// factor (systematic drift) and disturbed by zero-mean noise whose variance grows with the
// distance, so that the robot's travelled distance has standard deviation `noise` per sqrt(metre).
class OdometryModel {
  public:
    OdometryModel(const OdometryError& error, unsigned seed);

    // Returns the measured travel of the left and right wheels for true travel (left, right).
    std::pair<double, double> measure(double left, double right);

  private:
    OdometryError error_;
    std::mt19937_64 rng_;
    std::normal_distribution<double> unit_{0.0, 1.0};
};

} // namespace waymark
