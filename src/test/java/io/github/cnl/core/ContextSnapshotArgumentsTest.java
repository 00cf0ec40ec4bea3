package io.github.cnl.core;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Test;

/** A context's view and an exploitation refuse malformed arguments with a message naming them. */
class ContextSnapshotArgumentsTest {

    private final ContextSnapshot two = new ContextSnapshot(3, new double[] {0, 0}, new double[] {1, 2}, 1,
            new double[] {1, 2, 3});

    @Test
    void predictRefusesShortAndLongVectors() {
        for (double[] bad : new double[][] {{0.5}, {0.5, 0.5, 0.5}, {}}) {
            IllegalArgumentException e = assertThrows(IllegalArgumentException.class, () -> two.predict(bad));
            assertTrue(e.getMessage().contains("expected 2 perceptions"), e.getMessage());
            assertThrows(IllegalArgumentException.class, () -> two.predictAll(bad));
            assertThrows(IllegalArgumentException.class, () -> two.predict(0, bad));
        }
        assertEquals(1 + 2 * 0.5 + 3 * 0.25, two.predict(new double[] {0.5, 0.25}));
    }

    @Test
    void rangeAccessorsRefuseABadIndex() {
        for (int bad : new int[] {-1, 2, Integer.MAX_VALUE}) {
            IllegalArgumentException e = assertThrows(IllegalArgumentException.class, () -> two.start(bad));
            assertTrue(e.getMessage().contains("[0, 2)") && e.getMessage().contains(String.valueOf(bad)),
                    e.getMessage());
            assertThrows(IllegalArgumentException.class, () -> two.end(bad));
            assertThrows(IllegalArgumentException.class, () -> two.center(bad));
        }
        assertEquals(1, two.center(1));
    }

    @Test
    void exploitationRefusesABadPerceptionIndex() {
        ContextLearner learner = new ContextLearner(LearnerConfig.builder().perceptions(2).seed(11).build());
        learner.learn(new double[] {0.1, 0.2}, 1.0);
        Exploitation x = learner.exploitFull(new double[] {0.1, 0.2});
        for (int bad : new int[] {-1, 2}) {
            IllegalArgumentException e = assertThrows(IllegalArgumentException.class, () -> x.perception(bad));
            assertTrue(e.getMessage().contains("[0, 2)"), e.getMessage());
            assertThrows(IllegalArgumentException.class, () -> x.prediction(bad));
        }
    }
}
