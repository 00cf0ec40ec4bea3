package io.github.cnl.tasks.reach;

import java.util.Arrays;

/**
 * What the contexts of one output's learner hold, in joint space: each context's centre (the
 * centres of its validity ranges, radians, wrapped into [−π, π)), its model's value there (length units) and its model's
 * slopes (length units per radian), in creation order, at the moment
 * {@link ForwardModel#contexts(int)} was called. A context whose slopes are all but zero (norm at
 * most {@link #SLOPE_THRESHOLD}) is constant; one situation per context, without cooperation, gives
 * only constant contexts. Immutable.
 */
public final class ContextCloud {

    /** The norm of the slopes, length units per radian, at or below which a model counts as constant. */
    public static final double SLOPE_THRESHOLD = 1e-9;

    private final int joints;
    private final double[] centres;
    private final double[] values;
    private final double[][] slopes;
    private final int sloped;

    ContextCloud(int joints, double[] centres, double[] values, double[][] slopes, int sloped) {
        this.joints = joints;
        this.centres = centres;
        this.values = values;
        this.slopes = slopes;
        this.sloped = sloped;
    }

    /** @return the number of joints n */
    public int joints() {
        return joints;
    }

    /** @return the number of contexts */
    public int size() {
        return values.length;
    }

    /** @return how many contexts have a model that is not constant */
    public int slopedCount() {
        return sloped;
    }

    /**
     * @param k a context's rank in creation order, in [0, size)
     * @return a copy of its centre, radians
     * @throws IndexOutOfBoundsException if {@code k} is out of range
     */
    public double[] centre(int k) {
        java.util.Objects.checkIndex(k, values.length);
        return Arrays.copyOfRange(centres, k * joints, (k + 1) * joints);
    }

    /**
     * @param k a context's rank in creation order, in [0, size)
     * @return its model's value at its centre
     * @throws IndexOutOfBoundsException if {@code k} is out of range
     */
    public double value(int k) {
        return values[k];
    }

    /**
     * @param k a context's rank in creation order, in [0, size)
     * @return a copy of its model's slopes per radian (zeros for a constant model)
     * @throws IndexOutOfBoundsException if {@code k} is out of range
     */
    public double[] slopes(int k) {
        java.util.Objects.checkIndex(k, values.length);
        return slopes[k] == null ? new double[joints] : slopes[k].clone();
    }
}
