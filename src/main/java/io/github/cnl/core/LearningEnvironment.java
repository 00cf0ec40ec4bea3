package io.github.cnl.core;

import io.github.cnl.amas.Environment;

/**
 * What the context agents of a {@link ContextLearner} perceive in a learning cycle: the current
 * exogenous learning situation {@code (P, O)}, O holding one value per output, and the learner's
 * random generator.
 */
final class LearningEnvironment extends Environment {

    private double[] perceptions;
    private double[] oracle;

    LearningEnvironment(SeededRandom random) {
        super(random);
    }

    void present(double[] p, double[] o) {
        this.perceptions = p;
        this.oracle = o;
    }

    /** @return the perceptions of the current situation (not to be modified) */
    double[] perceptions() {
        return perceptions;
    }

    /** @return the oracle values of the current situation, one per output (not to be modified) */
    double[] oracle() {
        return oracle;
    }

    SeededRandom seededRandom() {
        return (SeededRandom) random();
    }
}
