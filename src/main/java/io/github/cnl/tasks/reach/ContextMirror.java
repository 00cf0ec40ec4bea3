package io.github.cnl.tasks.reach;

import io.github.cnl.core.ContextLearner;
import io.github.cnl.core.ContextSnapshot;
import io.github.cnl.core.LearnerListener;
import io.github.cnl.tasks.arm.AngleUnit;
import io.github.cnl.tasks.arm.Angles;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;

/**
 * What the contexts of one learner hold, in joint space, kept up to date as the learner learns:
 * each context's centre (radians, wrapped), its model's value there and its slopes per radian
 * (null for a constant model), in creation order. It listens to the learner: a cycle that only
 * creates and destroys contexts (every cycle from about 6 joints on without cooperation) is applied
 * in place from the creation snapshots; a cycle that judges, shrinks, extends or cooperates (the
 * models of existing contexts then change) marks the view stale, and the next {@link #refresh}
 * rebuilds it from a snapshot of the whole learner. Not thread-safe.
 */
final class ContextMirror implements LearnerListener {

    private static final int INITIAL_CAPACITY = 64;

    private final ContextLearner learner;
    private final int n;
    private final double perRadian;
    private final List<Object> pending = new ArrayList<>();
    private double[] centres;
    private double[] values;
    private double[][] slopes;
    private long[] ids;
    private int size;
    private int sloped;
    private boolean stale;
    private long version;

    /**
     * A view of a learner with no context yet, listening to it from now on.
     *
     * @param learner the learner, whose perceptions are the n joint angles in {@code unit}
     * @param unit the unit of its angle perceptions
     */
    ContextMirror(ContextLearner learner, AngleUnit unit) {
        this.learner = learner;
        this.n = learner.perceptions();
        this.perRadian = unit.perRadian();
        this.centres = new double[INITIAL_CAPACITY * n];
        this.values = new double[INITIAL_CAPACITY];
        this.slopes = new double[INITIAL_CAPACITY][];
        this.ids = new long[INITIAL_CAPACITY];
        this.stale = learner.statistics().contextsAlive() > 0;
        learner.addListener(this);
    }

    /** Brings the view up to date with the learner. */
    void refresh() {
        if (stale) {
            size = 0;
            sloped = 0;
            for (ContextSnapshot c : learner.snapshot().contexts()) {
                append(c);
            }
            stale = false;
            version++;
        } else {
            if (!pending.isEmpty()) {
                version++;
            }
            for (Object op : pending) {
                if (op instanceof ContextSnapshot c) {
                    append(c);
                } else {
                    remove((Long) op);
                }
            }
        }
        pending.clear();
    }

    /** @return a number that changes whenever a {@link #refresh} changes the view */
    long version() {
        return version;
    }

    /**
     * @param other another view
     * @return whether both hold the same centres in the same order
     */
    boolean sameCentres(ContextMirror other) {
        return size == other.size && n == other.n
                && Arrays.equals(centres, 0, size * n, other.centres, 0, size * n);
    }

    /** @return the number of contexts, as of the last {@link #refresh} */
    int size() {
        return size;
    }

    /** @return how many have a model that is not constant */
    int slopedCount() {
        return sloped;
    }

    /** @return the centres, flat, n per context (not to be modified) */
    double[] centresView() {
        return centres;
    }

    /**
     * @param k a context's rank in creation order
     * @return its model's value at its centre
     */
    double value(int k) {
        return values[k];
    }

    /**
     * @param k a context's rank in creation order
     * @return its slopes per radian, or null for a constant model (not to be modified)
     */
    double[] slopesView(int k) {
        return slopes[k];
    }

    /** @return an immutable copy of the view */
    ContextCloud copy() {
        return new ContextCloud(n, Arrays.copyOf(centres, size * n), Arrays.copyOf(values, size),
                Arrays.copyOf(slopes, size), sloped);
    }

    /**
     * Fills a selection with the contexts whose centre is nearest to a posture (wrapped joint
     * differences).
     *
     * @param posture n angles in radians, each wrapped into [−π, π)
     * @param selection reset by the caller (modified)
     */
    void nearest(double[] posture, NearestSelection selection) {
        for (int k = 0; k < size; k++) {
            double bound = selection.bound();
            double s = JointSpace.distanceSquared(centres, k, posture, bound);
            if (s < bound) {
                selection.offer(s, k);
            }
        }
    }

    @Override
    public void onContextCreated(ContextSnapshot context) {
        if (!stale) {
            pending.add(context);
        }
    }

    @Override
    public void onContextDestroyed(long contextId) {
        if (!stale) {
            pending.add(contextId);
        }
    }

    @Override
    public void onJudged(long contextId, boolean good, double error) {
        markStale();
    }

    @Override
    public void onContextShrunk(long contextId, int perception) {
        markStale();
    }

    @Override
    public void onContextExtended(long contextId) {
        markStale();
    }

    @Override
    public void onEndogenousSituations(long bestId, int proposed, int kept) {
        if (kept > 0) {
            markStale();
        }
    }

    private void markStale() {
        stale = true;
        pending.clear();
    }

    private void append(ContextSnapshot c) {
        if (size == values.length) {
            int capacity = 2 * values.length;
            centres = Arrays.copyOf(centres, capacity * n);
            values = Arrays.copyOf(values, capacity);
            slopes = Arrays.copyOf(slopes, capacity);
            ids = Arrays.copyOf(ids, capacity);
        }
        double[] a = c.coefficients();
        double value = a[0];
        double norm = 0;
        int base = size * n;
        for (int j = 0; j < n; j++) {
            double centre = c.center(j);
            value += a[j + 1] * centre;
            centres[base + j] = Angles.wrap(centre / perRadian);
            double s = a[j + 1] * perRadian;
            norm += s * s;
        }
        values[size] = value;
        ids[size] = c.id();
        slopes[size] = null;
        if (Math.sqrt(norm) > ContextCloud.SLOPE_THRESHOLD) {
            double[] s = new double[n];
            for (int j = 0; j < n; j++) {
                s[j] = a[j + 1] * perRadian;
            }
            slopes[size] = s;
            sloped++;
        }
        size++;
    }

    private void remove(long id) {
        int k = 0;
        while (k < size && ids[k] != id) {
            k++;
        }
        if (k == size) {
            return;
        }
        if (slopes[k] != null) {
            sloped--;
        }
        int tail = size - k - 1;
        System.arraycopy(centres, (k + 1) * n, centres, k * n, tail * n);
        System.arraycopy(values, k + 1, values, k, tail);
        System.arraycopy(slopes, k + 1, slopes, k, tail);
        System.arraycopy(ids, k + 1, ids, k, tail);
        size--;
        slopes[size] = null;
    }
}
