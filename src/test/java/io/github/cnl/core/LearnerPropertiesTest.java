package io.github.cnl.core;

import java.util.ArrayList;
import java.util.HashMap;
import java.util.HashSet;
import java.util.List;
import java.util.Map;
import java.util.Set;
import net.jqwik.api.Arbitraries;
import net.jqwik.api.Arbitrary;
import net.jqwik.api.ForAll;
import net.jqwik.api.Property;
import net.jqwik.api.Provide;
import net.jqwik.api.Combinators;
import org.junit.jupiter.api.Assertions;

/**
 * Invariants of the learning rules that hold for every stream of situations: generated here as a
 * learner configuration and a seeded stream of a random smooth function on [0, 10]^2, whose first two
 * situations are the corners so that the scales never change afterwards.
 */
class LearnerPropertiesTest {

    record Setup(double kN, double rho, double epsilon, long seed, int situations) {
    }

    @Provide
    Arbitrary<Setup> setups() {
        return Combinators.combine(
                Arbitraries.of(0.0, 1.0, 3.0),
                Arbitraries.of(0.02, 0.05, 0.2),
                Arbitraries.of(0.05, 0.3),
                Arbitraries.longs(),
                Arbitraries.integers().between(20, 250)).as(Setup::new);
    }

    private static double f(double x, double y, long seed) {
        double a = 1 + (seed & 7);
        return Math.sin(x / a) * 3 + Math.cos(y * a / 4) + 0.1 * x * y;
    }

    private static ContextLearner learner(Setup s) {
        return new ContextLearner(LearnerConfig.builder().perceptions(2).neighborhoodMultiplier(s.kN())
                .precisionRange(s.rho()).errorMargin(s.epsilon()).seed(s.seed()).build());
    }

    /** Runs the stream, calling {@code check} after each situation with (learner, perceptions). */
    private static void run(Setup s, ContextLearner learner, java.util.function.BiConsumer<ContextLearner, double[]> check) {
        SeededRandom random = new SeededRandom(s.seed() ^ 0x5DEECE66DL);
        for (int k = 0; k < s.situations(); k++) {
            double[] p = k == 0 ? new double[] {0, 0} : k == 1 ? new double[] {10, 10}
                    : new double[] {10 * random.nextDouble(), 10 * random.nextDouble()};
            learner.learn(p, f(p[0], p[1], s.seed()));
            check.accept(learner, p);
        }
    }

    @Property(tries = 40, seed = "1")
    void everyRange_keepsStartBelowEnd(@ForAll("setups") Setup s) {
        run(s, learner(s), (learner, p) -> {
            for (ContextSnapshot c : learner.snapshot().contexts()) {
                for (int i = 0; i < 2; i++) {
                    Assertions.assertTrue(c.start(i) < c.end(i), c.toString());
                }
            }
        });
    }

    @Property(tries = 40, seed = "2")
    void contextJudgedBad_noLongerContainsThePerception(@ForAll("setups") Setup s) {
        ContextLearner learner = learner(s);
        Set<Long> bad = new HashSet<>();
        learner.addListener(new LearnerListener() {
            @Override
            public void onJudged(long contextId, boolean good, double error) {
                if (!good) {
                    bad.add(contextId);
                }
            }
        });
        run(s, learner, (l, p) -> {
            for (ContextSnapshot c : l.snapshot().contexts()) {
                if (bad.contains(c.id())) {
                    boolean inside = c.start(0) <= p[0] && p[0] <= c.end(0) && c.start(1) <= p[1] && p[1] <= c.end(1);
                    Assertions.assertFalse(inside, "context judged bad still contains " + p[0] + ", " + p[1]);
                }
            }
            bad.clear();
        });
    }

    @Property(tries = 40, seed = "3")
    void noSurvivingContext_hasARangeBelowTheApproximationErrorDistance(@ForAll("setups") Setup s) {
        double aed = 0.25 * s.rho() * 10;
        run(s, learner(s), (learner, p) -> {
            if (learner.statistics().learningCycles() < 2) {
                return; // the scales are final from the second situation on
            }
            for (ContextSnapshot c : learner.snapshot().contexts()) {
                for (int i = 0; i < 2; i++) {
                    Assertions.assertTrue(c.end(i) - c.start(i) >= aed, "range " + i + " of " + c + " below " + aed);
                }
            }
        });
    }

    @Property(tries = 40, seed = "4")
    void confidence_movesByExactlyOnePerJudgement(@ForAll("setups") Setup s) {
        ContextLearner learner = learner(s);
        Map<Long, Integer> delta = new HashMap<>();
        Set<Long> created = new HashSet<>();
        learner.addListener(new LearnerListener() {
            @Override
            public void onJudged(long contextId, boolean good, double error) {
                delta.merge(contextId, good ? 1 : -1, Integer::sum);
            }

            @Override
            public void onContextExtended(long contextId) {
                delta.merge(contextId, 1, Integer::sum);
            }

            @Override
            public void onContextCreated(ContextSnapshot context) {
                created.add(context.id());
            }
        });
        Map<Long, Integer> before = new HashMap<>();
        run(s, learner, (l, p) -> {
            for (ContextSnapshot c : l.snapshot().contexts()) {
                int expected = created.contains(c.id()) ? 0 : before.get(c.id()) + delta.getOrDefault(c.id(), 0);
                Assertions.assertEquals(expected, c.confidence(), "confidence of context " + c.id());
                Assertions.assertTrue(Math.abs(delta.getOrDefault(c.id(), 0)) <= 1, "one judgement per cycle");
            }
            before.clear();
            for (ContextSnapshot c : l.snapshot().contexts()) {
                before.put(c.id(), c.confidence());
            }
            delta.clear();
            created.clear();
        });
    }

    @Property(tries = 30, seed = "5")
    void exploitation_neverChangesTheSnapshot(@ForAll("setups") Setup s) {
        ContextLearner learner = learner(s);
        run(s, learner, (l, p) -> { });
        LearnerSnapshot before = learner.snapshot();
        long[] random = learner.exportState().randomState();
        SeededRandom probe = new SeededRandom(s.seed());
        List<Double> answers = new ArrayList<>();
        for (int k = 0; k < 50; k++) {
            double x = 14 * probe.nextDouble() - 2;
            double y = 14 * probe.nextDouble() - 2;
            answers.add(learner.predict(new double[] {x, y}));
            answers.add(learner.exploit(new int[] {1}, new double[] {y}).prediction());
        }
        Assertions.assertEquals(before, learner.snapshot());
        Assertions.assertArrayEquals(random, learner.exportState().randomState());
        Assertions.assertEquals(100, answers.size());
    }
}
