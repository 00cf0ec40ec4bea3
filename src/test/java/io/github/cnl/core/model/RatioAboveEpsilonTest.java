package io.github.cnl.core.model;

import static org.junit.jupiter.api.Assertions.assertEquals;

import io.github.cnl.core.SeededRandom;
import org.junit.jupiter.api.Test;

/** The division-free test of {@code |a / b| > 2^-53} answers as the division, for every kind of double. */
class RatioAboveEpsilonTest {

    private static final double EPS = 0x1.0p-53;

    private static void check(double a, double b) {
        assertEquals(Math.abs(a / b) > EPS, WeightedMillerRegression.ratioAboveEpsilon(a, b),
                () -> "a = " + a + " (" + Double.doubleToRawLongBits(a) + "), b = " + b);
    }

    /** The doubles at and around {@code |b| 2^-53}, of both signs, where the answer turns. */
    private static void checkAroundThreshold(double b) {
        double t = Math.abs(b) * EPS;
        double[] near = {t, Math.nextUp(t), Math.nextDown(t), Math.nextUp(Math.nextUp(t)),
            Math.nextDown(Math.nextDown(t)), t * (1 + 0x1.0p-52), t * (1 - 0x1.0p-53)};
        for (double a : near) {
            check(a, b);
            check(-a, b);
            check(a, -b);
        }
    }

    @Test
    void answersAsTheDivision_aroundTheThreshold_forRandomDivisors() {
        SeededRandom random = new SeededRandom(20261215);
        for (int k = 0; k < 200_000; k++) {
            // divisors of every magnitude, subnormals and the neighbourhood of 2^-969 included
            double b = Double.longBitsToDouble(random.nextLong() & Long.MAX_VALUE);
            checkAroundThreshold(b);
            checkAroundThreshold(0x1.0p-969 * (0.5 + random.nextDouble()));
            checkAroundThreshold(Math.scalb(1 + random.nextDouble(), -1074 + random.nextInt(1100)));
        }
    }

    @Test
    void answersAsTheDivision_forRandomBitPatterns() {
        SeededRandom random = new SeededRandom(7);
        for (int k = 0; k < 500_000; k++) {
            check(Double.longBitsToDouble(random.nextLong()), Double.longBitsToDouble(random.nextLong()));
            check(random.nextGaussian() * Math.scalb(1.0, random.nextInt(200) - 100), random.nextGaussian());
        }
    }

    @Test
    void answersAsTheDivision_forSpecialValues() {
        double[] special = {0.0, -0.0, Double.MIN_VALUE, -Double.MIN_VALUE, Double.MIN_NORMAL, 0x1.0p-969,
            Math.nextDown(0x1.0p-969), Math.nextUp(0x1.0p-969), 0x1.0p-53, 1.0, Double.MAX_VALUE,
            Double.POSITIVE_INFINITY, Double.NEGATIVE_INFINITY, Double.NaN};
        for (double a : special) {
            for (double b : special) {
                check(a, b);
                check(a, -b);
            }
            checkAroundThreshold(a);
        }
    }
}
