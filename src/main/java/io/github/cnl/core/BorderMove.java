package io.github.cnl.core;

/**
 * The bad-prediction rule's border move (docs/SPECIFICATION.md §5, step 2): a context that predicted badly
 * at {@code P} moves one border just past {@code p_i} to exclude it, choosing the move that removes
 * the least volume.
 *
 * <p>For each perception the candidate moves the border nearest to {@code p_i} (the end when both
 * are as near) to {@code Math.nextDown(p_i)} for an end or {@code Math.nextUp(p_i)} for a start. The
 * volume a candidate removes is its removed length times the product of the other lengths, which
 * ranks exactly as the fraction of its own length it removes: that fraction is compared, so no
 * product of many lengths can overflow or underflow. Ties go to the lowest perception. A candidate
 * that would leave an empty range is not allowed.
 */
final class BorderMove {

    private BorderMove() {
    }

    /**
     * Moves one border of {@code box} to exclude {@code p}, which it contains.
     *
     * @return the perception whose range moved, or -1 if no range can exclude {@code p}
     */
    static int exclude(ValidityBox box, double[] p) {
        int best = -1;
        double bestFraction = Double.POSITIVE_INFINITY;
        boolean bestIsEnd = false;
        double bestValue = 0;
        for (int i = 0; i < box.dimension(); i++) {
            double s = box.start(i);
            double e = box.end(i);
            boolean moveEnd = e - p[i] <= p[i] - s;
            double value = moveEnd ? Math.nextDown(p[i]) : Math.nextUp(p[i]);
            double newLength = moveEnd ? value - s : e - value;
            if (!(newLength > 0)) {
                continue;
            }
            double length = e - s;
            double fraction = (length - newLength) / length;
            if (fraction < bestFraction) {
                bestFraction = fraction;
                best = i;
                bestIsEnd = moveEnd;
                bestValue = value;
            }
        }
        if (best >= 0) {
            if (bestIsEnd) {
                box.setEnd(best, bestValue);
            } else {
                box.setStart(best, bestValue);
            }
        }
        return best;
    }
}
