package io.github.cnl.tasks.reach;

import io.github.cnl.core.ContextSnapshot;
import io.github.cnl.core.LearnerSnapshot;
import io.github.cnl.tasks.arm.AngleUnit;
import io.github.cnl.tasks.arm.Angles;
import java.util.Arrays;
import java.util.List;

/**
 * What the contexts of one output's learner hold, in joint space: each context's centre (the
 * centres of its validity ranges, radians, wrapped into [−π, π)), its model's value there (length units) and its model's
 * slopes (length units per radian). A context whose slopes are all but zero (norm at most
 * {@link #SLOPE_THRESHOLD}) is constant; one situation per context, without cooperation, gives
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

    private ContextCloud(int joints, double[] centres, double[] values, double[][] slopes, int sloped) {
        this.joints = joints;
        this.centres = centres;
        this.values = values;
        this.slopes = slopes;
        this.sloped = sloped;
    }

    /**
     * The view of a learner whose perceptions are the joint angles in {@code unit}.
     *
     * @param snapshot the learner's contexts
     * @param joints the number of joints n, the learner's number of perceptions
     * @param unit the unit of its angle perceptions
     * @return the view
     * @throws IllegalArgumentException if a context does not have n perceptions
     */
    static ContextCloud of(LearnerSnapshot snapshot, int joints, AngleUnit unit) {
        List<ContextSnapshot> contexts = snapshot.contexts();
        int size = contexts.size();
        double[] centres = new double[size * joints];
        double[] values = new double[size];
        double[][] slopes = new double[size][];
        int sloped = 0;
        double perRadian = unit.perRadian();
        for (int k = 0; k < size; k++) {
            ContextSnapshot c = contexts.get(k);
            if (c.dimension() != joints) {
                throw new IllegalArgumentException("context " + c.id() + " has " + c.dimension()
                        + " perceptions, expected " + joints);
            }
            double[] a = c.coefficients();
            double value = a[0];
            double norm = 0;
            for (int j = 0; j < joints; j++) {
                double centre = c.center(j);
                value += a[j + 1] * centre;
                centres[k * joints + j] = Angles.wrap(centre / perRadian);
                double s = a[j + 1] * perRadian;
                norm += s * s;
            }
            values[k] = value;
            if (Math.sqrt(norm) > SLOPE_THRESHOLD) {
                double[] s = new double[joints];
                for (int j = 0; j < joints; j++) {
                    s[j] = a[j + 1] * perRadian;
                }
                slopes[k] = s;
                sloped++;
            }
        }
        return new ContextCloud(joints, centres, values, slopes, sloped);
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

    /** @return the centres, flat, n per context (not to be modified) */
    double[] centresView() {
        return centres;
    }

    /**
     * @param k a context's rank
     * @return its slopes per radian, or null for a constant model (not to be modified)
     */
    double[] slopesView(int k) {
        return slopes[k];
    }

    /**
     * Fills a selection with the contexts whose centre is nearest to a posture (wrapped joint
     * differences).
     *
     * @param posture n angles in radians, each wrapped into [−π, π)
     * @param selection reset by the caller (modified)
     */
    void nearest(double[] posture, NearestSelection selection) {
        int size = values.length;
        for (int k = 0; k < size; k++) {
            double bound = selection.bound();
            double s = JointSpace.distanceSquared(centres, k, posture, bound);
            if (s < bound) {
                selection.offer(s, k);
            }
        }
    }
}
