package io.github.cnl.core;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertSame;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;

/** A listener that throws, or calls back, cannot leave a half-done cycle. */
class ListenerSafetyTest {

    private static LearnerConfig config() {
        return LearnerConfig.builder().perceptions(2).precisionRange(0.1).errorMargin(0.05).seed(41).build();
    }

    private static double[][] stream(int count) {
        SeededRandom r = new SeededRandom(1234);
        double[][] xy = new double[count][];
        for (int t = 0; t < count; t++) {
            double a = r.nextDouble() * (1 + t / 200.0);
            double b = r.nextDouble();
            xy[t] = new double[] {a, b, Math.sin(6 * a) * b};
        }
        return xy;
    }

    /** Throws from every kind of event the issue names, every time. */
    private static final class Thrower implements LearnerListener {
        private final RuntimeException created = new IllegalStateException("created");
        int thrown;

        @Override
        public void onContextCreated(ContextSnapshot context) {
            thrown++;
            throw created;
        }

        @Override
        public void onContextDestroyed(long contextId) {
            thrown++;
            throw new IllegalStateException("destroyed");
        }

        @Override
        public void onEndogenousSituations(long bestId, int proposed, int kept) {
            thrown++;
            throw new IllegalStateException("endogenous");
        }
    }

    @Test
    void aThrowingListener_leavesTheLearnerAsIfItHadNotBeenThere() {
        ContextLearner quiet = new ContextLearner(config());
        ContextLearner noisy = new ContextLearner(config());
        Thrower thrower = new Thrower();
        List<String> heard = new ArrayList<>();
        noisy.addListener(thrower);
        noisy.addListener(new LearnerListener() {
            @Override
            public void onCycleEnd(long cycle) {
                heard.add("end " + cycle);
            }
        });
        int failures = 0;
        long cycle = 0;
        for (double[] s : stream(3000)) {
            quiet.learn(new double[] {s[0], s[1]}, s[2]);
            try {
                noisy.learn(new double[] {s[0], s[1]}, s[2]);
            } catch (IllegalStateException e) {
                failures++;
            }
            cycle++;
            assertEquals(cycle, noisy.statistics().learningCycles());
            assertEquals("end " + cycle, heard.get(heard.size() - 1), "every listener still hears every cycle");
        }
        assertTrue(failures > 100 && thrower.thrown >= failures, failures + " failures");
        assertTrue(noisy.statistics().contextsDestroyed() > 0, "the stream exercises destructions");
        assertEquals(quiet.snapshot(), noisy.snapshot());
        LearnerStatistics s = noisy.statistics();
        assertEquals(s.contextsAlive(), s.contextsCreated() - s.contextsDestroyed());
        assertEquals(quiet.predict(new double[] {0.3, 0.7}), noisy.predict(new double[] {0.3, 0.7}));
    }

    @Test
    void theFirstExceptionPropagates_afterEveryListenerHeardTheCycle() {
        ContextLearner learner = new ContextLearner(config());
        Thrower thrower = new Thrower();
        List<Long> created = new ArrayList<>();
        learner.addListener(thrower);
        learner.addListener(new LearnerListener() {
            @Override
            public void onContextCreated(ContextSnapshot context) {
                created.add(context.id());
            }
        });
        RuntimeException e = assertThrows(IllegalStateException.class, () -> learner.learn(new double[] {0, 0}, 1));
        assertSame(thrower.created, e);
        assertEquals(List.of(0L), created);
        assertEquals(1, learner.statistics().contextsAlive());
        assertEquals(1, learner.snapshot().contexts().size());
    }

    @Test
    void learnFromAListener_isRefused_andTheOuterCycleCompletes() {
        ContextLearner learner = new ContextLearner(config());
        List<IllegalStateException> refused = new ArrayList<>();
        List<Double> predicted = new ArrayList<>();
        learner.addListener(new LearnerListener() {
            @Override
            public void onCycleEnd(long cycle) {
                try {
                    learner.learn(new double[] {0.5, 0.5}, 3);
                } catch (IllegalStateException e) {
                    refused.add(e);
                }
                predicted.add(learner.predict(new double[] {0.1, 0.1}));
            }
        });
        learner.learn(new double[] {0.1, 0.1}, 2);
        assertEquals(1, refused.size());
        assertTrue(refused.get(0).getMessage().contains("listener"), refused.get(0).getMessage());
        assertEquals(1, learner.statistics().learningCycles());
        assertEquals(List.of(2.0), predicted);
        learner.learn(new double[] {0.2, 0.1}, 2);
        assertEquals(2, learner.statistics().learningCycles());
    }
}
