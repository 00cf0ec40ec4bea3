package io.github.cnl.reach;

/**
 * The k smallest of a stream of (squared distance, index) pairs, kept sorted by increasing
 * distance; between equal distances the lower index ranks first, whatever the order the pairs are
 * offered in (so a search in any order keeps what a scan in index order keeps). Reused between
 * queries: no allocation after construction.
 */
final class NearestSelection {

    private final double[] distances;
    private final int[] indices;
    private int wanted;
    private int size;

    /** @param capacity the largest k a query may ask for, &ge; 1 */
    NearestSelection(int capacity) {
        distances = new double[capacity];
        indices = new int[capacity];
    }

    /** @return the largest k a query may ask for */
    int capacity() {
        return distances.length;
    }

    /**
     * Empties the selection for a new query.
     *
     * @param k the number of pairs to keep, in [1, capacity]
     */
    void reset(int k) {
        wanted = k;
        size = 0;
    }

    /**
     * @return the squared distance a pair must not exceed to enter (at that distance, only with an
     *     index lower than the last kept), +∞ while fewer than k are kept
     */
    double bound() {
        return size < wanted ? Double.POSITIVE_INFINITY : distances[size - 1];
    }

    /**
     * @param distance a squared distance
     * @param index what it is the distance of
     */
    void offer(double distance, int index) {
        if (size == wanted) {
            double last = distances[size - 1];
            if (!(distance < last || distance == last && index < indices[size - 1])) {
                return;
            }
            size--;
        }
        int i = size;
        while (i > 0 && (distances[i - 1] > distance || distances[i - 1] == distance && indices[i - 1] > index)) {
            distances[i] = distances[i - 1];
            indices[i] = indices[i - 1];
            i--;
        }
        distances[i] = distance;
        indices[i] = index;
        size++;
    }

    /** @return the number of pairs kept, at most k */
    int size() {
        return size;
    }

    /**
     * @param rank a rank in [0, size)
     * @return the squared distance at that rank
     */
    double distance(int rank) {
        return distances[rank];
    }

    /**
     * @param rank a rank in [0, size)
     * @return the index at that rank
     */
    int index(int rank) {
        return indices[rank];
    }
}
