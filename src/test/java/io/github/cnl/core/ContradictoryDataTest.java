package io.github.cnl.core;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Test;

/** The same perceptions with oracles that contradict each other do not grow the population. */
class ContradictoryDataTest {

    @Test
    void oneSituationRepeatedWithContradictoryOracles_keepsOneContext() {
        ContextLearner learner = new ContextLearner(LearnerConfig.builder().perceptions(3).errorMargin(0.1)
                .seed(71).build());
        double[] p = {0.3, -1.7, 12.5};
        SeededRandom r = new SeededRandom(8);
        for (int t = 1; t <= 100_000; t++) {
            learner.learn(p, 10 * r.nextDouble());
            if (t % 1000 == 0) {
                assertTrue(learner.statistics().contextsAlive() <= 2,
                        learner.statistics().contextsAlive() + " contexts after " + t + " cycles");
            }
        }
        LearnerStatistics s = learner.statistics();
        assertTrue(s.contextsCreated() <= 2, s.toString());
        assertTrue(s.badPredictions() > 50_000, "the oracles do contradict each other: " + s);
        double y = learner.predict(p);
        assertTrue(y > 3 && y < 7, "the context averages what it absorbed: " + y);
    }

    @Test
    void afewRepeatedPointsAmongFreshOnes_keepThePopulationBounded() {
        ContextLearner learner = new ContextLearner(LearnerConfig.builder().perceptions(2).errorMargin(0.05)
                .precisionRange(0.05).seed(72).build());
        SeededRandom r = new SeededRandom(9);
        double[][] repeated = {{0.25, 0.5}, {0.75, 0.1}, {0.5, 0.9}};
        int fresh = 0;
        int populationAfterFresh = 0;
        for (int t = 0; t < 40_000; t++) {
            if (t % 10 == 0) {
                double a = r.nextDouble();
                double b = r.nextDouble();
                learner.learn(new double[] {a, b}, a + b);
                fresh++;
            } else {
                learner.learn(repeated[t % 3], r.nextDouble());
            }
            if (t == 4_000) {
                populationAfterFresh = learner.statistics().contextsAlive();
            }
        }
        int alive = learner.statistics().contextsAlive();
        assertTrue(alive <= populationAfterFresh + 200,
                alive + " contexts, " + populationAfterFresh + " after 4 000 cycles, " + fresh + " fresh situations");
        assertEquals(alive, learner.statistics().contextsCreated() - learner.statistics().contextsDestroyed());
    }
}
