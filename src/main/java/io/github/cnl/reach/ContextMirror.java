package io.github.cnl.reach;

import io.github.cnl.core.ContextLearner;
import io.github.cnl.core.ContextSnapshot;
import io.github.cnl.core.LearnerListener;
import io.github.cnl.tasks.arm.AngleUnit;
import io.github.cnl.tasks.arm.Angles;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;

/**
 * What the contexts of the forward model's learner hold, in joint space, kept up to date as the
 * learner learns: each context's centre (radians, wrapped), its models' values there (one per
 * output) and their slopes per radian, one row per output (null for a constant context), in
 * creation order.
 *
 * <p>It listens to the learner. Creations (with their snapshots) and destructions are applied as
 * they come. A context whose state changes otherwise (judged, shrunk, extended, or the best of a
 * cooperation that kept endogenous situations) is only marked: its last known entry stays, with a
 * region, the bounding box of its last known box and of every situation that changed it since,
 * which holds its true box (a judgement and a cooperation keep the box or shrink it, an extension
 * grows it to the situation). A query that needs the contexts within some distance of a posture
 * asks {@link #changedWithin} first: when no marked region comes that near, the entries it reads are
 * exact and so is its answer; otherwise {@link #rebuild} takes a snapshot of the whole learner. In the
 * closed loop the marked contexts lie around the last goal, so most queries elsewhere need no
 * snapshot. The centres are also kept joint by joint, for the search of the nearest
 * ({@link PostureColumns}, whose answer is the scan's). Not thread-safe.
 */
final class ContextMirror implements LearnerListener {

    private static final int INITIAL_CAPACITY = 64;

    private final ContextLearner learner;
    private final int n;
    private final int d;
    private final double perRadian;
    private final List<Object> pending = new ArrayList<>();
    private final List<Long> changed = new ArrayList<>();
    private final double[] situation;
    private double[] centres;
    private double[] starts;
    private double[] ends;
    private double[] regionLo;
    private double[] regionHi;
    private boolean[] marked;
    private double[] values;
    private double[][][] slopes;
    private long[] ids;
    private int size;
    private int sloped;
    private int markedCount;
    private final PostureColumns columns;
    private boolean byColumns = true;

    /**
     * A view of a learner, listening to it from now on; built from a snapshot if it has contexts.
     *
     * @param learner the learner, whose perceptions are the n joint angles in {@code unit} and
     *     whose d outputs are the task coordinates
     * @param unit the unit of its angle perceptions
     */
    ContextMirror(ContextLearner learner, AngleUnit unit) {
        this.learner = learner;
        this.n = learner.perceptions();
        this.d = learner.outputs();
        this.perRadian = unit.perRadian();
        this.situation = new double[n];
        this.columns = new PostureColumns(n);
        allocate(INITIAL_CAPACITY);
        learner.addListener(this);
        if (learner.statistics().contextsAlive() > 0) {
            rebuild();
        }
    }

    /**
     * Applies what the learner's last cycle did; to be called after each of its learning cycles.
     *
     * @param perceptions the cycle's perceptions, in the learner's unit (not modified)
     */
    void cycleEnded(double[] perceptions) {
        for (int j = 0; j < n; j++) {
            situation[j] = perceptions[j] / perRadian;
        }
        for (Object op : pending) {
            if (op instanceof ContextSnapshot c) {
                append(c);
            } else {
                remove((Long) op);
            }
        }
        pending.clear();
        for (Long id : changed) {
            int k = rank(id);
            if (k >= 0) {
                mark(k);
            }
        }
        changed.clear();
    }

    /** Replaces every entry by the learner's current contexts and clears every mark. */
    void rebuild() {
        size = 0;
        sloped = 0;
        markedCount = 0;
        columns.clear();
        for (ContextSnapshot c : learner.snapshot().contexts()) {
            append(c);
        }
        pending.clear();
        changed.clear();
    }

    /**
     * @param posture n angles in radians, each wrapped into [−π, π)
     * @param squaredRadius a squared joint-space distance
     * @return whether a marked context's region comes within that distance of the posture (wrapped
     *     differences), so that its true centre might
     */
    boolean changedWithin(double[] posture, double squaredRadius) {
        if (markedCount == 0) {
            return false;
        }
        for (int k = 0; k < size; k++) {
            if (marked[k] && regionDistanceSquared(k, posture, squaredRadius) <= squaredRadius) {
                return true;
            }
        }
        return false;
    }

    /** @return the number of contexts */
    int size() {
        return size;
    }

    /** @return the centres, flat, n per context (not to be modified) */
    double[] centresView() {
        return centres;
    }

    /** @return the number of outputs d */
    int outputs() {
        return d;
    }

    /**
     * @param k a context's rank in creation order
     * @param output an output in [0, d)
     * @return that output's model's value at the context's centre
     */
    double value(int k, int output) {
        return values[k * d + output];
    }

    /**
     * @param k a context's rank in creation order
     * @return its models' slopes per radian, one row of n per output, or null for a constant
     *     context (not to be modified)
     */
    double[][] slopesView(int k) {
        return slopes[k];
    }

    /** @return an immutable copy of the view, every entry exact (a snapshot is taken if needed) */
    ContextCloud copy() {
        if (markedCount > 0) {
            rebuild();
        }
        return new ContextCloud(n, d, Arrays.copyOf(centres, size * n), Arrays.copyOf(values, size * d),
                Arrays.copyOf(slopes, size), sloped);
    }

    /**
     * Fills a selection with the contexts whose centre is nearest to a posture (wrapped joint
     * differences), as the entries stand.
     *
     * @param posture n angles in radians, each wrapped into [−π, π)
     * @param selection reset by the caller (modified)
     */
    void nearest(double[] posture, NearestSelection selection) {
        if (byColumns) {
            columns.nearest(posture, selection);
            return;
        }
        for (int k = 0; k < size; k++) {
            double bound = selection.bound();
            double s = JointSpace.distanceSquared(centres, k, posture, bound);
            if (s < bound) {
                selection.offer(s, k);
            }
        }
    }

    /**
     * Chooses how {@link #nearest} runs; its answer is the same either way.
     *
     * @param useColumns true (the default) for the centres' columns, false for a plain linear scan
     */
    void useColumns(boolean useColumns) {
        this.byColumns = useColumns;
    }

    @Override
    public void onContextCreated(ContextSnapshot context) {
        pending.add(context);
    }

    @Override
    public void onContextDestroyed(long contextId) {
        pending.add(contextId);
    }

    @Override
    public void onJudged(long contextId, boolean good, double error) {
        changed.add(contextId);
    }

    @Override
    public void onContextShrunk(long contextId, int perception) {
        changed.add(contextId);
    }

    @Override
    public void onContextExtended(long contextId) {
        changed.add(contextId);
    }

    @Override
    public void onEndogenousSituations(long bestId, int proposed, int kept) {
        if (kept > 0) {
            changed.add(bestId);
        }
    }

    private void mark(int k) {
        int base = k * n;
        if (!marked[k]) {
            marked[k] = true;
            markedCount++;
            System.arraycopy(starts, base, regionLo, base, n);
            System.arraycopy(ends, base, regionHi, base, n);
        }
        for (int j = 0; j < n; j++) {
            regionLo[base + j] = Math.min(regionLo[base + j], situation[j]);
            regionHi[base + j] = Math.max(regionHi[base + j], situation[j]);
        }
    }

    private double regionDistanceSquared(int k, double[] posture, double limit) {
        int base = k * n;
        double s = 0;
        for (int j = 0; j < n; j++) {
            double lo = regionLo[base + j];
            double hi = regionHi[base + j];
            double t = posture[j];
            double g = Math.min(gap(t, lo, hi), Math.min(gap(t + Angles.TWO_PI, lo, hi), gap(t - Angles.TWO_PI, lo, hi)));
            s += g * g;
            if (s > limit) {
                return s;
            }
        }
        return s;
    }

    private static double gap(double t, double lo, double hi) {
        return Math.max(0, Math.max(lo - t, t - hi));
    }

    private int rank(long id) {
        for (int k = size - 1; k >= 0; k--) {
            if (ids[k] == id) {
                return k;
            }
        }
        return -1;
    }

    private void allocate(int capacity) {
        centres = centres == null ? new double[capacity * n] : Arrays.copyOf(centres, capacity * n);
        starts = starts == null ? new double[capacity * n] : Arrays.copyOf(starts, capacity * n);
        ends = ends == null ? new double[capacity * n] : Arrays.copyOf(ends, capacity * n);
        regionLo = regionLo == null ? new double[capacity * n] : Arrays.copyOf(regionLo, capacity * n);
        regionHi = regionHi == null ? new double[capacity * n] : Arrays.copyOf(regionHi, capacity * n);
        marked = marked == null ? new boolean[capacity] : Arrays.copyOf(marked, capacity);
        values = values == null ? new double[capacity * d] : Arrays.copyOf(values, capacity * d);
        slopes = slopes == null ? new double[capacity][][] : Arrays.copyOf(slopes, capacity);
        ids = ids == null ? new long[capacity] : Arrays.copyOf(ids, capacity);
    }

    private void append(ContextSnapshot c) {
        if (size == ids.length) {
            allocate(2 * ids.length);
        }
        double[][] models = c.models();
        int base = size * n;
        for (int j = 0; j < n; j++) {
            centres[base + j] = Angles.wrap(c.center(j) / perRadian);
            starts[base + j] = c.start(j) / perRadian;
            ends[base + j] = c.end(j) / perRadian;
        }
        columns.append(centres, base);
        boolean constant = true;
        for (int i = 0; i < d; i++) {
            double[] a = models[i];
            double value = a[0];
            double norm = 0;
            for (int j = 0; j < n; j++) {
                value += a[j + 1] * c.center(j);
                double s = a[j + 1] * perRadian;
                norm += s * s;
            }
            values[size * d + i] = value;
            constant &= Math.sqrt(norm) <= ContextCloud.SLOPE_THRESHOLD;
        }
        ids[size] = c.id();
        marked[size] = false;
        slopes[size] = null;
        if (!constant) {
            double[][] s = new double[d][n];
            for (int i = 0; i < d; i++) {
                for (int j = 0; j < n; j++) {
                    s[i][j] = models[i][j + 1] * perRadian;
                }
            }
            slopes[size] = s;
            sloped++;
        }
        size++;
    }

    private void remove(long id) {
        int k = rank(id);
        if (k < 0) {
            return;
        }
        if (slopes[k] != null) {
            sloped--;
        }
        if (marked[k]) {
            markedCount--;
        }
        int tail = size - k - 1;
        System.arraycopy(centres, (k + 1) * n, centres, k * n, tail * n);
        System.arraycopy(starts, (k + 1) * n, starts, k * n, tail * n);
        System.arraycopy(ends, (k + 1) * n, ends, k * n, tail * n);
        System.arraycopy(regionLo, (k + 1) * n, regionLo, k * n, tail * n);
        System.arraycopy(regionHi, (k + 1) * n, regionHi, k * n, tail * n);
        System.arraycopy(marked, k + 1, marked, k, tail);
        System.arraycopy(values, (k + 1) * d, values, k * d, tail * d);
        System.arraycopy(slopes, k + 1, slopes, k, tail);
        System.arraycopy(ids, k + 1, ids, k, tail);
        columns.remove(k);
        size--;
        slopes[size] = null;
        marked[size] = false;
    }
}
