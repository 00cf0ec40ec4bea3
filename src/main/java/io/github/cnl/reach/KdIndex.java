package io.github.cnl.reach;

import java.util.Arrays;

/**
 * A k-d tree over rows of a flat array (m coordinates per row, rows numbered from 0, appended and
 * never changed), answering the k nearest rows to a point in Euclidean distance exactly as a linear
 * scan in row order would: the same squared distances, summed coordinate by coordinate in the same
 * order, and the same ranking, nearest first, a tie going to the lower row
 * ({@link NearestSelection}). A box is skipped only when its lower bound, computed with the same
 * differences (so never above a row's distance), is above the k-th distance found: the answer
 * never depends on the tree's shape.
 *
 * <p>The tree holds the rows [0, {@link #indexed()}) (a copy of them, in leaf order); rows appended
 * after those are the tail, scanned linearly, and the tree is rebuilt over every row once the tail
 * grows past {@value #TAIL} rows and an eighth of the tree. Not thread-safe; no allocation per query.
 */
final class KdIndex {

    /** Rows per leaf at most. */
    static final int LEAF = 8;
    /** The tail at most (beyond an eighth of the tree) before the tree is rebuilt. */
    static final int TAIL = 32;
    private final int m;
    private double[] data = new double[0];
    private int[] rows = new int[0];
    private double[] lo = new double[0];
    private double[] hi = new double[0];
    private int[] start = new int[0];
    private int[] end = new int[0];
    private int[] left = new int[0];
    private int[] right = new int[0];
    private int nodes;
    private int indexed;

    /** @param coordinates m, the coordinates of a row, &ge; 1 */
    KdIndex(int coordinates) {
        if (coordinates < 1) {
            throw new IllegalArgumentException("coordinates must be >= 1, got " + coordinates);
        }
        this.m = coordinates;
    }

    /** @return the number of rows the tree holds: the rows before the tail */
    int indexed() {
        return indexed;
    }

    /**
     * Fills a selection with the rows nearest to a point, rebuilding the tree first if the tail
     * has grown too long.
     *
     * @param flat the rows, m per row (not modified; rows [0, indexed) as they were when indexed)
     * @param size the number of rows
     * @param point m coordinates (not modified)
     * @param selection reset by the caller to the k wanted (modified)
     */
    void nearest(double[] flat, int size, double[] point, NearestSelection selection) {
        if (size - indexed > TAIL + indexed / 8) {
            build(flat, size);
        }
        if (nodes > 0) {
            search(0, point, selection);
        }
        for (int i = indexed; i < size; i++) {
            double bound = selection.bound();
            double s = distance(flat, i * m, point);
            if (s < bound) {
                selection.offer(s, i);
            }
        }
    }

    private void build(double[] flat, int size) {
        if (data.length < size * m) {
            int capacity = Math.max(size, 2 * data.length / m);
            data = new double[capacity * m];
            rows = new int[capacity];
            int maxNodes = 2 * (capacity / ((LEAF + 1) / 2) + 1); // a leaf holds more than LEAF / 2 rows
            lo = new double[maxNodes * m];
            hi = new double[maxNodes * m];
            start = new int[maxNodes];
            end = new int[maxNodes];
            left = new int[maxNodes];
            right = new int[maxNodes];
        }
        for (int i = 0; i < size; i++) {
            rows[i] = i;
        }
        System.arraycopy(flat, 0, data, 0, size * m);
        nodes = 0;
        indexed = size;
        if (size > 0) {
            split(0, size);
        }
    }

    /** Builds the node of positions [from, to) of {@code data} and its children; returns its number. */
    private int split(int from, int to) {
        int node = nodes++;
        start[node] = from;
        end[node] = to;
        int base = node * m;
        Arrays.fill(lo, base, base + m, Double.POSITIVE_INFINITY);
        Arrays.fill(hi, base, base + m, Double.NEGATIVE_INFINITY);
        for (int p = from; p < to; p++) {
            for (int j = 0; j < m; j++) {
                double v = data[p * m + j];
                lo[base + j] = Math.min(lo[base + j], v);
                hi[base + j] = Math.max(hi[base + j], v);
            }
        }
        if (to - from <= LEAF) {
            left[node] = -1;
            right[node] = -1;
            return node;
        }
        int axis = 0;
        double widest = -1;
        for (int j = 0; j < m; j++) {
            double w = hi[base + j] - lo[base + j];
            if (w > widest) {
                widest = w;
                axis = j;
            }
        }
        int middle = (from + to) >>> 1;
        select(from, to - 1, middle, axis);
        left[node] = split(from, middle);
        right[node] = split(middle, to);
        return node;
    }

    /** Reorders positions [a, b] so that the one at {@code k} holds the k-th smallest value of the axis. */
    private void select(int a, int b, int k, int axis) {
        while (b > a) {
            double pivot = data[((a + b) >>> 1) * m + axis];
            int i = a;
            int j = b;
            while (i <= j) {
                while (data[i * m + axis] < pivot) {
                    i++;
                }
                while (data[j * m + axis] > pivot) {
                    j--;
                }
                if (i <= j) {
                    swap(i, j);
                    i++;
                    j--;
                }
            }
            if (k <= j) {
                b = j;
            } else if (k >= i) {
                a = i;
            } else {
                return;
            }
        }
    }

    private void swap(int p, int q) {
        for (int j = 0; j < m; j++) {
            double t = data[p * m + j];
            data[p * m + j] = data[q * m + j];
            data[q * m + j] = t;
        }
        int t = rows[p];
        rows[p] = rows[q];
        rows[q] = t;
    }

    private void search(int node, double[] point, NearestSelection selection) {
        int l = left[node];
        if (l < 0) {
            for (int p = start[node]; p < end[node]; p++) {
                double s = distance(data, p * m, point);
                if (s <= selection.bound()) {
                    selection.offer(s, rows[p]);
                }
            }
            return;
        }
        int r = right[node];
        double bl = lowerBound(l, point);
        double br = lowerBound(r, point);
        if (bl <= br) {
            visit(l, bl, point, selection);
            visit(r, br, point, selection);
        } else {
            visit(r, br, point, selection);
            visit(l, bl, point, selection);
        }
    }

    private void visit(int node, double bound, double[] point, NearestSelection selection) {
        if (!(bound > selection.bound())) {
            search(node, point, selection);
        }
    }

    /**
     * @return a squared distance at or below that of every row in the node's box: each gap is the
     *     difference a row on the box's face would give, and the rounded differences, squares and
     *     sums are monotone
     */
    private double lowerBound(int node, double[] point) {
        int base = node * m;
        double s = 0;
        for (int j = 0; j < m; j++) {
            double t = point[j];
            double g;
            if (t < lo[base + j]) {
                g = lo[base + j] - t;
            } else if (t > hi[base + j]) {
                g = t - hi[base + j];
            } else {
                continue;
            }
            s += g * g;
        }
        return s;
    }

    private double distance(double[] flat, int base, double[] point) {
        double s = 0;
        for (int c = 0; c < m; c++) {
            double d = flat[base + c] - point[c];
            s += d * d;
        }
        return s;
    }
}
