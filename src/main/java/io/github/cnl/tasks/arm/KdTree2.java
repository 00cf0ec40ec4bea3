package io.github.cnl.tasks.arm;

import java.util.Arrays;
import java.util.Objects;

/**
 * A static 2-d tree over points of the plane, for exact nearest-neighbour queries.
 *
 * <p>Built in O(N log N): the indices are sorted once by x and once by y (ties by index, so that
 * the order is total), and each node splits its points at the median of the axis along which they
 * spread most; the other sorted order is split by a stable partition. A query returns the index
 * of the point at the smallest Euclidean distance, the smallest index among equally near points,
 * exactly as a linear scan computing {@code dx * dx + dy * dy} would.
 *
 * <p>Immutable and safe to query from several threads.
 */
final class KdTree2 {

    private static final byte X = 0;
    private static final byte Y = 1;

    private final double[] xs;
    private final double[] ys;
    /** The point index at each node; the node of range [lo, hi) sits at (lo + hi) >>> 1. */
    private final int[] nodes;
    /** The split axis at each node. */
    private final byte[] axes;

    private KdTree2(double[] xs, double[] ys) {
        this.xs = xs;
        this.ys = ys;
        int n = xs.length;
        this.nodes = new int[n];
        this.axes = new byte[n];
        int[] byX = sortedIndices(xs);
        int[] byY = sortedIndices(ys);
        build(byX, byY, new int[n], 0, n);
    }

    /**
     * Builds the tree over the points {@code (xs[i], ys[i])}; the arrays are copied.
     *
     * @param xs the x coordinates, finite
     * @param ys the y coordinates, finite, as many as {@code xs}
     * @return the tree
     * @throws IllegalArgumentException if the arrays are empty, differ in length or hold a
     *     non-finite value
     */
    public static KdTree2 build(double[] xs, double[] ys) {
        Objects.requireNonNull(xs, "xs");
        Objects.requireNonNull(ys, "ys");
        if (xs.length != ys.length) {
            throw new IllegalArgumentException(
                    "xs and ys must have the same length, got " + xs.length + " and " + ys.length);
        }
        if (xs.length == 0) {
            throw new IllegalArgumentException("points must be >= 1, got 0");
        }
        for (int i = 0; i < xs.length; i++) {
            if (!Double.isFinite(xs[i]) || !Double.isFinite(ys[i])) {
                throw new IllegalArgumentException(
                        "point " + i + " must be finite, got (" + xs[i] + ", " + ys[i] + ")");
            }
        }
        return new KdTree2(xs.clone(), ys.clone());
    }

    /** @return the number of points */
    public int size() {
        return xs.length;
    }

    /**
     * The nearest point to {@code (x, y)}.
     *
     * @param x the query's x, finite
     * @param y the query's y, finite
     * @return the index of the nearest point; among equally near points, the smallest index
     * @throws IllegalArgumentException if the query is not finite
     */
    public int nearest(double x, double y) {
        if (!Double.isFinite(x) || !Double.isFinite(y)) {
            throw new IllegalArgumentException("query must be finite, got (" + x + ", " + y + ")");
        }
        Search s = new Search(x, y);
        search(s, 0, xs.length);
        return s.best;
    }

    /** The running best of one query. */
    private static final class Search {
        final double x;
        final double y;
        int best = -1;
        double bestDistance = Double.POSITIVE_INFINITY;

        Search(double x, double y) {
            this.x = x;
            this.y = y;
        }
    }

    private void search(Search s, int lo, int hi) {
        if (lo >= hi) {
            return;
        }
        int mid = (lo + hi) >>> 1;
        int p = nodes[mid];
        double dx = s.x - xs[p];
        double dy = s.y - ys[p];
        double d = dx * dx + dy * dy;
        if (d < s.bestDistance || (d == s.bestDistance && p < s.best)) {
            s.bestDistance = d;
            s.best = p;
        }
        double diff = axes[mid] == X ? dx : dy;
        // Points of the left range are <= the node on the axis, those of the right range >= it.
        boolean leftFirst = diff < 0;
        if (leftFirst) {
            search(s, lo, mid);
        } else {
            search(s, mid + 1, hi);
        }
        if (diff * diff <= s.bestDistance) {
            if (leftFirst) {
                search(s, mid + 1, hi);
            } else {
                search(s, lo, mid);
            }
        }
    }

    private void build(int[] byX, int[] byY, int[] buffer, int lo, int hi) {
        if (lo >= hi) {
            return;
        }
        int mid = (lo + hi) >>> 1;
        double spreadX = xs[byX[hi - 1]] - xs[byX[lo]];
        double spreadY = ys[byY[hi - 1]] - ys[byY[lo]];
        byte axis = spreadX >= spreadY ? X : Y;
        int[] primary = axis == X ? byX : byY;
        int[] secondary = axis == X ? byY : byX;
        double[] coordinate = axis == X ? xs : ys;
        int median = primary[mid];
        nodes[mid] = median;
        axes[mid] = axis;
        int left = lo;
        int right = mid + 1;
        for (int k = lo; k < hi; k++) {
            int q = secondary[k];
            if (q == median) {
                continue;
            }
            if (compare(coordinate, q, median) < 0) {
                buffer[left++] = q;
            } else {
                buffer[right++] = q;
            }
        }
        System.arraycopy(buffer, lo, secondary, lo, mid - lo);
        System.arraycopy(buffer, mid + 1, secondary, mid + 1, hi - mid - 1);
        secondary[mid] = median;
        build(byX, byY, buffer, lo, mid);
        build(byX, byY, buffer, mid + 1, hi);
    }

    /** The total order of the build: by coordinate, then by index. */
    private static int compare(double[] coordinate, int a, int b) {
        int c = Double.compare(coordinate[a], coordinate[b]);
        return c != 0 ? c : Integer.compare(a, b);
    }

    private static int[] sortedIndices(double[] coordinate) {
        Integer[] boxed = new Integer[coordinate.length];
        for (int i = 0; i < boxed.length; i++) {
            boxed[i] = i;
        }
        Arrays.sort(boxed, (a, b) -> compare(coordinate, a, b));
        int[] order = new int[boxed.length];
        for (int i = 0; i < order.length; i++) {
            order[i] = boxed[i];
        }
        return order;
    }
}
