package io.github.cnl.core;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.cnl.core.model.ArtificialSpread;
import io.github.cnl.core.model.UpdateWeighting;
import java.util.function.Consumer;
import org.junit.jupiter.api.Test;

class LearnerConfigTest {

    private static void assertRefused(String mention, Consumer<LearnerConfig.Builder> setter) {
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class,
                () -> setter.accept(LearnerConfig.builder()));
        assertTrue(e.getMessage().contains(mention), e.getMessage());
    }

    @Test
    void builder_defaultsAreThePapers() {
        LearnerConfig c = LearnerConfig.builder().perceptions(4).build();
        assertEquals(1.0, c.errorMargin());
        assertEquals(0.03, c.precisionRange());
        assertEquals(0, c.neighborhoodMultiplier());
        assertEquals(0.1, c.endogenousWeight());
        assertEquals(0.1, c.learningWeight());
        assertEquals(7, c.youngSituations(), "n + 3");
        assertEquals(PredictionError.ABSOLUTE, c.predictionError());
    }

    @Test
    void builder_outOfRangeValues_areRefusedWithTheirRange() {
        assertRefused("perceptions must be in [1, 10000], got 0", b -> b.perceptions(0));
        assertRefused("perceptions must be in [1, 10000], got 10001", b -> b.perceptions(10_001));
        assertEquals(LearnerConfig.MAX_PERCEPTIONS, new ContextLearner(LearnerConfig.builder()
                .perceptions(LearnerConfig.MAX_PERCEPTIONS).build()).perceptions(), "the largest is a learner");
        assertRefused("errorMargin must be finite and > 0, got 0.0", b -> b.errorMargin(0));
        assertRefused("errorMargin", b -> b.errorMargin(Double.NaN));
        assertRefused("precisionRange must be in (0, 1], got 2.0", b -> b.precisionRange(2));
        assertRefused("precisionRange", b -> b.precisionRange(0));
        assertRefused("neighborhoodMultiplier must be finite and >= 0, got -1.0", b -> b.neighborhoodMultiplier(-1));
        assertRefused("neighborhoodMultiplier", b -> b.neighborhoodMultiplier(Double.POSITIVE_INFINITY));
        assertRefused("endogenousWeight must be in [0.001, 1), got 1.0", b -> b.endogenousWeight(1));
        assertRefused("learningWeight must be in [0.001, 1], got 0.0", b -> b.learningWeight(0));
        assertRefused("youngSituations must be >= 0, got -2", b -> b.youngSituations(-2));
    }

    @Test
    void weights_belowWhatTheUpdateCanAfford_areRefusedByBuilderAndConstructor() {
        for (double w : new double[] {1e-7, 1e-8, Math.nextDown(LearnerConfig.MIN_WEIGHT)}) {
            assertRefused("endogenousWeight must be in [0.001, 1), got " + w, b -> b.endogenousWeight(w));
            assertRefused("learningWeight must be in [0.001, 1], got " + w, b -> b.learningWeight(w));
            LearnerConfig ok = LearnerConfig.builder().perceptions(1).seed(3).build();
            IllegalArgumentException e = assertThrows(IllegalArgumentException.class,
                    () -> new LearnerConfig(1, 1, new double[] {1}, 0.03, 4, w, 0.1, 0, ok.predictionError(), 3, null,
                            UpdateWeighting.ARTIFICIAL_SITUATIONS, LearnerConfig.NO_NEIGHBORHOOD_CAP, AnswerMode.PAPER,
                            ArtificialSpread.PAPER));
            assertTrue(e.getMessage().startsWith("endogenousWeight must be in [0.001, 1)"), e.getMessage());
        }
        LearnerConfig smallest = LearnerConfig.builder().perceptions(1).endogenousWeight(LearnerConfig.MIN_WEIGHT)
                .learningWeight(LearnerConfig.MIN_WEIGHT).build();
        assertEquals(LearnerConfig.MIN_WEIGHT, smallest.learningWeight());
    }

    @Test
    void build_withoutPerceptions_isRefused() {
        IllegalStateException e = assertThrows(IllegalStateException.class, () -> LearnerConfig.builder().build());
        assertTrue(e.getMessage().contains("perceptions"));
    }

    @Test
    void constructor_validatesLikeTheBuilder() {
        assertThrows(IllegalArgumentException.class, () -> new LearnerConfig(2, 1, new double[] {1}, 1.5, 0, 0.1, 0.1,
                5, PredictionError.ABSOLUTE, 0, null, UpdateWeighting.ARTIFICIAL_SITUATIONS,
                LearnerConfig.NO_NEIGHBORHOOD_CAP, AnswerMode.PAPER, ArtificialSpread.PAPER));
    }

    @Test
    void toBuilder_keepsEveryValue() {
        LearnerConfig c = LearnerConfig.builder().perceptions(2).errorMargin(0.5).precisionRange(0.01)
                .neighborhoodMultiplier(6).endogenousWeight(0.2).learningWeight(0.3).youngSituations(1)
                .predictionError(PredictionError.ORTHOGONAL).seed(99).build();
        assertEquals(c, c.toBuilder().build());
    }

    @Test
    void outputs_defaultToOneWithTheSameMarginForAll() {
        LearnerConfig one = LearnerConfig.builder().perceptions(2).build();
        assertEquals(1, one.outputs());
        LearnerConfig three = LearnerConfig.builder().perceptions(2).outputs(3).errorMargin(0.5).build();
        assertEquals(3, three.outputs());
        org.junit.jupiter.api.Assertions.assertArrayEquals(new double[] {0.5, 0.5, 0.5}, three.errorMargins());
        assertEquals(0.5, three.errorMargin(2));
    }

    @Test
    void errorMargins_onePerOutput_areKeptInOrderAndCopied() {
        double[] margins = {0.1, 2};
        LearnerConfig c = LearnerConfig.builder().perceptions(1).outputs(2).errorMargins(margins).build();
        margins[0] = 9;
        org.junit.jupiter.api.Assertions.assertArrayEquals(new double[] {0.1, 2}, c.errorMargins());
        c.errorMargins()[1] = 7;
        assertEquals(2, c.errorMargin(1));
        assertEquals(c, c.toBuilder().build());
        assertEquals(c.hashCode(), c.toBuilder().build().hashCode());
        assertTrue(c.toString().contains("errorMargins=[0.1, 2.0]"), c.toString());
    }

    @Test
    void outputsAndMargins_outOfRange_areRefusedWithTheirRange() {
        assertRefused("outputs must be >= 1, got 0", b -> b.outputs(0));
        assertRefused("errorMargins[1] must be finite and > 0, got NaN", b -> b.errorMargins(1, Double.NaN));
        assertRefused("errorMargins[0] must be finite and > 0, got -1.0", b -> b.errorMargins(-1));
        assertRefused("errorMargins must hold at least one margin", b -> b.errorMargins());
        IllegalStateException e = assertThrows(IllegalStateException.class,
                () -> LearnerConfig.builder().perceptions(1).outputs(3).errorMargins(1, 2).build());
        assertTrue(e.getMessage().contains("errorMargins gave 2 margins for 3 outputs"), e.getMessage());
        IllegalArgumentException wrongLength = assertThrows(IllegalArgumentException.class, () -> new LearnerConfig(1,
                2, new double[] {1}, 0.5, 0, 0.1, 0.1, 4, PredictionError.ABSOLUTE, 0, null,
                UpdateWeighting.ARTIFICIAL_SITUATIONS, LearnerConfig.NO_NEIGHBORHOOD_CAP, AnswerMode.PAPER,
                ArtificialSpread.PAPER));
        assertTrue(wrongLength.getMessage().contains("one margin per output (2), got 1"), wrongLength.getMessage());
        LearnerConfig two = LearnerConfig.builder().perceptions(1).outputs(2).build();
        IllegalArgumentException index = assertThrows(IllegalArgumentException.class, () -> two.errorMargin(2));
        assertEquals("output must be in [0, 2), got 2", index.getMessage());
        IllegalStateException single = assertThrows(IllegalStateException.class, two::errorMargin);
        assertTrue(single.getMessage().contains("errorMargin(int output)"), single.getMessage());
    }

    @Test
    void errorMargin_afterErrorMargins_appliesToEveryOutput() {
        LearnerConfig c = LearnerConfig.builder().perceptions(1).outputs(2).errorMargins(1, 2).errorMargin(3).build();
        org.junit.jupiter.api.Assertions.assertArrayEquals(new double[] {3, 3}, c.errorMargins());
    }

    @Test
    void withOptions_changesWhatTheOptionsSet_butNeverTheShape() {
        LearnerConfig base = LearnerConfig.builder().perceptions(3).outputs(2).seed(9).build();
        assertEquals(base, base.withOptions(c -> c));
        LearnerConfig capped = base.withOptions(c -> c.toBuilder().neighborhoodCap(5)
                .updateWeighting(UpdateWeighting.ROW_WEIGHTS).build());
        assertEquals(5, capped.neighborhoodCap());
        assertEquals(UpdateWeighting.ROW_WEIGHTS, capped.updateWeighting());
        assertEquals(base, capped.toBuilder().neighborhoodCap(LearnerConfig.NO_NEIGHBORHOOD_CAP)
                .updateWeighting(UpdateWeighting.ARTIFICIAL_SITUATIONS).build());
        assertEquals("learner options must keep the learner's 3 perceptions and 2 outputs, got 3 and 1",
                assertThrows(IllegalArgumentException.class,
                        () -> base.withOptions(c -> c.toBuilder().outputs(1).build())).getMessage());
        assertEquals("learner options gave no configuration",
                assertThrows(IllegalArgumentException.class, () -> base.withOptions(c -> null)).getMessage());
        assertEquals("options must not be null", assertThrows(IllegalArgumentException.class, () -> base.withOptions(null)).getMessage());
    }
}
