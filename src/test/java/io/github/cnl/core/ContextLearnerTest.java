package io.github.cnl.core;

import io.github.cnl.persist.LearnerFile;
import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;
import org.junit.jupiter.api.Nested;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.function.Executable;

class ContextLearnerTest {

    private static LearnerConfig config(double kN, long seed) {
        return LearnerConfig.builder().perceptions(3).errorMargin(0.05).precisionRange(0.05)
                .neighborhoodMultiplier(kN).seed(seed).build();
    }

    private static double f(double[] p) {
        return Math.sin(3 * p[0]) + p[1] * p[2];
    }

    private static double[] point(SeededRandom random) {
        return new double[] {random.nextDouble(), random.nextDouble(), random.nextDouble()};
    }

    private static void learn(ContextLearner learner, long streamSeed, int count) {
        SeededRandom random = new SeededRandom(streamSeed);
        for (int k = 0; k < count; k++) {
            double[] p = point(random);
            learner.learn(p, f(p));
        }
    }

    @Nested
    class Determinism {
        @Test
        void sameSeedAndInputs_giveBitIdenticalSnapshotsAndPredictions() {
            ContextLearner a = new ContextLearner(config(4, 9));
            ContextLearner b = new ContextLearner(config(4, 9));
            learn(a, 1, 1500);
            learn(b, 1, 1500);
            assertEquals(a.snapshot(), b.snapshot());
            SeededRandom probe = new SeededRandom(5);
            for (int k = 0; k < 100; k++) {
                double[] p = point(probe);
                assertEquals(Double.doubleToLongBits(a.predict(p)), Double.doubleToLongBits(b.predict(p)));
                assertEquals(a.exploit(new int[] {0}, new double[] {p[0]}),
                        b.exploit(new int[] {0}, new double[] {p[0]}));
            }
        }

        @Test
        void differentSeeds_drawDifferentEndogenousSituations() {
            ContextLearner a = new ContextLearner(config(4, 9));
            ContextLearner b = new ContextLearner(config(4, 10));
            learn(a, 1, 800);
            learn(b, 1, 800);
            assertTrue(a.statistics().endogenousProposed() > 0);
            assertNotEquals(a.snapshot(), b.snapshot());
        }

        @Test
        void savedAndLoaded_continuesExactly(@org.junit.jupiter.api.io.TempDir java.nio.file.Path dir)
                throws java.io.IOException {
            ContextLearner whole = new ContextLearner(config(4, 9));
            learn(whole, 1, 400);
            java.nio.file.Path file = dir.resolve("learner.json");
            LearnerFile.save(whole, file);
            ContextLearner loaded = LearnerFile.load(file);
            learn(whole, 2, 400);
            learn(loaded, 2, 400);
            assertEquals(whole.snapshot(), loaded.snapshot());
        }

        @Test
        void exportedState_continuesExactly() {
            ContextLearner whole = new ContextLearner(config(4, 9));
            learn(whole, 1, 600);
            ContextLearner restored = ContextLearner.fromState(whole.exportState());
            assertEquals(whole.snapshot(), restored.snapshot());
            learn(whole, 2, 600);
            learn(restored, 2, 600);
            assertEquals(whole.snapshot(), restored.snapshot());
        }
    }

    @Nested
    class BadInput {
        private final ContextLearner learner = new ContextLearner(config(4, 9));

        private void assertRejectedAndUnchanged(Class<? extends RuntimeException> type, String mention,
                Executable call) {
            LearnerSnapshot before = learner.snapshot();
            long[] randomBefore = learner.exportState().randomState();
            RuntimeException e = assertThrows(type, call);
            assertTrue(e.getMessage().contains(mention), "message '" + e.getMessage() + "' mentions " + mention);
            assertEquals(before, learner.snapshot());
            assertArrayEquals(randomBefore, learner.exportState().randomState());
        }

        @Test
        void beforeAnySituation_predictAndExploitAreRefused() {
            assertRejectedAndUnchanged(IllegalStateException.class, "no context",
                    () -> learner.predict(new double[] {0, 0, 0}));
            assertRejectedAndUnchanged(IllegalStateException.class, "no context",
                    () -> learner.exploit(new int[] {0}, new double[] {0}));
        }

        @Test
        void malformedSituations_areRefusedAndChangeNothing() {
            learn(learner, 1, 300);
            assertRejectedAndUnchanged(IllegalArgumentException.class, "expected 3 perceptions, got 2",
                    () -> learner.learn(new double[] {0, 0}, 1));
            assertRejectedAndUnchanged(IllegalArgumentException.class, "perception 1 is NaN",
                    () -> learner.learn(new double[] {0, Double.NaN, 0}, 1));
            assertRejectedAndUnchanged(IllegalArgumentException.class, "perception 2 is Infinity",
                    () -> learner.learn(new double[] {0, 0, Double.POSITIVE_INFINITY}, 1));
            assertRejectedAndUnchanged(IllegalArgumentException.class, "oracle is NaN",
                    () -> learner.learn(new double[] {0, 0, 0}, Double.NaN));
            assertRejectedAndUnchanged(IllegalArgumentException.class, "perceptions must not be null",
                    () -> learner.learn(null, 0));
            assertRejectedAndUnchanged(IllegalArgumentException.class, "expected 3 perceptions",
                    () -> learner.predict(new double[] {1}));
        }

        @Test
        void malformedExploitations_areRefusedAndChangeNothing() {
            learn(learner, 1, 300);
            assertRejectedAndUnchanged(IllegalArgumentException.class, "out of range [0, 3)",
                    () -> learner.exploit(new int[] {3}, new double[] {0}));
            assertRejectedAndUnchanged(IllegalArgumentException.class, "out of range [0, 3)",
                    () -> learner.exploit(new int[] {-1}, new double[] {0}));
            assertRejectedAndUnchanged(IllegalArgumentException.class, "twice",
                    () -> learner.exploit(new int[] {1, 1}, new double[] {0, 0}));
            assertRejectedAndUnchanged(IllegalArgumentException.class, "same length",
                    () -> learner.exploit(new int[] {0, 1}, new double[] {0}));
            assertRejectedAndUnchanged(IllegalArgumentException.class, "at least one",
                    () -> learner.exploit(new int[] {}, new double[] {}));
            assertRejectedAndUnchanged(IllegalArgumentException.class, "givenValues[0] is NaN",
                    () -> learner.exploit(new int[] {0}, new double[] {Double.NaN}));
        }

        @Test
        void rejectedCalls_leaveTheFutureAsIfTheyHadNeverHappened() {
            ContextLearner untouched = new ContextLearner(config(4, 9));
            learn(learner, 1, 200);
            learn(untouched, 1, 200);
            assertThrows(IllegalArgumentException.class, () -> learner.learn(new double[] {0, 0, Double.NaN}, 1));
            assertThrows(IllegalArgumentException.class, () -> learner.exploit(new int[] {5}, new double[] {0}));
            learn(learner, 2, 200);
            learn(untouched, 2, 200);
            assertEquals(untouched.snapshot(), learner.snapshot());
        }
    }

    @Test
    void statistics_agreeWithTheSnapshot() {
        ContextLearner learner = new ContextLearner(config(4, 9));
        learn(learner, 1, 1000);
        LearnerStatistics s = learner.statistics();
        List<ContextSnapshot> contexts = learner.snapshot().contexts();
        assertEquals(1000, s.learningCycles());
        assertEquals(contexts.size(), s.contextsAlive());
        assertEquals(s.contextsCreated() - s.contextsDestroyed(), s.contextsAlive());
        assertTrue(s.endogenousKept() <= s.endogenousProposed());
        for (int k = 1; k < contexts.size(); k++) {
            assertTrue(contexts.get(k - 1).id() < contexts.get(k).id(), "creation order");
        }
    }
}
