package io.github.cnl.core;

import java.util.Arrays;
import java.util.List;

/**
 * The neighbourhood capped in count ({@link LearnerConfig#neighborhoodCap()}): of the contexts within
 * the neighbourhood radius, a cycle keeps the valid ones (which it must judge) and the nearest others,
 * at most {@code max(cap, valid)} in all. Nearest is the scaled distance from the situation to the
 * box ({@link ValidityBox#boxDistance2}); equally near contexts are kept by increasing id. The kept
 * contexts stay in id order, so the rest of the cycle reads them as it reads an uncapped
 * neighbourhood. Buffers are kept from one cycle to the next; not thread-safe (a learner owns one).
 */
final class NeighborhoodCap {

    private final int cap;
    private double[] distance = new double[64];
    private double[] sorted = new double[64];

    /**
     * @param cap the most neighbours kept beyond the valid ones' count, &ge; 1
     */
    NeighborhoodCap(int cap) {
        if (cap < 1) {
            throw new IllegalArgumentException("cap must be >= 1, got " + cap);
        }
        this.cap = cap;
    }

    /**
     * Keeps in {@code neighbours} the valid contexts and the nearest others, at most
     * {@code max(cap, valid)}, in their order.
     *
     * @param neighbors the neighbourhood in id order (modified)
     * @param p the situation's perceptions (not modified)
     * @param span the spans the distances are scaled by (not modified)
     */
    void apply(List<ContextAgent> neighbors, double[] p, double[] span) {
        int size = neighbors.size();
        if (size <= cap) {
            return;
        }
        if (size > distance.length) {
            int capacity = Math.max(size, 2 * distance.length);
            distance = new double[capacity];
            sorted = new double[capacity];
        }
        int valid = 0;
        for (int k = 0; k < size; k++) {
            ValidityBox box = neighbors.get(k).box();
            if (box.contains(p)) {
                distance[k] = -1;
                valid++;
            } else {
                distance[k] = box.boxDistance2(null, p, span);
            }
        }
        int keep = Math.max(cap, valid);
        if (keep >= size) {
            return;
        }
        System.arraycopy(distance, 0, sorted, 0, size);
        Arrays.sort(sorted, 0, size);
        double threshold = sorted[keep - 1];
        int below = 0;
        for (int k = 0; k < keep; k++) {
            if (sorted[k] < threshold) {
                below++;
            }
        }
        int atThreshold = keep - below;
        int kept = 0;
        for (int k = 0; k < size; k++) {
            double d = distance[k];
            if (d < threshold || (d == threshold && atThreshold-- > 0)) {
                neighbors.set(kept++, neighbors.get(k));
            }
        }
        neighbors.subList(kept, size).clear();
    }
}
