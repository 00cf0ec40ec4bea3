package io.github.cnl.reach;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Test;

class ReachSettingsTest {

    @Test
    void builder_holdsTheDefaults_andCopiesBack() {
        ReachSettings s = ReachSettings.builder().build();
        assertEquals(ReachSettings.DEFAULT_DAMPING, s.damping());
        assertEquals(ReachSettings.DEFAULT_CANDIDATES, s.candidates());
        assertEquals(ReachSettings.DEFAULT_ERROR_SCALE, s.errorScale());
        assertEquals(1, s.attempts());
        assertEquals(0, s.tolerance());
        ReachSettings t = s.toBuilder().attempts(5).errorScale(Double.POSITIVE_INFINITY).build();
        assertEquals(5, t.attempts());
        assertEquals(s.damping(), t.damping());
    }

    @Test
    void attemptsZero_isRefusedWithItsRange() {
        ReachSettings.Builder b = ReachSettings.builder().attempts(3);
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class, () -> b.attempts(0));
        assertEquals("attempts must be >= 1 (1 is the open loop), got 0", e.getMessage());
        assertEquals(3, b.build().attempts(), "a refused value leaves the builder unchanged");
        assertThrows(IllegalArgumentException.class, () -> new ReachSettings(3, 5, 2.5, 0, 0));
    }

    @Test
    void otherBadValues_nameTheirArgument() {
        assertTrue(assertThrows(IllegalArgumentException.class, () -> ReachSettings.builder().damping(-1))
                .getMessage().startsWith("damping"));
        assertTrue(assertThrows(IllegalArgumentException.class, () -> ReachSettings.builder().candidates(0))
                .getMessage().startsWith("candidates"));
        assertTrue(assertThrows(IllegalArgumentException.class, () -> ReachSettings.builder().errorScale(0))
                .getMessage().startsWith("errorScale"));
        assertTrue(assertThrows(IllegalArgumentException.class, () -> ReachSettings.builder().tolerance(Double.NaN))
                .getMessage().startsWith("tolerance"));
        assertTrue(assertThrows(IllegalArgumentException.class, () -> new FitSettings(1, 0.5, 1e-3))
                .getMessage().startsWith("neighbors"));
    }
}
