package io.github.cnl.core;

import static io.github.cnl.core.HandBuilt.byId;
import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;

/**
 * The rules of a learner of two outputs, on hand-built 1-D learners whose outcome is worked out
 * here. Scales: the perception seen over [0, 100], both outputs over [0, 10]; ρ = 0.03 gives a
 * creation radius of 3 and a maximum length of 6; the margins are ε = (1, 0.5). Each case is built
 * so that judging by output 0 alone would give another outcome.
 */
class MultiOutputRulesTest {

    private static final double[] MIN = {0, 0};
    private static final double[] MAX = {10, 10};

    private static LearnerConfig.Builder twoOutputs() {
        return LearnerConfig.builder().perceptions(1).outputs(2).errorMargins(1, 0.5).precisionRange(0.03).seed(11);
    }

    private static HandBuilt learner(LearnerConfig config) {
        return HandBuilt.learner(config).outputScales(MIN, MAX);
    }

    /** {@code [start, end]} with constant outputs {@code (v0, v1)}. */
    private static HandBuilt constant(HandBuilt b, double start, double end, int confidence, double v0, double v1) {
        return b.contextOfOutputs(new double[] {start}, new double[] {end}, confidence, new double[] {v0, 0},
                new double[] {v1, 0});
    }

    @Test
    void judgement_oneOutputBeyondItsMargin_makesTheContextBad() {
        // Output 0 misses by 0.5 <= 1, output 1 by 0.8 > 0.5: bad, the border moves past P.
        ContextLearner learner = constant(learner(twoOutputs().build()), 0, 10, 0, 5, 2).build();
        learner.learn(new double[] {8}, new double[] {5.5, 2.8});
        ContextSnapshot c = byId(learner, 0);
        assertEquals(-1, c.confidence());
        assertEquals(Math.nextDown(8.0), c.end(0));
        assertEquals(1, learner.statistics().badPredictions());
        assertEquals(0, learner.statistics().goodPredictions());
        assertEquals(1, learner.statistics().contextsCreated() - 1, "the unproductive situation created a context");
    }

    @Test
    void judgement_everyOutputWithinItsMargin_makesTheContextGood() {
        ContextLearner learner = constant(learner(twoOutputs().build()), 0, 10, 0, 5, 2).build();
        learner.learn(new double[] {8}, new double[] {5.9, 2.45});
        ContextSnapshot c = byId(learner, 0);
        assertEquals(1, c.confidence());
        assertEquals(10, c.end(0));
        assertEquals(1, learner.snapshot().size());
        assertEquals(1, learner.statistics().goodPredictions());
    }

    @Test
    void bestContext_amongEquallyConfident_isTheOneOfSmallestLargestErrorToMarginRatio() {
        // A misses by (0.6, 0.45): ratios (0.6, 0.9). B misses by (0.8, 0.1): ratios (0.8, 0.2). Both good
        // with confidence 3; B's largest ratio is smaller, although A is better on output 0 and on the
        // largest absolute error. The best context is the one that asks its neighbours (k_N = 2).
        ContextLearner learner = constant(constant(learner(twoOutputs().neighborhoodMultiplier(2).build()),
                0, 10, 3, 5, 2), 2, 12, 3, 4.8, 2.35).build();
        List<Long> best = new ArrayList<>();
        learner.addListener(new LearnerListener() {
            @Override
            public void onEndogenousSituations(long bestId, int proposed, int kept) {
                best.add(bestId);
            }
        });
        learner.learn(new double[] {5}, new double[] {5.6, 2.45});
        assertEquals(List.of(1L), best);
        assertEquals(2, learner.statistics().goodPredictions());
    }

    @Test
    void extension_needsAModelGoodOnEveryOutput() {
        // [0, 4] could grow to include P = 5 (length 5 <= 6); its model is good on output 0 only.
        ContextLearner learner = constant(learner(twoOutputs().build()), 0, 4, 0, 5.2, 3).build();
        learner.learn(new double[] {5}, new double[] {5, 2});
        assertEquals(0, learner.statistics().extensions());
        assertEquals(4, byId(learner, 0).end(0));
        assertEquals(2, learner.snapshot().size(), "a context was created instead");
    }

    @Test
    void extension_modelGoodOnEveryOutput_growsTheContext() {
        ContextLearner learner = constant(learner(twoOutputs().build()), 0, 4, 0, 5.2, 2.1).build();
        learner.learn(new double[] {5}, new double[] {5, 2});
        assertEquals(1, learner.statistics().extensions());
        assertEquals(5, byId(learner, 0).end(0));
        assertEquals(1, byId(learner, 0).confidence());
        assertEquals(1, learner.snapshot().size());
    }

    /**
     * k_N = 4: around P = 5 the neighbourhood box is [-7, 17]. N2 = [8, 11] is the closest; its model
     * is good on output 0 (5.2 against 5.4) but not on output 1 (4 against 1.8), and it may not
     * extend. N1 = [12, 16] has the model (5 + 0.1 x, 2 - 0.05 x), good on both at P (5.5, 1.75), but
     * is too far to extend.
     */
    private static ContextLearner creationCase(double n1Output1Intercept) {
        HandBuilt b = learner(twoOutputs().neighborhoodMultiplier(4).build());
        b.contextOfOutputs(new double[] {12}, new double[] {16}, 0, new double[] {5, 0.1},
                new double[] {n1Output1Intercept, -0.05});
        constant(b, 8, 11, 0, 5.2, 4);
        return b.build();
    }

    private static List<ContextSnapshot> createdOn(ContextLearner learner) {
        List<ContextSnapshot> created = new ArrayList<>();
        learner.addListener(new LearnerListener() {
            @Override
            public void onContextCreated(ContextSnapshot context) {
                created.add(context);
            }
        });
        return created;
    }

    @Test
    void creation_copiesTheClosestNeighbourGoodOnEveryOutput() {
        ContextLearner learner = creationCase(2);
        List<ContextSnapshot> created = createdOn(learner);
        learner.learn(new double[] {5}, new double[] {5.4, 1.8});
        assertEquals(0, learner.statistics().extensions());
        assertEquals(1, created.size());
        ContextSnapshot c = created.get(0);
        // N1's slopes survive the one update with the situation; N2's model is flat.
        assertEquals(0.1, c.coefficients(0)[1], 0.03, c.toString());
        assertEquals(-0.05, c.coefficients(1)[1], 0.03, c.toString());
    }

    @Test
    void creation_noNeighbourGoodOnEveryOutput_startsFromTheConstantsO() {
        ContextLearner learner = creationCase(4);
        List<ContextSnapshot> created = createdOn(learner);
        learner.learn(new double[] {5}, new double[] {5.4, 1.8});
        ContextSnapshot c = created.get(0);
        assertArrayEquals(new double[] {5.4, 1.8}, c.predictAll(new double[] {5}), 1e-9);
        assertArrayEquals(new double[] {5.4, 1.8}, c.predictAll(new double[] {7}), 1e-9, "constant models");
    }

    @Test
    void cooperation_keepsAnEndogenousSituationOnlyWhenEveryOutputIsWithinItsRadius() {
        // Prediction neighbourhood radius 4 * 10 * 0.03 = 1.2 on each output. The new context predicts
        // about (5.5, 1.75). N1 proposes (6.2 .. 6.6, 1.2 .. 1.4): kept. N2 proposes (5.2, 4): output 0 is
        // near, output 1 is 2.25 away: not kept.
        ContextLearner learner = creationCase(2);
        List<int[]> calls = new ArrayList<>();
        learner.addListener(new LearnerListener() {
            @Override
            public void onEndogenousSituations(long bestId, int proposed, int kept) {
                calls.add(new int[] {(int) bestId, proposed, kept});
            }
        });
        learner.learn(new double[] {5}, new double[] {5.4, 1.8});
        assertEquals(1, calls.size());
        assertArrayEquals(new int[] {2, 2, 1}, calls.get(0));
    }

    @Test
    void exploitation_predictsEveryOutputOfTheAnsweringContext() {
        ContextLearner learner = constant(constant(learner(twoOutputs().build()), 0, 10, 0, 5, 2), 20, 30, 0, 7, -1)
                .build();
        Exploitation e = learner.exploitFull(new double[] {25});
        assertEquals(1, e.contextId());
        assertArrayEquals(new double[] {7, -1}, e.predictions());
        assertEquals(-1, e.prediction(1));
        assertArrayEquals(new double[] {5, 2}, learner.predictAll(new double[] {3}));
    }
}
