package io.github.cnl.tasks.arm;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;

import io.github.cnl.core.SeededRandom;
import net.jqwik.api.ForAll;
import net.jqwik.api.Property;
import net.jqwik.api.constraints.IntRange;
import org.junit.jupiter.api.Test;

class KdTree2Test {

    /** The reference: a scan for the smallest dx² + dy², the earliest index on a tie. */
    private static int bruteForce(double[] xs, double[] ys, double x, double y) {
        int best = -1;
        double bestDistance = Double.POSITIVE_INFINITY;
        for (int i = 0; i < xs.length; i++) {
            double dx = x - xs[i];
            double dy = y - ys[i];
            double d = dx * dx + dy * dy;
            if (d < bestDistance) {
                bestDistance = d;
                best = i;
            }
        }
        return best;
    }

    @Property(tries = 200)
    void nearest_continuousPoints_matchesBruteForce(@ForAll long seed, @ForAll @IntRange(min = 1, max = 300) int n) {
        SeededRandom rng = new SeededRandom(seed);
        double[] xs = new double[n];
        double[] ys = new double[n];
        for (int i = 0; i < n; i++) {
            xs[i] = 100 * rng.nextDouble() - 50;
            ys[i] = 10 * rng.nextGaussian();
        }
        KdTree2 tree = KdTree2.build(xs, ys);
        for (int q = 0; q < 50; q++) {
            double x = 120 * rng.nextDouble() - 60;
            double y = 40 * rng.nextDouble() - 20;
            assertEquals(bruteForce(xs, ys, x, y), tree.nearest(x, y), "query (" + x + ", " + y + ")");
        }
    }

    /** Points and queries on a coarse integer grid: many duplicates and equidistant points. */
    @Property(tries = 200)
    void nearest_gridPointsWithTies_matchesBruteForceAndItsTieBreak(@ForAll long seed,
            @ForAll @IntRange(min = 1, max = 200) int n, @ForAll @IntRange(min = 1, max = 6) int grid) {
        SeededRandom rng = new SeededRandom(seed);
        double[] xs = new double[n];
        double[] ys = new double[n];
        for (int i = 0; i < n; i++) {
            xs[i] = rng.nextInt(grid) - grid / 2;
            ys[i] = rng.nextInt(grid) == 0 ? -0.0 : rng.nextInt(grid);
        }
        KdTree2 tree = KdTree2.build(xs, ys);
        for (int q = 0; q < 40; q++) {
            double x = (rng.nextInt(4 * grid) - 2 * grid) / 2.0;
            double y = (rng.nextInt(4 * grid) - 2 * grid) / 2.0;
            assertEquals(bruteForce(xs, ys, x, y), tree.nearest(x, y), "query (" + x + ", " + y + ")");
        }
    }

    @Test
    void nearest_duplicatePoints_returnsTheSmallestIndex() {
        KdTree2 tree = KdTree2.build(new double[] {3, 1, 1, 1}, new double[] {0, 2, 2, 2});
        assertEquals(1, tree.nearest(1, 2));
        assertEquals(1, tree.nearest(0.9, 2.2));
        assertEquals(0, tree.nearest(3, 0));
    }

    @Test
    void nearest_equidistantPoints_returnsTheSmallestIndex() {
        // (0, 1), (1, 0), (0, -1), (-1, 0) are all at distance 1 from the origin
        KdTree2 tree = KdTree2.build(new double[] {0, 1, 0, -1}, new double[] {1, 0, -1, 0});
        assertEquals(0, tree.nearest(0, 0));
        KdTree2 reversed = KdTree2.build(new double[] {-1, 0, 1, 0}, new double[] {0, -1, 0, 1});
        assertEquals(0, reversed.nearest(0, 0));
    }

    @Test
    void nearest_onePoint_isAlwaysIt() {
        KdTree2 tree = KdTree2.build(new double[] {5}, new double[] {-5});
        assertEquals(1, tree.size());
        assertEquals(0, tree.nearest(1e6, 1e6));
    }

    @Test
    void build_copiesTheArrays() {
        double[] xs = {0, 10};
        double[] ys = {0, 0};
        KdTree2 tree = KdTree2.build(xs, ys);
        xs[0] = 100;
        assertEquals(0, tree.nearest(1, 0));
    }

    @Test
    void build_badInput_throws() {
        assertEquals("points must be >= 1, got 0",
                assertThrows(IllegalArgumentException.class, () -> KdTree2.build(new double[0], new double[0]))
                        .getMessage());
        assertEquals("xs and ys must have the same length, got 2 and 1",
                assertThrows(IllegalArgumentException.class,
                        () -> KdTree2.build(new double[] {0, 1}, new double[] {0})).getMessage());
        assertThrows(IllegalArgumentException.class,
                () -> KdTree2.build(new double[] {0, Double.NaN}, new double[] {0, 1}));
        assertThrows(IllegalArgumentException.class,
                () -> KdTree2.build(new double[] {0}, new double[] {Double.POSITIVE_INFINITY}));
        assertThrows(NullPointerException.class, () -> KdTree2.build(null, new double[] {0}));
    }

    @Test
    void nearest_nonFiniteQuery_throws() {
        KdTree2 tree = KdTree2.build(new double[] {0}, new double[] {0});
        assertThrows(IllegalArgumentException.class, () -> tree.nearest(Double.NaN, 0));
        assertThrows(IllegalArgumentException.class, () -> tree.nearest(0, Double.NEGATIVE_INFINITY));
    }
}
