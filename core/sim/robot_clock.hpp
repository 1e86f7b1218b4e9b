#pragma once

namespace waymark {

// The simulated robot's clock. Motion and image processing both cost robot time: a move
// advances it by its duration, and each processed image by the time the algorithm measured
// (ms from detectCodes) or, when `fixed_image_ms` > 0, by that fixed time so that runs are
// reproducible on any machine.
class RobotClock {
  public:
    // A clock at zero that charges `fixed_image_ms` per image (<= 0: the measured time).
    explicit RobotClock(double fixed_image_ms = 0.0) : fixed_image_ms_(fixed_image_ms) {}

    // Returns the robot time in seconds.
    double now() const { return t_; }
    // Adds `seconds` (a move, a head turn, a wait); negative values are ignored.
    void advance(double seconds) {
        if (seconds > 0)
            t_ += seconds;
    }
    // Charges one processed image: `measured_ms`, or the fixed time when one is set. Returns
    // the seconds charged.
    double chargeImage(double measured_ms) {
        const double s = 1e-3 * (fixed_image_ms_ > 0 ? fixed_image_ms_ : measured_ms);
        advance(s);
        return s > 0 ? s : 0.0;
    }

  private:
    double t_ = 0.0;
    double fixed_image_ms_ = 0.0;
};

} // namespace waymark
