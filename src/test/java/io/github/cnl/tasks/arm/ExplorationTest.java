package io.github.cnl.tasks.arm;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotSame;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.cnl.core.SeededRandom;
import java.util.Arrays;
import org.junit.jupiter.api.Test;

class ExplorationTest {

    private static final int SAMPLES = 20000;

    @Test
    void paperDispersion_followsThePowerLaw() {
        assertEquals(2.5593, Exploration.paperDispersion(1), 1e-12);
        assertEquals(2.5593 / Math.pow(3, 0.479), Exploration.paperDispersion(3), 1e-12);
        assertEquals(2.5593 * Math.exp(-0.479 * Math.log(30)), Exploration.paperDispersion(30), 1e-12);
        assertTrue(Exploration.paperDispersion(30) < Exploration.paperDispersion(10));
    }

    @Test
    void defaultDispersion_isThePapers() {
        Exploration e = new Exploration(6, new SeededRandom(1));
        assertEquals(Exploration.paperDispersion(6), e.dispersion());
        assertEquals(6, e.joints());
    }

    @Test
    void firstAngle_isUniformOnTheCircle() {
        Exploration e = new Exploration(3, new SeededRandom(2));
        int bins = 10;
        int[] counts = new int[bins];
        double sum = 0;
        for (int i = 0; i < SAMPLES; i++) {
            double t = e.nextPosture()[0];
            assertTrue(t >= 0 && t < Angles.TWO_PI, "theta1 = " + t);
            sum += t;
            counts[(int) (t / Angles.TWO_PI * bins)]++;
        }
        // the mean of U[0, 2π) is π, with standard error (2π / √12) / √N ≈ 0.013
        assertEquals(Math.PI, sum / SAMPLES, 0.06);
        for (int c : counts) {
            // each bin holds 1/10 of the draws, standard error ≈ 0.0021
            assertEquals(0.1, (double) c / SAMPLES, 0.01);
        }
    }

    @Test
    void otherAngles_areCentredNormalsOfTheDispersion() {
        int n = 4;
        double sigma = Exploration.paperDispersion(n);
        Exploration e = new Exploration(n, new SeededRandom(3));
        double[] sum = new double[n];
        double[] sumSq = new double[n];
        int withinOneSigma = 0;
        for (int i = 0; i < SAMPLES; i++) {
            double[] p = e.nextPosture();
            for (int k = 1; k < n; k++) {
                sum[k] += p[k];
                sumSq[k] += p[k] * p[k];
                if (Math.abs(p[k]) <= sigma) {
                    withinOneSigma++;
                }
            }
        }
        for (int k = 1; k < n; k++) {
            double mean = sum[k] / SAMPLES;
            double std = Math.sqrt((sumSq[k] - SAMPLES * mean * mean) / (SAMPLES - 1));
            assertEquals(0, mean, 4 * sigma / Math.sqrt(SAMPLES), "mean of theta" + (k + 1));
            assertEquals(sigma, std, 0.03 * sigma, "std of theta" + (k + 1));
        }
        // a normal law holds 68.27 % of its mass within one standard deviation
        assertEquals(0.6827, withinOneSigma / (double) ((n - 1) * SAMPLES), 0.01);
    }

    @Test
    void givenDispersion_isUsed() {
        Exploration e = new Exploration(2, 0.1, new SeededRandom(4));
        assertEquals(0.1, e.dispersion());
        double sumSq = 0;
        for (int i = 0; i < SAMPLES; i++) {
            double t = e.nextPosture()[1];
            sumSq += t * t;
        }
        assertEquals(0.1, Math.sqrt(sumSq / SAMPLES), 0.003);
    }

    @Test
    void nextPosture_isAFreshIndependentArrayEachCall() {
        Exploration e = new Exploration(5, new SeededRandom(5));
        double[] a = e.nextPosture();
        double[] b = e.nextPosture();
        assertNotSame(a, b);
        assertEquals(5, a.length);
        assertFalse(Arrays.equals(a, b));
        // consecutive postures are uncorrelated
        double sxy = 0;
        double sx = 0;
        double sy = 0;
        double sxx = 0;
        double syy = 0;
        double[] previous = e.nextPosture();
        for (int i = 0; i < SAMPLES; i++) {
            double[] p = e.nextPosture();
            sx += previous[2];
            sy += p[2];
            sxy += previous[2] * p[2];
            sxx += previous[2] * previous[2];
            syy += p[2] * p[2];
            previous = p;
        }
        double cov = sxy / SAMPLES - sx * sy / ((double) SAMPLES * SAMPLES);
        double corr = cov / Math.sqrt((sxx / SAMPLES - sx * sx / ((double) SAMPLES * SAMPLES))
                * (syy / SAMPLES - sy * sy / ((double) SAMPLES * SAMPLES)));
        assertEquals(0, corr, 0.03);
    }

    @Test
    void sameSeed_samePostures() {
        Exploration a = new Exploration(3, new SeededRandom(9));
        Exploration b = new Exploration(3, new SeededRandom(9));
        for (int i = 0; i < 10; i++) {
            assertArrayEquals(a.nextPosture(), b.nextPosture());
        }
    }

    @Test
    void badArguments_throwNamingThem() {
        SeededRandom rng = new SeededRandom(1);
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class, () -> new Exploration(0, rng));
        assertEquals("joints must be >= 1, got 0", e.getMessage());
        e = assertThrows(IllegalArgumentException.class, () -> new Exploration(2, 0, rng));
        assertTrue(e.getMessage().startsWith("dispersion"), e.getMessage());
        assertThrows(IllegalArgumentException.class, () -> new Exploration(2, Double.NaN, rng));
        assertThrows(IllegalArgumentException.class, () -> new Exploration(2, -1, rng));
        assertThrows(IllegalArgumentException.class, () -> Exploration.paperDispersion(0));
        assertThrows(NullPointerException.class, () -> new Exploration(2, null));
    }
}
