package io.github.cnl.core;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.cnl.core.model.ArtificialSpread;
import io.github.cnl.core.model.UpdateWeighting;
import org.junit.jupiter.api.Test;

/**
 * Perception ranges fixed by the user: validated, they fix the scales so that an outlier does not
 * widen them, and rescaling an input with its range leaves the error unchanged where the paper's
 * spread of the artificial situations allows it (factors up to 1; see docs/SPECIFICATION.md §4).
 *
 * <p>The function is f(x, y) = sin(4x) + cos(3y) on [0, 1]², learnt from 2000 uniform points; the
 * error is the mean absolute error over 1000 uniform test points, averaged over three seeds.
 */
class PerceptionRangesTest {

    private static final long[] SEEDS = {7, 8, 9};
    private static final int TRAIN = 2000;

    private static double f(double x, double y) {
        return Math.sin(4 * x) + Math.cos(3 * y);
    }

    private static LearnerConfig config(double kN, long seed, double scale, boolean fixed) {
        LearnerConfig.Builder b = LearnerConfig.builder().perceptions(2).errorMargin(0.02).precisionRange(0.03)
                .neighborhoodMultiplier(kN).seed(seed);
        if (fixed) {
            b.perceptionRanges(new double[] {0, 0}, new double[] {scale, 1});
        }
        return b.build();
    }

    /** Learns f with x seen as {@code scale * x}; the outlier (if any) is the 201st situation, at x = 1000. */
    private static ContextLearner learn(double kN, long seed, double scale, boolean fixed, boolean outlier) {
        ContextLearner learner = new ContextLearner(config(kN, seed, scale, fixed));
        SeededRandom data = new SeededRandom(seed * 31 + 7);
        for (int k = 0; k < TRAIN; k++) {
            double x = data.nextDouble();
            double y = data.nextDouble();
            if (outlier && k == 200) {
                learner.learn(new double[] {1000 * scale, y}, f(1000, y));
            } else {
                learner.learn(new double[] {scale * x, y}, f(x, y));
            }
        }
        return learner;
    }

    private static double error(ContextLearner learner, long seed, double scale) {
        SeededRandom test = new SeededRandom(seed * 17 + 3);
        double sum = 0;
        for (int k = 0; k < 1000; k++) {
            double x = test.nextDouble();
            double y = test.nextDouble();
            sum += Math.abs(learner.predict(new double[] {scale * x, y}) - f(x, y));
        }
        return sum / 1000;
    }

    private static double meanError(double kN, double scale, boolean fixed, boolean outlier) {
        double sum = 0;
        for (long seed : SEEDS) {
            sum += error(learn(kN, seed, scale, fixed, outlier), seed, scale);
        }
        return sum / SEEDS.length;
    }

    @Test
    void ranges_areValidated_withTheArgumentAndTheAcceptedRange() {
        LearnerConfig.Builder b = LearnerConfig.builder().perceptions(2);
        IllegalArgumentException order = assertThrows(IllegalArgumentException.class,
                () -> b.perceptionRanges(new double[] {0, 1}, new double[] {1, 1}));
        assertEquals("perceptionRanges: perception 1 must have min < max, both in [-1.0E100, 1.0E100] (the values"
                + " learn accepts), got [1.0, 1.0]", order.getMessage());
        assertTrue(assertThrows(IllegalArgumentException.class, () -> b.perceptionRanges(new double[] {Double.NaN},
                new double[] {1})).getMessage().contains("perception 0 must have min < max"));
        assertTrue(assertThrows(IllegalArgumentException.class, () -> b.perceptionRanges(new double[] {0},
                new double[] {Double.POSITIVE_INFINITY})).getMessage().contains("[-1.0E100, 1.0E100]"));
        assertTrue(assertThrows(IllegalArgumentException.class, () -> b.perceptionRanges(new double[] {-1e308},
                new double[] {1e308})).getMessage().contains("[-1.0E100, 1.0E100]"));
        assertTrue(assertThrows(IllegalArgumentException.class, () -> b.perceptionRanges(new double[] {0},
                new double[] {1.1e100})).getMessage().contains("got [0.0, 1.1E100]"));
        assertEquals(1e100, LearnerConfig.builder().perceptions(1).perceptionRanges(new double[] {-1e100},
                new double[] {1e100}).build().perceptionRanges().max()[0]);
        assertTrue(assertThrows(IllegalArgumentException.class, () -> b.perceptionRanges(new double[] {0, 0},
                new double[] {1})).getMessage().contains("one value per perception, at least one, got 2 and 1"));
        assertNull(b.build().perceptionRanges(), "a refused setter leaves the builder unchanged");
        b.perceptionRanges(new double[] {0, 0, 0}, new double[] {1, 1, 1});
        IllegalStateException length = assertThrows(IllegalStateException.class, b::build);
        assertEquals("perceptionRanges gave 3 ranges for 2 perceptions: give one per perception", length.getMessage());
        assertThrows(IllegalArgumentException.class, () -> new LearnerConfig(2, 1, new double[] {1}, 0.03, 0, 0.1,
                0.1, 5, PredictionError.ABSOLUTE, 0, new PerceptionRanges(new double[] {0}, new double[] {1}),
                UpdateWeighting.ARTIFICIAL_SITUATIONS, LearnerConfig.NO_NEIGHBORHOOD_CAP, AnswerMode.PAPER,
                ArtificialSpread.PAPER));
    }

    @Test
    void ranges_areCopied_andPartOfTheConfigurationsValue() {
        double[] min = {0, -1};
        double[] max = {2, 1};
        LearnerConfig c = LearnerConfig.builder().perceptions(2).perceptionRanges(min, max).build();
        min[0] = 5;
        assertArrayEquals(new double[] {0, -1}, c.perceptionRanges().min());
        c.perceptionRanges().max()[1] = 9;
        assertArrayEquals(new double[] {2, 1}, c.perceptionRanges().max());
        assertEquals(c, c.toBuilder().build());
        assertTrue(!c.equals(c.toBuilder().perceptionRanges(new double[] {0, -1}, new double[] {3, 1}).build()));
        assertTrue(!c.equals(LearnerConfig.builder().perceptions(2).build()));
    }

    @Test
    void outlier_withObservedRanges_raisesTheErrorForGood_withFixedRangesNot() {
        double observedClean = meanError(0, 1, false, false);
        double observedOutlier = meanError(0, 1, false, true);
        double fixedClean = meanError(0, 1, true, false);
        double fixedOutlier = meanError(0, 1, true, true);
        assertTrue(observedOutlier > 5 * observedClean, "the issue: " + observedOutlier + " vs " + observedClean);
        assertTrue(fixedOutlier < 1.1 * fixedClean, "fixed ranges: " + fixedOutlier + " vs " + fixedClean);
        assertTrue(observedOutlier > 5 * fixedOutlier, observedOutlier + " vs " + fixedOutlier);
    }

    @Test
    void perceptionOutsideTheFixedRanges_isLearnt_withTheFixedRadius_andTheSpansStay() {
        ContextLearner learner = learn(0, 11, 1, true, true);
        ContextSnapshot outlier = learner.snapshot().contexts().stream().filter(c -> c.start(0) > 900).findFirst()
                .orElseThrow(() -> new AssertionError("no context at the outlier x = 1000"));
        assertEquals(2 * 0.03, outlier.end(0) - outlier.start(0), 1e-9, "a creation radius of rho times the fixed span 1");
        assertEquals(0, learner.statistics().contextsDestroyed(), "no full uselessness pass: the spans never changed");
        assertTrue(learner.snapshot().contexts().stream().allMatch(c -> c.end(0) - c.start(0) <= 2 * 0.03 + 1e-9));
    }

    @Test
    void rescaledInput_withMatchingFixedRanges_keepsItsError_forFactorsUpToOne() {
        double reference = meanError(0, 1, true, false);
        for (double scale : new double[] {1e-9, 1e-3, 0.1}) {
            double rescaled = meanError(0, scale, true, false);
            assertEquals(reference, rescaled, 0.1 * reference, "x rescaled by " + scale);
        }
    }

    @Test
    void smallUnits_withCooperation_observedRangesFail_fixedRangesHold() {
        double observed = meanError(4, 1e-9, false, false);
        double fixed = meanError(4, 1e-9, true, false);
        double reference = meanError(4, 1, true, false);
        assertTrue(observed > 5 * fixed, observed + " vs " + fixed);
        assertTrue(fixed < 1.5 * reference, fixed + " vs " + reference);
    }
}
