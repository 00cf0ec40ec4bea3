package io.github.cnl.reach;

import io.github.cnl.tasks.arm.Angles;
import java.util.Arrays;

/**
 * Postures wrapped into [−π, π), kept joint by joint (one column of every row's angle per joint),
 * and the search for the rows nearest to a posture (wrapped differences, {@link JointSpace}). The
 * search computes every row's squared distance column by column into a reused array, without a
 * branch per angle: the wrapped difference's magnitude is min(|a − b|, 2π − |a − b|), which is
 * bit for bit the magnitude {@link JointSpace#wrappedDifference} gives (2π − |a − b| is what its
 * correction by one turn computes, and the two agree where it would not correct), summed over the
 * joints in the same order. Its answer is therefore the one of a scan in row order with
 * {@link JointSpace#distanceSquared}: the same distances and the same ranking, a tie going to the
 * lower row ({@link NearestSelection}). Rows are numbered in order; removing one renumbers those
 * after it. Not thread-safe; no allocation per query.
 */
final class PostureColumns {

    private static final int INITIAL_CAPACITY = 64;

    private final int n;
    private double[] columns;
    private double[] distances;
    private int capacity;
    private int size;

    /** @param joints the number of angles n of a posture, &ge; 1 */
    PostureColumns(int joints) {
        if (joints < 1) {
            throw new IllegalArgumentException("joints must be >= 1, got " + joints);
        }
        this.n = joints;
        allocate(INITIAL_CAPACITY);
    }

    /** @return the number of rows */
    int size() {
        return size;
    }

    /** Removes every row. */
    void clear() {
        size = 0;
    }

    /**
     * Appends a row.
     *
     * @param posture n angles in radians, each already wrapped into [−π, π) (not modified)
     * @param offset where the row's n angles start in {@code posture}
     */
    void append(double[] posture, int offset) {
        if (size == capacity) {
            allocate(2 * capacity);
        }
        for (int j = 0; j < n; j++) {
            columns[j * capacity + size] = posture[offset + j];
        }
        size++;
    }

    /**
     * Removes a row; the rows after it are numbered one lower.
     *
     * @param row a row in [0, size)
     */
    void remove(int row) {
        int tail = size - row - 1;
        for (int j = 0; j < n; j++) {
            System.arraycopy(columns, j * capacity + row + 1, columns, j * capacity + row, tail);
        }
        size--;
    }

    /**
     * Fills a selection with the rows nearest to a posture.
     *
     * @param posture n angles in radians, each wrapped into [−π, π) (not modified)
     * @param selection reset by the caller to the k wanted (modified)
     */
    void nearest(double[] posture, NearestSelection selection) {
        double[] s = distances;
        Arrays.fill(s, 0, size, 0);
        for (int j = 0; j < n; j++) {
            double b = posture[j];
            int base = j * capacity;
            for (int i = 0; i < size; i++) {
                double a = Math.abs(columns[base + i] - b);
                double m = Math.min(a, Angles.TWO_PI - a);
                s[i] += m * m;
            }
        }
        for (int i = 0; i < size; i++) {
            if (s[i] < selection.bound()) {
                selection.offer(s[i], i);
            }
        }
    }

    private void allocate(int newCapacity) {
        double[] grown = new double[n * newCapacity];
        for (int j = 0; j < n && columns != null; j++) {
            System.arraycopy(columns, j * capacity, grown, j * newCapacity, size);
        }
        columns = grown;
        distances = new double[newCapacity];
        capacity = newCapacity;
    }
}
