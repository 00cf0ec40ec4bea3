package io.github.cnl.tasks.arm;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;

import org.junit.jupiter.api.Test;

class ComparisonResultTest {

    @Test
    void of_summarisesTheErrors() {
        // mean 2.5; median of {1, 2, 3, 4} is 2.5; sample variance 5/3
        ComparisonResult r = ComparisonResult.of("m", 3, 1, 42, new double[] {4, 1, 3, 2}, 0.5, 0.25);
        assertEquals(2.5, r.meanError(), 1e-15);
        assertEquals(2.5, r.medianError(), 1e-15);
        assertEquals(Math.sqrt(5.0 / 3), r.stdError(), 1e-15);
        assertEquals("m", r.method());
        assertEquals(3, r.joints());
        assertEquals(1, r.episode());
        assertEquals(42, r.seed());
        assertEquals(0.5, r.trainSeconds());
        assertEquals(0.25, r.queryMillis());
        ComparisonResult one = ComparisonResult.of("m", 3, 0, 0, new double[] {0.1}, 0, 0);
        assertEquals(0.1, one.medianError());
        assertEquals(0, one.stdError());
    }

    @Test
    void badInput_throws() {
        assertEquals("errors must hold >= 1 value, got 0", assertThrows(IllegalArgumentException.class,
                () -> ComparisonResult.of("m", 3, 0, 0, new double[0], 0, 0)).getMessage());
        assertEquals("joints must be >= 1, got 0", assertThrows(IllegalArgumentException.class,
                () -> new ComparisonResult("m", 0, 0, 0, 0, 0, 0, 0, 0)).getMessage());
        assertEquals("episode must be >= 0, got -1", assertThrows(IllegalArgumentException.class,
                () -> new ComparisonResult("m", 2, -1, 0, 0, 0, 0, 0, 0)).getMessage());
    }
}
