package io.github.cnl.tasks.arm;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Nested;
import org.junit.jupiter.api.Test;

class PlanarArmTest {

    private static final double EPS = 1e-12;

    @Nested
    class EndEffector {

        @Test
        void allAnglesZero_reachesSumOfLengths() {
            PlanarArm arm = new PlanarArm(new double[] {1, 2, 3.5});
            Point2 p = arm.endEffector(new double[3]);
            assertEquals(6.5, p.x(), EPS);
            assertEquals(0, p.y(), EPS);
        }

        @Test
        void twoJoints_firstQuarterTurn_pointsUp() {
            PlanarArm arm = PlanarArm.equalSegments(2, 50);
            Point2 p = arm.endEffector(new double[] {Math.PI / 2, 0});
            assertEquals(0, p.x(), EPS);
            assertEquals(50, p.y(), EPS);
        }

        @Test
        void twoEqualSegments_folded_isAtTheBase() {
            PlanarArm arm = PlanarArm.equalSegments(2, 50);
            Point2 p = arm.endEffector(new double[] {0, Math.PI});
            assertEquals(0, p.x(), EPS);
            assertEquals(0, p.y(), EPS);
        }

        @Test
        void threeJoints_twoQuarterTurns_drawThreeSidesOfASquare() {
            PlanarArm arm = PlanarArm.equalSegments(3, 30);
            Point2 p = arm.endEffector(new double[] {0, Math.PI / 2, Math.PI / 2});
            assertEquals(0, p.x(), EPS);
            assertEquals(10, p.y(), EPS);
        }

        @Test
        void unequalSegments_rightAngle_addsLegs() {
            PlanarArm arm = new PlanarArm(new double[] {1, 2});
            Point2 p = arm.endEffector(new double[] {0, Math.PI / 2});
            assertEquals(1, p.x(), EPS);
            assertEquals(2, p.y(), EPS);
        }

        @Test
        void anglesAreRelative_eachJointAddsToTheOnesBefore() {
            PlanarArm arm = new PlanarArm(new double[] {3, 4});
            // absolute angles 0.3 and 0.3 - 0.5 = -0.2
            Point2 p = arm.endEffector(new double[] {0.3, -0.5});
            assertEquals(3 * Math.cos(0.3) + 4 * Math.cos(-0.2), p.x(), EPS);
            assertEquals(3 * Math.sin(0.3) + 4 * Math.sin(-0.2), p.y(), EPS);
        }

        @Test
        void wrongNumberOfAngles_throwsNamingAngles() {
            PlanarArm arm = PlanarArm.equalSegments(3);
            IllegalArgumentException e = assertThrows(IllegalArgumentException.class,
                    () -> arm.endEffector(new double[2]));
            assertTrue(e.getMessage().contains("angles") && e.getMessage().contains("3"), e.getMessage());
        }

        @Test
        void nonFiniteAngle_throws() {
            PlanarArm arm = PlanarArm.equalSegments(2);
            assertThrows(IllegalArgumentException.class, () -> arm.endEffector(new double[] {0, Double.NaN}));
            assertThrows(IllegalArgumentException.class,
                    () -> arm.endEffector(new double[] {Double.POSITIVE_INFINITY, 0}));
        }

        @Test
        void nullAngles_throwsNpeNamingAngles() {
            PlanarArm arm = PlanarArm.equalSegments(2);
            NullPointerException e = assertThrows(NullPointerException.class, () -> arm.endEffector(null));
            assertEquals("angles", e.getMessage());
        }
    }

    @Nested
    class JointPositions {

        @Test
        void square_givesEveryCorner() {
            PlanarArm arm = PlanarArm.equalSegments(3, 30);
            double[] xs = new double[4];
            double[] ys = new double[4];
            arm.jointPositions(new double[] {0, Math.PI / 2, Math.PI / 2}, xs, ys);
            assertArrayEquals(new double[] {0, 10, 10, 0}, xs, EPS);
            assertArrayEquals(new double[] {0, 0, 10, 10}, ys, EPS);
        }

        @Test
        void tooShortOutput_throwsNamingIt() {
            PlanarArm arm = PlanarArm.equalSegments(3);
            IllegalArgumentException e = assertThrows(IllegalArgumentException.class,
                    () -> arm.jointPositions(new double[3], new double[4], new double[3]));
            assertTrue(e.getMessage().startsWith("ys"), e.getMessage());
            e = assertThrows(IllegalArgumentException.class,
                    () -> arm.jointPositions(new double[3], new double[3], new double[4]));
            assertTrue(e.getMessage().startsWith("xs"), e.getMessage());
        }

        @Test
        void longerOutput_leavesTheRestUntouched() {
            PlanarArm arm = PlanarArm.equalSegments(2, 2);
            double[] xs = {7, 7, 7, 7};
            double[] ys = {7, 7, 7, 7};
            arm.jointPositions(new double[2], xs, ys);
            assertArrayEquals(new double[] {0, 1, 2, 7}, xs, EPS);
            assertArrayEquals(new double[] {0, 0, 0, 7}, ys, EPS);
        }
    }

    @Test
    void equalSegments_splitsTheLength() {
        PlanarArm arm = PlanarArm.equalSegments(4, 10);
        assertEquals(4, arm.joints());
        assertEquals(10, arm.totalLength(), EPS);
        for (int k = 0; k < 4; k++) {
            assertEquals(2.5, arm.segmentLength(k));
        }
    }

    @Test
    void equalSegments_defaultLength_is50() {
        assertEquals(50, PlanarArm.equalSegments(6).totalLength(), EPS);
    }

    @Test
    void constructor_copiesTheLengths() {
        double[] lengths = {1, 2};
        PlanarArm arm = new PlanarArm(lengths);
        lengths[0] = 100;
        assertEquals(1, arm.segmentLength(0));
        arm.segmentLengths()[1] = 100;
        assertEquals(2, arm.segmentLength(1));
    }

    @Test
    void badLengths_throwNamingTheArgument() {
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class,
                () -> new PlanarArm(new double[] {1, 0}));
        assertTrue(e.getMessage().startsWith("segmentLengths[1]"), e.getMessage());
        assertThrows(IllegalArgumentException.class, () -> new PlanarArm(new double[] {1, Double.NaN}));
        assertThrows(IllegalArgumentException.class, () -> new PlanarArm(new double[] {Double.POSITIVE_INFINITY}));
        assertThrows(IllegalArgumentException.class, () -> new PlanarArm(new double[] {-1}));
        e = assertThrows(IllegalArgumentException.class, () -> new PlanarArm(new double[0]));
        assertTrue(e.getMessage().startsWith("segmentLengths"), e.getMessage());
    }

    @Test
    void badEqualSegments_throwNamingTheArgument() {
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class,
                () -> PlanarArm.equalSegments(0, 50));
        assertEquals("joints must be >= 1, got 0", e.getMessage());
        e = assertThrows(IllegalArgumentException.class, () -> PlanarArm.equalSegments(2, -1));
        assertTrue(e.getMessage().startsWith("totalLength"), e.getMessage());
    }

    @Test
    void segmentLength_outOfRange_throws() {
        PlanarArm arm = PlanarArm.equalSegments(2);
        assertThrows(IndexOutOfBoundsException.class, () -> arm.segmentLength(2));
        assertThrows(IndexOutOfBoundsException.class, () -> arm.segmentLength(-1));
    }

    @Test
    void equals_comparesLengths() {
        assertEquals(PlanarArm.equalSegments(2, 4), new PlanarArm(new double[] {2, 2}));
        assertEquals(PlanarArm.equalSegments(2, 4).hashCode(), new PlanarArm(new double[] {2, 2}).hashCode());
    }

    @Test
    void jacobian_matchesCentralFiniteDifferencesOfThePosition() {
        PlanarArm arm = new PlanarArm(new double[] {3, 2, 1.5, 0.5});
        double[] theta = {0.3, -1.1, 2.0, 0.7};
        double[][] j = arm.jacobian(theta);
        double h = 1e-6;
        for (int k = 0; k < theta.length; k++) {
            double[] plus = theta.clone();
            double[] minus = theta.clone();
            plus[k] += h;
            minus[k] -= h;
            double[] a = arm.position(plus);
            double[] b = arm.position(minus);
            for (int i = 0; i < 2; i++) {
                assertEquals((a[i] - b[i]) / (2 * h), j[i][k], 1e-7, "d x_" + i + " / d theta_" + k);
            }
        }
        assertEquals(2, arm.taskDimension());
    }
}
