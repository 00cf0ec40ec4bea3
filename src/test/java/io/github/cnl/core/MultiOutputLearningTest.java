package io.github.cnl.core;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;
import java.util.function.Consumer;
import org.junit.jupiter.api.Test;

/** A learner of several outputs on streams of situations: what it learns, and what it refuses. */
class MultiOutputLearningTest {

    /** Two outputs of four inputs on [0, 1]^4, each curved. */
    private static double[] twoOutputs(double[] x) {
        return new double[] {Math.sin(Math.PI * x[0]) + x[1] * x[2], x[3] * x[3] - 0.5 * x[0] + Math.cos(2 * x[1])};
    }

    private static double[] point(SeededRandom random, int n) {
        double[] x = new double[n];
        for (int i = 0; i < n; i++) {
            x[i] = random.nextDouble();
        }
        return x;
    }

    private static ContextLearner learnt(int situations, long seed) {
        ContextLearner learner = new ContextLearner(LearnerConfig.builder().perceptions(4).outputs(2)
                .errorMargin(0.05).precisionRange(0.1).neighborhoodMultiplier(2).seed(seed).build());
        SeededRandom random = new SeededRandom(seed + 1);
        for (int k = 0; k < situations; k++) {
            double[] x = point(random, 4);
            learner.learn(x, twoOutputs(x));
        }
        return learner;
    }

    @Test
    void twoOutputsOfFourInputs_areLearntWellBelowPredictingTheMean() {
        ContextLearner learner = learnt(2000, 4242);
        SeededRandom queries = new SeededRandom(77);
        int count = 500;
        double[][] xs = new double[count][];
        double[] mean = new double[2];
        for (int q = 0; q < count; q++) {
            xs[q] = point(queries, 4);
            double[] y = twoOutputs(xs[q]);
            for (int k = 0; k < 2; k++) {
                mean[k] += y[k] / count;
            }
        }
        double[] learnt = new double[2];
        double[] baseline = new double[2];
        for (double[] x : xs) {
            double[] truth = twoOutputs(x);
            double[] predicted = learner.predictAll(x);
            for (int k = 0; k < 2; k++) {
                learnt[k] += square(predicted[k] - truth[k]);
                baseline[k] += square(mean[k] - truth[k]);
            }
        }
        for (int k = 0; k < 2; k++) {
            double ratio = Math.sqrt(learnt[k] / baseline[k]);
            assertTrue(ratio < 0.5, "output " + k + ": RMSE " + ratio + " of predicting the mean");
        }
        LearnerStatistics s = learner.statistics();
        assertTrue(s.goodPredictions() > 0 && s.badPredictions() > 0 && s.extensions() > 0 && s.endogenousKept() > 0,
                "every rule took part: " + s);
    }

    @Test
    void exploit_subsetOfPerceptions_predictsBothOutputsAtTheCompletedVector() {
        ContextLearner learner = learnt(1000, 515);
        SeededRandom queries = new SeededRandom(78);
        int count = 200;
        double[][] truths = new double[count][];
        double[][] answers = new double[count][];
        double[] mean = new double[2];
        for (int q = 0; q < count; q++) {
            double[] given = {queries.nextDouble(), queries.nextDouble()};
            Exploitation e = learner.exploit(new int[] {0, 1}, given);
            double[] completed = e.perceptions();
            assertEquals(given[0], completed[0]);
            assertEquals(given[1], completed[1]);
            ContextSnapshot answer = HandBuilt.byId(learner, e.contextId());
            assertEquals(answer.center(2), completed[2]);
            assertEquals(answer.center(3), completed[3]);
            assertArrayEquals(answer.predictAll(completed), e.predictions());
            answers[q] = e.predictions();
            truths[q] = twoOutputs(completed);
            for (int k = 0; k < 2; k++) {
                mean[k] += truths[q][k] / count;
            }
        }
        for (int k = 0; k < 2; k++) {
            double learnt = 0;
            double baseline = 0;
            for (int q = 0; q < count; q++) {
                learnt += square(answers[q][k] - truths[q][k]);
                baseline += square(mean[k] - truths[q][k]);
            }
            assertTrue(learnt < 0.1 * baseline, "output " + k + ": the answers hold at the completed vectors: "
                    + learnt + " against " + baseline + " for the mean");
        }
    }

    /** Two copies of one output, with the same margin, learn exactly what one output does. */
    @Test
    void twoCopiesOfOneOutput_learnBitForBitWhatOneOutputLearns() {
        LearnerConfig one = LearnerConfig.builder().perceptions(2).errorMargin(1).precisionRange(0.05)
                .neighborhoodMultiplier(4).seed(31).build();
        ContextLearner single = new ContextLearner(one);
        ContextLearner twice = new ContextLearner(one.toBuilder().outputs(2).build());
        SeededRandom random = new SeededRandom(32);
        for (int k = 0; k < 1500; k++) {
            double[] x = {10 * random.nextDouble(), 10 * random.nextDouble()};
            double y = 3 * Math.sin(x[0]) + x[1];
            single.learn(x, y);
            twice.learn(x, new double[] {y, y});
        }
        List<ContextSnapshot> a = single.snapshot().contexts();
        List<ContextSnapshot> b = twice.snapshot().contexts();
        assertEquals(a.size(), b.size());
        for (int c = 0; c < a.size(); c++) {
            assertEquals(a.get(c).id(), b.get(c).id());
            assertArrayEquals(a.get(c).start(), b.get(c).start());
            assertArrayEquals(a.get(c).end(), b.get(c).end());
            assertEquals(a.get(c).confidence(), b.get(c).confidence());
            assertArrayEquals(a.get(c).coefficients(), b.get(c).coefficients(0));
            assertArrayEquals(a.get(c).coefficients(), b.get(c).coefficients(1));
        }
        assertArrayEquals(single.exportState().randomState(), twice.exportState().randomState());
        LearnerStatistics s = single.statistics();
        assertTrue(s.extensions() > 0 && s.badPredictions() > 0 && s.endogenousKept() > 0, s.toString());
        assertEquals(s.goodPredictions(), twice.statistics().goodPredictions());
        assertEquals(s.endogenousKept(), twice.statistics().endogenousKept());
        assertEquals(2 * s.failedFits(), twice.statistics().failedFits());
    }

    private static void assertRefusedUnchanged(ContextLearner learner, Class<? extends RuntimeException> type,
            String mention, Consumer<ContextLearner> call) {
        LearnerState before = learner.exportState();
        RuntimeException e = assertThrows(type, () -> call.accept(learner));
        assertTrue(e.getMessage().contains(mention), e.getMessage());
        LearnerState after = learner.exportState();
        assertEquals(before.contexts(), after.contexts());
        assertEquals(before.statistics(), after.statistics());
        assertArrayEquals(before.randomState(), after.randomState());
        assertArrayEquals(before.outputMin(), after.outputMin());
        assertArrayEquals(before.outputMax(), after.outputMax());
        assertArrayEquals(before.perceptionMin(), after.perceptionMin());
    }

    @Test
    void badOracle_isRefusedAndLeavesTheLearnerUnchanged() {
        ContextLearner learner = learnt(50, 9);
        double[] x = {0.5, 0.5, 0.5, 0.5};
        assertRefusedUnchanged(learner, IllegalArgumentException.class, "expected 2 oracle values, got 3",
                l -> l.learn(x, new double[] {1, 2, 3}));
        assertRefusedUnchanged(learner, IllegalArgumentException.class, "expected 2 oracle values, got 1",
                l -> l.learn(x, new double[] {1}));
        assertRefusedUnchanged(learner, IllegalArgumentException.class, "oracle 1 is NaN",
                l -> l.learn(x, new double[] {1, Double.NaN}));
        assertRefusedUnchanged(learner, IllegalArgumentException.class, "oracle 0 is Infinity",
                l -> l.learn(x, new double[] {Double.POSITIVE_INFINITY, 0}));
        assertRefusedUnchanged(learner, IllegalArgumentException.class, "oracle must not be null",
                l -> l.learn(x, (double[]) null));
        assertRefusedUnchanged(learner, IllegalArgumentException.class, "perception 2 is NaN",
                l -> l.learn(new double[] {0, 0, Double.NaN, 0}, new double[] {1, 2}));
    }

    @Test
    void singleOutputCalls_onTwoOutputs_nameTheRightCall() {
        ContextLearner learner = learnt(50, 9);
        double[] x = {0.5, 0.5, 0.5, 0.5};
        assertRefusedUnchanged(learner, IllegalStateException.class, "learn(double[] perceptions, double[] oracle)",
                l -> l.learn(x, 1.0));
        assertRefusedUnchanged(learner, IllegalStateException.class, "predictAll", l -> l.predict(x));
        Exploitation e = learner.exploitFull(x);
        IllegalStateException one = assertThrows(IllegalStateException.class, e::prediction);
        assertTrue(one.getMessage().contains("prediction(int output)"), one.getMessage());
        IllegalArgumentException index = assertThrows(IllegalArgumentException.class, () -> e.prediction(2));
        assertEquals("output must be in [0, 2), got 2", index.getMessage());
        assertThrows(IllegalStateException.class, () -> learner.snapshot().contexts().get(0).coefficients());
        assertThrows(IllegalStateException.class, () -> learner.exportState().oracleMin());
        assertThrows(IllegalStateException.class, () -> learner.config().errorMargin());
    }

    @Test
    void oneOutput_refusesAnOracleVectorOfAnotherLength() {
        ContextLearner learner = new ContextLearner(LearnerConfig.builder().perceptions(1).seed(2).build());
        learner.learn(new double[] {1}, new double[] {2});
        assertEquals(2, learner.predict(new double[] {1}), 1e-9);
        assertRefusedUnchanged(learner, IllegalArgumentException.class, "expected 1 oracle value, got 2",
                l -> l.learn(new double[] {1}, new double[] {2, 3}));
    }

    private static double square(double v) {
        return v * v;
    }
}
