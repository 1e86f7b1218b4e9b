// Eq. 2-4 on hand-worked cases.
#include "topo/corridor_classifier.hpp"

#include <gtest/gtest.h>

#include <numeric>

using namespace waymark;

TEST(CorridorClassifier, PriorsFavourEveryTypeOverTheDeadEnd) {
    EXPECT_DOUBLE_EQ(classPrior(0), 1.0 / 15.0);
    double sum = classPrior(0);
    for (int y = 1; y < 8; ++y) {
        EXPECT_DOUBLE_EQ(classPrior(y), 2.0 / 15.0);
        sum += classPrior(y);
    }
    EXPECT_NEAR(sum, 1.0, 1e-15);
    ProgressiveClassifier c;
    EXPECT_EQ(c.observations(), 0);
    EXPECT_DOUBLE_EQ(c.maxPosterior(), 2.0 / 15.0); // the paper's default maximum (Fig. 11)
    EXPECT_FALSE(c.decided());
}

TEST(CorridorClassifier, LikelihoodsOfEquation4) {
    EXPECT_DOUBLE_EQ(observationLikelihood({-1, -1, -1}, 5), 1.0 / 14.0); // fully unconfident
    EXPECT_DOUBLE_EQ(observationLikelihood({1, 0, 1}, 5), 1.0 / 14.0);    // fully confident
    EXPECT_DOUBLE_EQ(observationLikelihood({1, -1, -1}, 5), 1.0 / 7.0);   // partly confident
    EXPECT_DOUBLE_EQ(observationLikelihood({1, 0, -1}, 5), 1.0 / 7.0);
    EXPECT_DOUBLE_EQ(observationLikelihood({0, -1, -1}, 5), 0.0); // conflicted: Y5 has a left
    EXPECT_DOUBLE_EQ(observationLikelihood({1, 1, 1}, 5), 0.0);
    // For every class the likelihoods of the 27 vectors sum to 1.
    for (int y = 0; y < 8; ++y) {
        double sum = 0.0;
        for (int a = -1; a <= 1; ++a)
            for (int b = -1; b <= 1; ++b)
                for (int c = -1; c <= 1; ++c)
                    sum += observationLikelihood({a, b, c}, y);
        EXPECT_NEAR(sum, 1.0, 1e-15) << corridorTypeName(y);
    }
}

TEST(CorridorClassifier, OneLeftOutletObservation) {
    // (1,-1,-1): P(x|y) = 1/7 for Y4..Y7, 0 otherwise; priors 2/15 each, so each gets
    // (2/15 * 1/7) / (4 * 2/15 * 1/7) = 1/4.
    ProgressiveClassifier c;
    EXPECT_TRUE(c.add({1, -1, -1}));
    for (int y = 0; y < 4; ++y)
        EXPECT_EQ(c.posterior()[y], 0.0) << y;
    for (int y = 4; y < 8; ++y)
        EXPECT_DOUBLE_EQ(c.posterior()[y], 0.25) << y;
    EXPECT_EQ(c.best(), 4);
    EXPECT_FALSE(c.decided());
}

TEST(CorridorClassifier, NoLeftOutletWeighsTheDeadEndPrior) {
    // (0,-1,-1): Y0..Y3 match with 1/7; priors 1/15, 2/15, 2/15, 2/15 -> 1/7, 2/7, 2/7, 2/7.
    ProgressiveClassifier c;
    c.add({0, -1, -1});
    EXPECT_DOUBLE_EQ(c.posterior()[0], 1.0 / 7.0);
    for (int y = 1; y < 4; ++y)
        EXPECT_DOUBLE_EQ(c.posterior()[y], 2.0 / 7.0);
    EXPECT_EQ(c.posterior()[4], 0.0); // conflicting: exactly 0
    EXPECT_DOUBLE_EQ(std::accumulate(c.posterior().begin(), c.posterior().end(), 0.0), 1.0);
}

TEST(CorridorClassifier, UnconfidentObservationChangesNothing) {
    ProgressiveClassifier c;
    c.add({1, -1, -1});
    const auto before = c.posterior();
    EXPECT_TRUE(c.add({-1, -1, -1}));
    EXPECT_EQ(c.posterior(), before);
    EXPECT_EQ(c.observations(), 2);
}

TEST(CorridorClassifier, PartialObservationsReachOneOnlyWhenEveryFeatureIsSeen) {
    ProgressiveClassifier c;
    c.add({1, -1, -1}); // Y4..Y7
    EXPECT_DOUBLE_EQ(c.maxPosterior(), 0.25);
    c.add({-1, 0, -1}); // Y4, Y5
    EXPECT_DOUBLE_EQ(c.posterior()[4], 0.5);
    EXPECT_DOUBLE_EQ(c.posterior()[5], 0.5);
    EXPECT_FALSE(c.decided());
    c.add({1, 0, -1}); // still only left and front seen
    EXPECT_FALSE(c.decided());
    EXPECT_LT(c.maxPosterior(), 1.0);
    c.add({-1, -1, 1}); // the right outlet: Y5
    ASSERT_TRUE(c.decided());
    EXPECT_EQ(*c.decided(), 5);
    EXPECT_EQ(c.posterior()[5], 1.0);
    EXPECT_EQ(c.observations(), 4);
}

TEST(CorridorClassifier, OneFullyConfidentObservationDecides) {
    ProgressiveClassifier c;
    c.add({0, 1, 0});
    ASSERT_TRUE(c.decided());
    EXPECT_EQ(*c.decided(), 2);
}

TEST(CorridorClassifier, TotalConflictRestartsFromTheObservation) {
    ProgressiveClassifier c;
    c.add({0, 1, 0}); // Y2 decided
    c.add({0, -1, 0});
    EXPECT_EQ(*c.decided(), 2);
    // A left outlet ahead: no class still possible (only Y2) allows it.
    EXPECT_FALSE(c.add({1, -1, -1}));
    EXPECT_EQ(c.observations(), 1);
    for (int y = 4; y < 8; ++y)
        EXPECT_DOUBLE_EQ(c.posterior()[y], 0.25);
    c.reset();
    EXPECT_EQ(c.observations(), 0);
    EXPECT_DOUBLE_EQ(c.posterior()[0], 1.0 / 15.0);
}

TEST(CorridorClassifier, TypeNames) {
    EXPECT_EQ(corridorTypeName(0), "Y0");
    EXPECT_EQ(corridorTypeName(7), "Y7");
    EXPECT_EQ(corridorType(true, false, true), 5);
}
