package io.github.cnl.tasks.arm;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.cnl.core.SeededRandom;
import org.junit.jupiter.api.Test;

class SpatialArmTest {

    private static final double EPS = 1e-12;

    @Test
    void outstretched_alongX_andJoint1TurnsAboutZ() {
        SpatialArm arm = SpatialArm.of(4);
        assertArrayEquals(new double[] {50, 0, 0}, arm.position(new double[4]), EPS);
        assertArrayEquals(new double[] {0, 50, 0}, arm.position(new double[] {Math.PI / 2, 0, 0, 0}), EPS);
        assertEquals(12.5, arm.segmentLength());
        assertEquals(3, arm.taskDimension());
        assertTrue(arm.yaw(1));
        assertFalse(arm.yaw(2));
        assertTrue(arm.yaw(3));
    }

    @Test
    void pitchTurnsAboutLocalY_thenYawAboutTheTurnedZ() {
        SpatialArm two = new SpatialArm(2, 2);
        // R_y(π/2) sends x to −z: the second segment points down.
        assertArrayEquals(new double[] {1, 0, -1}, two.position(new double[] {0, Math.PI / 2}), EPS);
        SpatialArm three = new SpatialArm(3, 3);
        // After the pitch, the local z axis is the world x: a yaw of π/2 then sends the segment along y.
        assertArrayEquals(new double[] {1, 1, -1}, three.position(new double[] {0, Math.PI / 2, Math.PI / 2}), EPS);
        // A yaw at joint 1 turns the whole arm about the world z.
        assertArrayEquals(new double[] {-1, 1, -1},
                three.position(new double[] {Math.PI / 2, Math.PI / 2, Math.PI / 2}), EPS);
    }

    @Test
    void jointPositions_segmentsOfEqualLength_theFirstHorizontal() {
        SpatialArm arm = new SpatialArm(7, 21);
        SeededRandom rng = new SeededRandom(1);
        for (int t = 0; t < 100; t++) {
            double[] posture = random(rng, 7);
            double[][] points = arm.jointPositions(posture);
            assertEquals(8, points.length);
            assertArrayEquals(new double[3], points[0]);
            assertEquals(0, points[1][2], EPS, "segment 1 lies in the plane z = 0");
            for (int k = 1; k <= 7; k++) {
                assertEquals(3, distance(points[k - 1], points[k]), 1e-12);
            }
            assertArrayEquals(points[7], arm.position(posture));
        }
    }

    @Test
    void negatingThePitches_mirrorsTheArmInZ() {
        SpatialArm arm = new SpatialArm(6, 50);
        SeededRandom rng = new SeededRandom(2);
        for (int t = 0; t < 50; t++) {
            double[] posture = random(rng, 6);
            double[] mirrored = posture.clone();
            for (int k = 1; k < 6; k += 2) {
                mirrored[k] = -mirrored[k];
            }
            double[] p = arm.position(posture);
            assertArrayEquals(new double[] {p[0], p[1], -p[2]}, arm.position(mirrored), 1e-12);
        }
    }

    @Test
    void jacobian_matchesCentralFiniteDifferences() {
        SeededRandom rng = new SeededRandom(3);
        for (int n = 1; n <= 12; n++) {
            SpatialArm arm = new SpatialArm(n, 50);
            for (int t = 0; t < 20; t++) {
                double[] posture = random(rng, n);
                double[][] j = arm.jacobian(posture);
                assertEquals(3, j.length);
                double h = 1e-6;
                for (int k = 0; k < n; k++) {
                    double[] plus = posture.clone();
                    double[] minus = posture.clone();
                    plus[k] += h;
                    minus[k] -= h;
                    double[] a = arm.position(plus);
                    double[] b = arm.position(minus);
                    for (int i = 0; i < 3; i++) {
                        assertEquals((a[i] - b[i]) / (2 * h), j[i][k], 1e-6, "n=" + n + " d" + i + "/dθ" + (k + 1));
                    }
                }
            }
        }
    }

    @Test
    void badInput_isRefusedByName() {
        SpatialArm arm = SpatialArm.of(3);
        assertEquals("posture must hold 3 angles (one per joint), got 2",
                assertThrows(IllegalArgumentException.class, () -> arm.position(new double[2])).getMessage());
        assertEquals("posture[1] must be finite, got NaN", assertThrows(IllegalArgumentException.class,
                () -> arm.jacobian(new double[] {0, Double.NaN, 0})).getMessage());
        assertEquals("joints must be >= 1, got 0",
                assertThrows(IllegalArgumentException.class, () -> new SpatialArm(0, 1)).getMessage());
        assertEquals("totalLength must be finite and > 0, got -1.0",
                assertThrows(IllegalArgumentException.class, () -> new SpatialArm(2, -1)).getMessage());
        assertThrows(IllegalArgumentException.class, () -> arm.yaw(4));
    }

    static double[] random(SeededRandom rng, int n) {
        double[] posture = new double[n];
        for (int k = 0; k < n; k++) {
            posture[k] = Angles.TWO_PI * rng.nextDouble() - Math.PI;
        }
        return posture;
    }

    static double distance(double[] a, double[] b) {
        return Math.sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]));
    }
}
