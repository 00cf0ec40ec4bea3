package io.github.cnl.studies;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.cnl.tasks.arm.GoalSampling;
import java.util.function.Consumer;
import org.junit.jupiter.api.Test;

class EpisodeParametersTest {

    @Test
    void builder_startsFromThePapersProtocol() {
        EpisodeParameters p = EpisodeParameters.builder().build();
        assertEquals(new EpisodeParameters(3, 50, 0.03, 0, 1, 0.1, 1000, 200, GoalSampling.AREA, 0), p);
    }

    @Test
    void builder_setsEveryField() {
        EpisodeParameters p = EpisodeParameters.builder()
                .joints(10).armLength(20).precisionRange(0.01).neighborhoodMultiplier(8)
                .errorMargin(2).endogenousWeight(0.2).trainingCycles(50).exploitationCycles(7)
                .goals(GoalSampling.RADIUS).seed(-3).build();
        assertEquals(new EpisodeParameters(10, 20, 0.01, 8, 2, 0.2, 50, 7, GoalSampling.RADIUS, -3), p);
        assertEquals(p, p.toBuilder().build());
        assertEquals(5, p.withSeed(5).seed());
        assertEquals(p, p.withSeed(5).withSeed(-3));
    }

    @Test
    void builder_rejectsEachBadValueNamingIt() {
        expectRejected("joints", b -> b.joints(1));
        expectRejected("armLength", b -> b.armLength(0));
        expectRejected("armLength", b -> b.armLength(Double.POSITIVE_INFINITY));
        expectRejected("precisionRange", b -> b.precisionRange(0));
        expectRejected("precisionRange", b -> b.precisionRange(1.5));
        expectRejected("neighborhoodMultiplier", b -> b.neighborhoodMultiplier(-1));
        expectRejected("neighborhoodMultiplier", b -> b.neighborhoodMultiplier(Double.NaN));
        expectRejected("errorMargin", b -> b.errorMargin(0));
        expectRejected("endogenousWeight", b -> b.endogenousWeight(1));
        expectRejected("endogenousWeight", b -> b.endogenousWeight(0));
        expectRejected("trainingCycles", b -> b.trainingCycles(0));
        expectRejected("exploitationCycles", b -> b.exploitationCycles(0));
        assertThrows(NullPointerException.class, () -> EpisodeParameters.builder().goals(null));
    }

    @Test
    void constructor_validatesToo() {
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class,
                () -> new EpisodeParameters(1, 50, 0.03, 0, 1, 0.1, 1000, 200, GoalSampling.AREA, 0));
        assertEquals("joints must be >= 2 (a redundant arm), got 1", e.getMessage());
        assertThrows(IllegalArgumentException.class,
                () -> new EpisodeParameters(3, 50, 0.03, 0, 1, 0.1, 1000, -1, GoalSampling.AREA, 0));
        assertThrows(NullPointerException.class,
                () -> new EpisodeParameters(3, 50, 0.03, 0, 1, 0.1, 1000, 200, null, 0));
    }

    private static void expectRejected(String name, Consumer<EpisodeParameters.Builder> setter) {
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class,
                () -> setter.accept(EpisodeParameters.builder()));
        assertTrue(e.getMessage().startsWith(name + " must be"), e.getMessage());
    }
}
