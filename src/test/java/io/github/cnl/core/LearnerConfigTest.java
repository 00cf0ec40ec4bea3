package io.github.cnl.core;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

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
        assertRefused("perceptions must be >= 1, got 0", b -> b.perceptions(0));
        assertRefused("errorMargin must be finite and > 0, got 0.0", b -> b.errorMargin(0));
        assertRefused("errorMargin", b -> b.errorMargin(Double.NaN));
        assertRefused("precisionRange must be in (0, 1], got 2.0", b -> b.precisionRange(2));
        assertRefused("precisionRange", b -> b.precisionRange(0));
        assertRefused("neighborhoodMultiplier must be finite and >= 0, got -1.0", b -> b.neighborhoodMultiplier(-1));
        assertRefused("neighborhoodMultiplier", b -> b.neighborhoodMultiplier(Double.POSITIVE_INFINITY));
        assertRefused("endogenousWeight must be in (0, 1), got 1.0", b -> b.endogenousWeight(1));
        assertRefused("learningWeight must be in (0, 1], got 0.0", b -> b.learningWeight(0));
        assertRefused("youngSituations must be >= 0, got -2", b -> b.youngSituations(-2));
    }

    @Test
    void build_withoutPerceptions_isRefused() {
        IllegalStateException e = assertThrows(IllegalStateException.class, () -> LearnerConfig.builder().build());
        assertTrue(e.getMessage().contains("perceptions"));
    }

    @Test
    void constructor_validatesLikeTheBuilder() {
        assertThrows(IllegalArgumentException.class, () -> new LearnerConfig(2, 1, 1.5, 0, 0.1, 0.1, 5,
                PredictionError.ABSOLUTE, 0));
    }

    @Test
    void toBuilder_keepsEveryValue() {
        LearnerConfig c = LearnerConfig.builder().perceptions(2).errorMargin(0.5).precisionRange(0.01)
                .neighborhoodMultiplier(6).endogenousWeight(0.2).learningWeight(0.3).youngSituations(1)
                .predictionError(PredictionError.ORTHOGONAL).seed(99).build();
        assertEquals(c, c.toBuilder().build());
    }
}
