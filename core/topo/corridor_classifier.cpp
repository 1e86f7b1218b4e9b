#include "topo/corridor_classifier.hpp"

#include <algorithm>

namespace waymark {

namespace {

constexpr int kFeatures = 3; // M

// The value feature i of type y takes: bit 2 left, bit 1 front, bit 0 right.
int featureOf(CorridorType y, int i) {
    return (y >> (kFeatures - 1 - i)) & 1;
}

} // namespace

double observationLikelihood(const FeatureVector& x, CorridorType y) {
    int confident = 0;
    for (int i = 0; i < kFeatures; ++i) {
        if (x[static_cast<size_t>(i)] < 0)
            continue;
        if (x[static_cast<size_t>(i)] != featureOf(y, i))
            return 0.0; // conflicted
        ++confident;
    }
    // Eq. 3/4: the two extreme cases share p = 1/(2^(M+1)-2), the 2^M-2 partial ones 2p each, so
    // that the likelihoods of the vectors agreeing with y sum to 1.
    constexpr double kExtreme = 1.0 / ((1 << (kFeatures + 1)) - 2);
    constexpr double kPartial = 1.0 / ((1 << kFeatures) - 1);
    return confident == 0 || confident == kFeatures ? kExtreme : kPartial;
}

double classPrior(CorridorType y) {
    return y == 0 ? 1.0 / 15.0 : 2.0 / 15.0;
}

void ProgressiveClassifier::reset() {
    for (int y = 0; y < 8; ++y)
        posterior_[static_cast<size_t>(y)] = classPrior(y);
    observations_ = 0;
}

bool ProgressiveClassifier::add(const FeatureVector& x) {
    // Eq. 2 recursively: the normalised posterior so far times P(x | y), normalised again.
    std::array<double, 8> next{};
    double sum = 0.0;
    for (int y = 0; y < 8; ++y) {
        next[static_cast<size_t>(y)] =
            posterior_[static_cast<size_t>(y)] * observationLikelihood(x, y);
        sum += next[static_cast<size_t>(y)];
    }
    bool consistent = true;
    if (sum <= 0.0) {
        consistent = false;
        reset();
        for (int y = 0; y < 8; ++y) {
            next[static_cast<size_t>(y)] =
                posterior_[static_cast<size_t>(y)] * observationLikelihood(x, y);
            sum += next[static_cast<size_t>(y)];
        }
    }
    for (int y = 0; y < 8; ++y)
        posterior_[static_cast<size_t>(y)] = next[static_cast<size_t>(y)] / sum;
    ++observations_;
    return consistent;
}

CorridorType ProgressiveClassifier::best() const {
    return static_cast<CorridorType>(std::max_element(posterior_.begin(), posterior_.end()) -
                                     posterior_.begin());
}

double ProgressiveClassifier::maxPosterior() const {
    return *std::max_element(posterior_.begin(), posterior_.end());
}

std::optional<CorridorType> ProgressiveClassifier::decided() const {
    const auto nonZero =
        std::count_if(posterior_.begin(), posterior_.end(), [](double p) { return p > 0.0; });
    if (nonZero != 1)
        return std::nullopt;
    return best();
}

} // namespace waymark
