package io.github.cnl.tasks.arm;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import net.jqwik.api.ForAll;
import net.jqwik.api.Property;
import net.jqwik.api.constraints.DoubleRange;
import net.jqwik.api.constraints.Scale;
import org.junit.jupiter.api.Test;

class AnglesTest {

    @Test
    void wrap_pi_isMinusPi() {
        assertEquals(-Math.PI, Angles.wrap(Math.PI));
    }

    @Test
    void wrap_minusPi_isUnchanged() {
        assertEquals(-Math.PI, Angles.wrap(-Math.PI));
    }

    @Test
    void wrap_justBelowPi_isUnchanged() {
        double a = Math.nextDown(Math.PI);
        assertEquals(a, Angles.wrap(a));
    }

    @Test
    void wrap_justBelowMinusPi_isJustBelowPi() {
        double w = Angles.wrap(Math.nextDown(-Math.PI));
        assertTrue(w < Math.PI && w > Math.PI - 1e-12, "got " + w);
    }

    @Test
    void wrap_threeHalvesPi_isMinusHalfPi() {
        assertEquals(-Math.PI / 2, Angles.wrap(1.5 * Math.PI), 1e-15);
    }

    @Test
    void wrap_multiplesOfTwoPi_areZero() {
        assertEquals(0, Angles.wrap(Angles.TWO_PI), 0);
        assertEquals(0, Angles.wrap(-3 * Angles.TWO_PI), 1e-15);
    }

    @Test
    void wrap_nonFinite_isNaN() {
        assertTrue(Double.isNaN(Angles.wrap(Double.NaN)));
        assertTrue(Double.isNaN(Angles.wrap(Double.POSITIVE_INFINITY)));
    }

    @Property(seed = "3737")
    void wrap_alwaysLandsInMinusPiToPi(@ForAll @DoubleRange(min = -1e9, max = 1e9) @Scale(12) double a) {
        double w = Angles.wrap(a);
        assertTrue(w >= -Math.PI && w < Math.PI, a + " wrapped to " + w);
    }

    @Property(seed = "3774")
    void wrap_keepsTheDirection(@ForAll @DoubleRange(min = -1e4, max = 1e4) @Scale(12) double a) {
        double w = Angles.wrap(a);
        assertEquals(Math.cos(a), Math.cos(w), 1e-11);
        assertEquals(Math.sin(a), Math.sin(w), 1e-11);
    }

    @Property(seed = "3811")
    void wrap_isIdempotent(@ForAll @DoubleRange(min = -1e6, max = 1e6) @Scale(12) double a) {
        double w = Angles.wrap(a);
        assertEquals(w, Angles.wrap(w));
    }

    @Property(seed = "3848")
    void wrap_inRange_isIdentity(@ForAll @DoubleRange(min = -3.14159, max = 3.14159) @Scale(12) double a) {
        assertEquals(a, Angles.wrap(a));
    }
}
