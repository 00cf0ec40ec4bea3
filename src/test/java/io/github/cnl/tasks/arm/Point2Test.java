package io.github.cnl.tasks.arm;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Test;

class Point2Test {

    @Test
    void distance_isEuclidean() {
        assertEquals(5, new Point2(1, 2).distance(new Point2(4, 6)), 1e-15);
        assertEquals(5, new Point2(3, -4).norm(), 1e-15);
    }

    @Test
    void nonFiniteCoordinate_throwsNamingIt() {
        assertTrue(assertThrows(IllegalArgumentException.class, () -> new Point2(Double.NaN, 0))
                .getMessage().startsWith("x"));
        assertTrue(assertThrows(IllegalArgumentException.class, () -> new Point2(0, Double.NEGATIVE_INFINITY))
                .getMessage().startsWith("y"));
    }
}
