package io.github.cnl.reach;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.cnl.core.SeededRandom;
import io.github.cnl.tasks.arm.PlanarArm;
import io.github.cnl.tasks.arm.SpatialArm;
import io.github.cnl.tasks.arm.SpatialReach;
import org.junit.jupiter.api.Test;

/** The nearest reachable point of a spatial arm's volume: in the volume, and no point of it nearer. */
class SpatialReachableSetTest {

    @Test
    void theNearestPoint_liesInTheVolume_andNoPointOfItIsNearer() {
        for (int n : new int[] {3, 4, 7, 30}) {
            SpatialReach reach = new SpatialReach(n, 50);
            SpatialReachableSet set = SpatialReachableSet.of(reach);
            SeededRandom rng = new SeededRandom(SeededRandom.derive(271, n));
            double[][] inside = new double[4000][];
            for (int i = 0; i < inside.length; i++) {
                inside[i] = reach.sample(rng);
            }
            int outside = 0;
            for (int t = 0; t < 400; t++) {
                double[] p = {120 * rng.nextDouble() - 60, 120 * rng.nextDouble() - 60, 120 * rng.nextDouble() - 60};
                if (t % 4 == 0) {
                    p[0] *= 0.1;
                    p[1] *= 0.1;
                    p[2] *= 0.5;
                }
                double[] q = set.nearest(p);
                assertTrue(reach.contains(q), n + " joints: " + java.util.Arrays.toString(q));
                if (reach.contains(p)) {
                    assertArrayEquals(p, q);
                    continue;
                }
                outside++;
                double nearestSample = Double.POSITIVE_INFINITY;
                for (double[] s : inside) {
                    nearestSample = Math.min(nearestSample, Vectors.distance(p, s));
                }
                assertTrue(nearestSample >= Vectors.distance(p, q) - 1e-9, n + " joints, " + java.util.Arrays.toString(p));
            }
            assertTrue(outside > 100, "outside points tried: " + outside);
        }
    }

    @Test
    void theHoleOfThreeJoints_isLeftForItsBorder() {
        SpatialReachableSet set = SpatialReachableSet.of(new SpatialReach(3, 30));
        assertArrayEquals(new double[] {10, 0, 0}, set.nearest(new double[] {1, 0, 0}), 1e-12);
        // l = 10, R = 20: the radial projection from the far side of C, (−l, 0) in the meridian half-plane.
        double e = Math.hypot(13, 1);
        assertArrayEquals(new double[] {0, -10 + 20 * 13 / e, -20 / e}, set.nearest(new double[] {0, 3, -1}), 1e-12);
    }

    @Test
    void ofAnArm_givesItsSet_andMalformedPointsAreRefused() {
        ReachableSet planar = ReachableSet.of(PlanarArm.equalSegments(3));
        assertEquals(2, planar.dimension());
        ReachableSet spatial = ReachableSet.of(new SpatialArm(5, 50));
        assertEquals(3, spatial.dimension());
        assertEquals(100, spatial.diameter());
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class,
                () -> spatial.nearest(new double[] {1, 2}));
        assertTrue(e.getMessage().contains("point"), e.getMessage());
        assertThrows(IllegalArgumentException.class, () -> spatial.contains(new double[] {1, Double.NaN, 0}));
    }
}
