package io.github.cnl.tasks.arm;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.cnl.core.SeededRandom;
import java.util.Arrays;
import org.junit.jupiter.api.Test;

/**
 * The reachable volume of the spatial arm, found rather than assumed: every posture lands in it,
 * every point drawn in it is reached by damped least squares on the exact model, nothing outside
 * is reached closer than the bound allows, and the goals are uniform in it.
 */
class SpatialReachTest {

    private static final double L = 50;

    @Test
    void everyPosture_endsInTheRegion() {
        SeededRandom rng = new SeededRandom(11);
        for (int n = SpatialReach.MIN_JOINTS; n <= SpatialReach.MAX_JOINTS; n++) {
            SpatialArm arm = new SpatialArm(n, L);
            SpatialReach reach = SpatialReach.of(arm);
            Exploration paper = new Exploration(n, rng);
            int joints = n;
            for (int t = 0; t < 4000; t++) {
                double[] uniform = arm.position(SpatialArmTest.random(rng, n));
                assertTrue(reach.contains(uniform), () -> "n=" + joints + " " + Arrays.toString(uniform));
                double[] explored = arm.position(paper.nextPosture());
                assertTrue(reach.contains(explored), () -> "n=" + joints + " " + Arrays.toString(explored));
            }
        }
    }

    @Test
    void sampledPoints_areReachedByExactDampedLeastSquares() {
        SeededRandom goals = new SeededRandom(12);
        SeededRandom starts = new SeededRandom(13);
        for (int n = SpatialReach.MIN_JOINTS; n <= SpatialReach.MAX_JOINTS; n++) {
            SpatialArm arm = new SpatialArm(n, L);
            SpatialReach reach = SpatialReach.of(arm);
            int points = n <= 6 ? 40 : 12;
            for (int t = 0; t < points; t++) {
                double[] goal = reach.sample(goals);
                double closest = ExactReaching.closest(arm, goal, 60, 1e-6, starts);
                int joints = n;
                assertTrue(closest <= 1e-6, () -> "n=" + joints + " goal " + Arrays.toString(goal) + " missed by " + closest);
            }
        }
    }

    @Test
    void pointsOutside_areNotReachedCloserThanTheBound() {
        SeededRandom rng = new SeededRandom(14);
        for (int n : new int[] {3, 4, 5, 8}) {
            SpatialArm arm = new SpatialArm(n, L);
            SpatialReach reach = SpatialReach.of(arm);
            double l = L / n;
            double r = (n - 1) * l;
            int tried = 0;
            while (tried < 15) {
                double[] p = {L * (2 * rng.nextDouble() - 1), L * (2 * rng.nextDouble() - 1), L * (2 * rng.nextDouble() - 1)};
                if (reach.contains(p) || Math.sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]) > L) {
                    continue;
                }
                tried++;
                double rho = Math.hypot(p[0], p[1]);
                // Every reachable q is within R of the circle C and, with 3 joints, at least R from its
                // farthest point; both distances are 1-Lipschitz in q.
                double bound = Math.max(Math.hypot(rho - l, p[2]) - r, n == 3 ? r - Math.hypot(rho + l, p[2]) : 0);
                assertTrue(bound > 0);
                double closest = ExactReaching.closest(arm, p, 10, 0, rng);
                assertTrue(closest >= bound - 1e-9, "n=" + n + " " + Arrays.toString(p) + ": " + closest + " < " + bound);
            }
        }
    }

    @Test
    void radialDistribution_isThatOfUniformPointsInTheVolume() {
        SeededRandom rng = new SeededRandom(15);
        int count = 20_000;
        double threshold = 1.95 / Math.sqrt(count);
        for (int n : new int[] {3, 4, 6, 10, 30}) {
            SpatialReach reach = new SpatialReach(n, L);
            double[] radii = new double[count];
            for (int i = 0; i < count; i++) {
                double[] p = reach.sample(rng);
                assertTrue(reach.contains(p));
                radii[i] = Math.sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
            }
            RadialLaw law = new RadialLaw(reach);
            double d = law.ksDistance(radii);
            assertTrue(d < threshold, "n=" + n + ": KS distance " + d + " >= " + threshold);
            if (n <= 6) {
                double[] ball = new double[count];
                for (int i = 0; i < count; i++) {
                    ball[i] = L * Math.cbrt(rng.nextDouble());
                }
                assertTrue(law.ksDistance(ball) > 5 * threshold, "n=" + n + ": the test tells the ball from the volume");
            }
        }
    }

    @Test
    void sphereFraction_isTheShareOfUniformDirectionsInside() {
        SeededRandom rng = new SeededRandom(16);
        for (int n : new int[] {3, 4, 7}) {
            SpatialReach reach = new SpatialReach(n, L);
            for (double r : new double[] {0.5, 10, 17, 20, 30, 40, 45, 49.5}) {
                int inside = 0;
                int count = 20_000;
                for (int i = 0; i < count; i++) {
                    double cos = 2 * rng.nextDouble() - 1;
                    double sin = Math.sqrt(1 - cos * cos);
                    double phi = Angles.TWO_PI * rng.nextDouble();
                    if (reach.contains(new double[] {r * sin * Math.cos(phi), r * sin * Math.sin(phi), r * cos})) {
                        inside++;
                    }
                }
                assertEquals(reach.sphereFraction(r), (double) inside / count, 0.015, "n=" + n + " r=" + r);
            }
        }
    }

    @Test
    void shape_landmarks() {
        SpatialReach four = new SpatialReach(4, L);
        assertTrue(four.contains(new double[] {0, 0, 0}), "4 joints reach the base");
        double axis = 12.5 * Math.sqrt(8);
        assertTrue(four.contains(new double[] {0, 0, axis}));
        assertFalse(four.contains(new double[] {0, 0, axis + 1e-6}), "near the axis, up to l sqrt((n-1)^2 - 1) only");
        assertTrue(four.contains(new double[] {12.5, 0, 37.5}), "the highest point, R above the circle");
        assertTrue(four.contains(new double[] {0, -50, 0}));
        assertFalse(four.contains(new double[] {0, -50.001, 0}));
        assertEquals(37.5, four.maxHeight());
        assertEquals(0, four.innerRadius());
        assertEquals(100, four.diameter());
        assertEquals(50, four.maxDistanceFromAxis(0), 1e-12);
        assertEquals(12.5, four.maxDistanceFromAxis(37.5), 1e-12);
        assertTrue(Double.isNaN(four.maxDistanceFromAxis(38)));

        SpatialReach three = new SpatialReach(3, L);
        double l = L / 3;
        assertFalse(three.contains(new double[] {0, 0, 0}), "3 joints: a hole about the base");
        assertFalse(three.contains(new double[] {0, 0.99 * l, 0}));
        assertTrue(three.contains(new double[] {0, l, 0}));
        assertTrue(three.contains(new double[] {0, 0, Math.sqrt(3) * l}), "the hole ends on the axis at sqrt(3) l");
        assertFalse(three.contains(new double[] {0, 0, 0.99 * Math.sqrt(3) * l}));
        assertEquals(l, three.innerRadius());
        assertEquals(0, three.sphereFraction(0.99 * l));
        assertEquals(1, three.sphereFraction(Math.sqrt(3) * l), 1e-12);
        assertEquals(1, four.sphereFraction(0));
        assertEquals(0, four.sphereFraction(L), 1e-12);
        assertFalse(four.contains(new double[] {0, 0}));
        assertFalse(four.contains(new double[] {Double.NaN, 0, 0}));
    }

    @Test
    void jointCountsWithoutACharacterisedVolume_areRefused() {
        assertEquals("joints must be in [3, 30] for a spatial arm task, got 1: with 1 joint the end effector reaches"
                + " only a circle, not a volume", message(1));
        assertEquals("joints must be in [3, 30] for a spatial arm task, got 2: with 2 joints the end effector reaches"
                + " only a surface (a horn torus), not a volume", message(2));
        assertEquals("joints must be in [3, 30] for a spatial arm task (the range whose reachable volume was"
                + " characterised), got 31", message(31));
        assertThrows(IllegalArgumentException.class, () -> new SpatialReach(0, L));
        assertThrows(IllegalArgumentException.class, () -> new SpatialReach(4, 0));
        assertThrows(IllegalArgumentException.class, () -> new SpatialReach(4, L).sphereFraction(-1));
    }

    private static String message(int joints) {
        return assertThrows(IllegalArgumentException.class, () -> new SpatialReach(joints, L)).getMessage();
    }

    /** The law of the distance from the base of a point uniform in the region: density ∝ r² × sphereFraction(r). */
    private static final class RadialLaw {
        private static final int STEPS = 20_000;
        private final double[] cdf = new double[STEPS + 1];
        private final double step;

        RadialLaw(SpatialReach reach) {
            step = reach.outerRadius() / STEPS;
            double previous = 0;
            for (int i = 1; i <= STEPS; i++) {
                double a = (i - 1) * step;
                double b = i * step;
                double m = (a + b) / 2;
                double density = (density(reach, a) + 4 * density(reach, m) + density(reach, b)) / 6;
                cdf[i] = cdf[i - 1] + density * step;
                previous = cdf[i];
            }
            for (int i = 0; i <= STEPS; i++) {
                cdf[i] /= previous;
            }
        }

        private static double density(SpatialReach reach, double r) {
            return r * r * reach.sphereFraction(r);
        }

        double at(double r) {
            double x = r / step;
            int i = (int) Math.min(STEPS - 1, Math.floor(x));
            double f = x - i;
            return cdf[i] + f * (cdf[i + 1] - cdf[i]);
        }

        double ksDistance(double[] sample) {
            double[] s = sample.clone();
            Arrays.sort(s);
            double d = 0;
            for (int i = 0; i < s.length; i++) {
                double f = at(s[i]);
                d = Math.max(d, Math.max(Math.abs(f - (double) i / s.length), Math.abs(f - (double) (i + 1) / s.length)));
            }
            return d;
        }
    }
}
