package io.github.cnl.reach;

import java.util.Arrays;
import java.util.Objects;

/**
 * What the contexts of a {@link ForwardModel}'s learner hold, in joint space: each context's centre
 * (the centres of its validity ranges, radians, wrapped into [−π, π)), its models' values there
 * (one per task coordinate, length units) and its models' slopes (one row per coordinate, length
 * units per radian: together the d × n local Jacobian the context holds), in creation order, at
 * the moment {@link ForwardModel#contexts()} was called. A context whose slopes are all but zero
 * on every coordinate (each row's norm at most {@link #SLOPE_THRESHOLD}) is constant; one situation
 * per context, without cooperation, gives only constant contexts. Immutable.
 */
final class ContextCloud {

    /** The norm of a row of slopes, length units per radian, at or below which that model counts as constant. */
    public static final double SLOPE_THRESHOLD = 1e-9;

    private final int joints;
    private final int outputs;
    private final double[] centres;
    private final double[] values;
    private final double[][][] slopes;
    private final int sloped;

    ContextCloud(int joints, int outputs, double[] centres, double[] values, double[][][] slopes, int sloped) {
        this.joints = joints;
        this.outputs = outputs;
        this.centres = centres;
        this.values = values;
        this.slopes = slopes;
        this.sloped = sloped;
    }

    /** @return the number of joints n */
    public int joints() {
        return joints;
    }

    /** @return the number of task coordinates d, the outputs of every context */
    public int outputs() {
        return outputs;
    }

    /** @return the number of contexts */
    public int size() {
        return slopes.length;
    }

    /** @return how many contexts are not constant (some coordinate's model has slopes) */
    public int slopedCount() {
        return sloped;
    }

    /**
     * @param k a context's rank in creation order, in [0, size)
     * @return a copy of its centre, radians
     * @throws IndexOutOfBoundsException if {@code k} is out of range
     */
    public double[] centre(int k) {
        Objects.checkIndex(k, size());
        return Arrays.copyOfRange(centres, k * joints, (k + 1) * joints);
    }

    /**
     * @param k a context's rank in creation order, in [0, size)
     * @param output a task coordinate in [0, d)
     * @return that coordinate's model's value at the context's centre
     * @throws IndexOutOfBoundsException if an index is out of range
     */
    public double value(int k, int output) {
        Objects.checkIndex(k, size());
        Objects.checkIndex(output, outputs);
        return values[k * outputs + output];
    }

    /**
     * @param k a context's rank in creation order, in [0, size)
     * @param output a task coordinate in [0, d)
     * @return a copy of that coordinate's model's slopes per radian (zeros for a constant context):
     *     row {@code output} of the context's local Jacobian
     * @throws IndexOutOfBoundsException if an index is out of range
     */
    public double[] slopes(int k, int output) {
        Objects.checkIndex(k, size());
        Objects.checkIndex(output, outputs);
        return slopes[k] == null ? new double[joints] : slopes[k][output].clone();
    }
}
