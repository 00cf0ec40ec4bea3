package io.github.cnl.tasks.arm;

import static org.junit.jupiter.api.Assertions.assertEquals;

import org.junit.jupiter.api.Test;

class AngleUnitTest {

    @Test
    void centiradian_isAHundredthOfARadian() {
        assertEquals(100, AngleUnit.CENTIRADIAN.perRadian());
        assertEquals(314.0, AngleUnit.CENTIRADIAN.toUnit(3.14), 1e-12);
        assertEquals(-1.5, AngleUnit.CENTIRADIAN.toRadians(-150), 1e-15);
    }

    @Test
    void radian_isTheIdentity() {
        assertEquals(1, AngleUnit.RADIAN.perRadian());
        assertEquals(2.5, AngleUnit.RADIAN.toUnit(2.5));
        assertEquals(-7, AngleUnit.RADIAN.toRadians(-7));
    }

    @Test
    void conversion_doesNotWrap() {
        assertEquals(700, AngleUnit.CENTIRADIAN.toUnit(7), 1e-12);
        assertEquals(7, AngleUnit.CENTIRADIAN.toRadians(700), 1e-12);
    }
}
