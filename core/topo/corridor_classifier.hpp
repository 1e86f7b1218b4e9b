#pragma once

#include "topo/corridor_types.hpp"

#include <array>
#include <optional>

namespace waymark {

// Eq. 4 with M = 3 features: P(x | y) is 1/14 for the fully unconfident vector (-1,-1,-1) and for
// the fully confident vector of y, 1/7 for a partly confident vector agreeing with y on its
// confident features, 0 when any confident feature conflicts with y.
double observationLikelihood(const FeatureVector& x, CorridorType y);

// The prior P(y) (§II-B): a dead end (Y0) 1/15, every other type 2/15.
double classPrior(CorridorType y);

// The progressive Bayesian classifier of eq. 2: the posterior over Y0..Y7 after the observations
// added since the last reset.
class ProgressiveClassifier {
  public:
    ProgressiveClassifier() { reset(); }

    // Back to the priors with no observation (on turns, when a new corridor begins).
    void reset();
    // Fuses one observation by eq. 2. When it conflicts with every class still possible the
    // posterior would be 0/0: it restarts from the priors and this observation alone and returns
    // false (the robot has moved on to another corridor type); otherwise returns true.
    bool add(const FeatureVector& x);
    // The posterior P(Y_i | X_1..X_k), summing to 1.
    const std::array<double, 8>& posterior() const { return posterior_; }
    // The number of observations fused since the last reset or restart.
    int observations() const { return observations_; }
    // The most probable class (the lowest index on ties).
    CorridorType best() const;
    // Its posterior.
    double maxPosterior() const;
    // The class whose posterior is 1, every other class being exactly 0; nothing before that.
    std::optional<CorridorType> decided() const;

  private:
    std::array<double, 8> posterior_{};
    int observations_ = 0;
};

} // namespace waymark
