package io.github.cnl.tasks.arm;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.cnl.core.SeededRandom;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.EnumSource;

class ReachableZoneTest {

    private static final int SAMPLES = 4000;

    @Test
    void equalSegments_twoOrMoreJoints_isTheDiskOfTheArmLength() {
        for (int n : new int[] {2, 3, 30}) {
            ReachableZone z = PlanarArm.equalSegments(n, 50).reachableZone();
            assertEquals(0, z.innerRadius(), 1e-12, "n = " + n);
            assertEquals(50, z.outerRadius(), 1e-12, "n = " + n);
            assertEquals(100, z.diameter(), 1e-12, "n = " + n);
        }
    }

    @Test
    void oneLongSegment_leavesAHoleAroundTheBase() {
        ReachableZone z = new PlanarArm(new double[] {10, 30}).reachableZone();
        assertEquals(20, z.innerRadius(), 1e-12);
        assertEquals(40, z.outerRadius(), 1e-12);
        assertEquals(80, z.diameter(), 1e-12);
        assertFalse(z.contains(new Point2(19, 0)));
        assertTrue(z.contains(new Point2(0, -20)));
        assertTrue(z.contains(new Point2(0, 40)));
        assertFalse(z.contains(new Point2(40.01, 0)));
    }

    @Test
    void oneJoint_isACircle() {
        ReachableZone z = PlanarArm.equalSegments(1, 5).reachableZone();
        assertEquals(5, z.innerRadius(), 1e-12);
        assertEquals(5, z.outerRadius(), 1e-12);
        Point2 p = z.sample(GoalSampling.AREA, new SeededRandom(1));
        assertEquals(5, p.norm(), 1e-12);
    }

    @ParameterizedTest
    @EnumSource(GoalSampling.class)
    void sample_staysInTheZone(GoalSampling how) {
        SeededRandom rng = new SeededRandom(11);
        ReachableZone disk = new ReachableZone(0, 50);
        ReachableZone annulus = new ReachableZone(20, 40);
        for (int i = 0; i < SAMPLES; i++) {
            assertTrue(disk.contains(disk.sample(how, rng)));
            assertTrue(annulus.contains(annulus.sample(how, rng)));
        }
    }

    @Test
    void sampleByArea_putsAQuarterOfTheGoalsInsideHalfTheRadius() {
        assertEquals(0.25, fractionWithin(new ReachableZone(0, 50), GoalSampling.AREA, 25), 0.03);
    }

    @Test
    void sampleByRadius_putsHalfTheGoalsInsideHalfTheRadius() {
        assertEquals(0.5, fractionWithin(new ReachableZone(0, 50), GoalSampling.RADIUS, 25), 0.03);
    }

    @Test
    void sampleOfAnAnnulus_followsTheAreaOrTheRadius() {
        ReachableZone annulus = new ReachableZone(20, 40);
        // area within r = 30: (30² − 20²) / (40² − 20²) = 5/12; radius: (30 − 20) / (40 − 20) = 1/2
        assertEquals(5.0 / 12, fractionWithin(annulus, GoalSampling.AREA, 30), 0.03);
        assertEquals(0.5, fractionWithin(annulus, GoalSampling.RADIUS, 30), 0.03);
    }

    @ParameterizedTest
    @EnumSource(GoalSampling.class)
    void sample_hasUniformDirection(GoalSampling how) {
        SeededRandom rng = new SeededRandom(5);
        ReachableZone z = new ReachableZone(0, 50);
        int[] quadrants = new int[4];
        for (int i = 0; i < SAMPLES; i++) {
            Point2 p = z.sample(how, rng);
            quadrants[(p.x() >= 0 ? 0 : 1) + (p.y() >= 0 ? 0 : 2)]++;
        }
        for (int q : quadrants) {
            assertEquals(0.25, (double) q / SAMPLES, 0.03);
        }
    }

    @Test
    void sample_sameSeed_sameGoals() {
        ReachableZone z = new ReachableZone(0, 50);
        SeededRandom a = new SeededRandom(3);
        SeededRandom b = new SeededRandom(3);
        for (int i = 0; i < 10; i++) {
            assertEquals(z.sample(GoalSampling.AREA, a), z.sample(GoalSampling.AREA, b));
        }
    }

    @Test
    void badRadii_throwNamingTheArgument() {
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class, () -> new ReachableZone(0, 0));
        assertTrue(e.getMessage().startsWith("outerRadius"), e.getMessage());
        e = assertThrows(IllegalArgumentException.class, () -> new ReachableZone(-1, 10));
        assertTrue(e.getMessage().startsWith("innerRadius"), e.getMessage());
        e = assertThrows(IllegalArgumentException.class, () -> new ReachableZone(11, 10));
        assertTrue(e.getMessage().startsWith("innerRadius"), e.getMessage());
        assertThrows(IllegalArgumentException.class, () -> new ReachableZone(0, Double.POSITIVE_INFINITY));
        assertThrows(IllegalArgumentException.class, () -> new ReachableZone(Double.NaN, 10));
    }

    @Test
    void sample_nullArguments_throw() {
        ReachableZone z = new ReachableZone(0, 1);
        assertThrows(NullPointerException.class, () -> z.sample(null, new SeededRandom(1)));
        assertThrows(NullPointerException.class, () -> z.sample(GoalSampling.AREA, null));
    }

    private static double fractionWithin(ReachableZone zone, GoalSampling how, double radius) {
        SeededRandom rng = new SeededRandom(7);
        int inside = 0;
        for (int i = 0; i < SAMPLES; i++) {
            if (zone.sample(how, rng).norm() < radius) {
                inside++;
            }
        }
        return (double) inside / SAMPLES;
    }
}
