package io.github.cnl.persist;

import io.github.cnl.core.ContextLearner;
import io.github.cnl.core.SeededRandom;

/**
 * A reproducible stream of learning situations of f(x, y, z) = sin(x) + 0.5 y - 0.3 z on [0, 3]^3,
 * for the persistence tests.
 */
final class Situations {

    static final int PERCEPTIONS = 3;

    private final SeededRandom random;

    Situations(long seed) {
        this.random = new SeededRandom(seed);
    }

    static double f(double[] p) {
        return Math.sin(p[0]) + 0.5 * p[1] - 0.3 * p[2];
    }

    double[] nextPoint() {
        double[] p = new double[PERCEPTIONS];
        for (int i = 0; i < PERCEPTIONS; i++) {
            p[i] = 3 * random.nextDouble();
        }
        return p;
    }

    /** Teaches {@code count} situations of f to a learner. */
    void teach(ContextLearner learner, int count) {
        for (int k = 0; k < count; k++) {
            double[] p = nextPoint();
            learner.learn(p, f(p));
        }
    }
}
