package io.github.cnl.core;

/** The mutable counters behind {@link LearnerStatistics}. */
final class Counters {
    long created;
    long destroyed;
    long extensions;
    long good;
    long bad;
    long endogenousProposed;
    long endogenousKept;
    long neighborhoodSizeSum;
    long failedFits;

    LearnerStatistics toStatistics(long cycles, int alive) {
        return new LearnerStatistics(cycles, alive, created, destroyed, extensions, good, bad, endogenousProposed,
                endogenousKept, neighborhoodSizeSum, failedFits);
    }

    void restore(LearnerStatistics s) {
        created = s.contextsCreated();
        destroyed = s.contextsDestroyed();
        extensions = s.extensions();
        good = s.goodPredictions();
        bad = s.badPredictions();
        endogenousProposed = s.endogenousProposed();
        endogenousKept = s.endogenousKept();
        neighborhoodSizeSum = s.neighborhoodSizeSum();
        failedFits = s.failedFits();
    }
}
