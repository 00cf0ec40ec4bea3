package io.github.cnl.reach;

import java.util.Arrays;

/**
 * The exogenous situations actually observed: postures and the positions their end effector was
 * seen at, in the order they came (the training data first, then every execution of the closed
 * loop). Positions are data, not a model's output: an anchor taken from here is exact. Searches
 * answer as linear scans in order would, ties going to the earlier situation: the positions' search
 * goes through a k-d tree grown as situations come ({@link KdIndex}), the postures' through a
 * branch-free scan of them kept joint by joint ({@link PostureColumns}). Not thread-safe.
 */
final class SampleStore implements ObservationLearner {

    private static final int INITIAL_CAPACITY = 64;

    private final int joints;
    private final int dimension;
    private double[] postures;
    private double[] wrapped;
    private double[] positions;
    private int size;
    private final KdIndex positionIndex;
    private final PostureColumns postureColumns;
    private boolean indexed = true;

    /**
     * An empty store.
     *
     * @param joints the number of joints n of the postures, &ge; 1
     * @param taskDimension the number of coordinates d of the positions, &ge; 1
     * @throws IllegalArgumentException if a count is below 1
     */
    public SampleStore(int joints, int taskDimension) {
        if (joints < 1) {
            throw new IllegalArgumentException("joints must be >= 1, got " + joints);
        }
        if (taskDimension < 1) {
            throw new IllegalArgumentException("taskDimension must be >= 1, got " + taskDimension);
        }
        this.joints = joints;
        this.dimension = taskDimension;
        this.postures = new double[INITIAL_CAPACITY * joints];
        this.wrapped = new double[INITIAL_CAPACITY * joints];
        this.positions = new double[INITIAL_CAPACITY * taskDimension];
        this.positionIndex = new KdIndex(taskDimension);
        this.postureColumns = new PostureColumns(joints);
    }

    /**
     * Chooses how searches run; their answers are the same either way.
     *
     * @param useIndex true (the default) for the k-d tree and the postures' columns, false for
     *     plain linear scans
     */
    void useIndex(boolean useIndex) {
        this.indexed = useIndex;
    }

    /** @return the number of joints n of the postures */
    public int joints() {
        return joints;
    }

    /** @return the number of coordinates d of the positions */
    public int taskDimension() {
        return dimension;
    }

    /** @return the number of situations stored */
    public int size() {
        return size;
    }

    /** Stores one observed situation after the others. */
    @Override
    public void learn(double[] posture, double[] position) {
        Vectors.check(posture, joints, "posture");
        Vectors.check(position, dimension, "position");
        if ((size + 1) * joints > postures.length) {
            postures = Arrays.copyOf(postures, postures.length * 2);
            wrapped = Arrays.copyOf(wrapped, wrapped.length * 2);
            positions = Arrays.copyOf(positions, positions.length * 2);
        }
        System.arraycopy(posture, 0, postures, size * joints, joints);
        for (int j = 0; j < joints; j++) {
            wrapped[size * joints + j] = io.github.cnl.tasks.arm.Angles.wrap(posture[j]);
        }
        System.arraycopy(position, 0, positions, size * dimension, dimension);
        postureColumns.append(wrapped, size * joints);
        size++;
    }

    /**
     * @param i a situation index in [0, size)
     * @return a copy of its posture, in radians
     * @throws IndexOutOfBoundsException if {@code i} is out of range
     */
    public double[] posture(int i) {
        java.util.Objects.checkIndex(i, size);
        return Arrays.copyOfRange(postures, i * joints, (i + 1) * joints);
    }

    /**
     * @param i a situation index in [0, size)
     * @return a copy of its observed position
     * @throws IndexOutOfBoundsException if {@code i} is out of range
     */
    public double[] position(int i) {
        java.util.Objects.checkIndex(i, size);
        return Arrays.copyOfRange(positions, i * dimension, (i + 1) * dimension);
    }

    /**
     * The situations whose observed position is nearest to a point of the task space.
     *
     * @param point d finite coordinates (not modified)
     * @param k how many to return, &ge; 1
     * @return the indices of the min(k, size) nearest, nearest first
     * @throws IllegalArgumentException if the point is malformed or {@code k < 1}
     * @throws IllegalStateException if the store is empty
     */
    public int[] nearestPositions(double[] point, int k) {
        Vectors.check(point, dimension, "point");
        if (k < 1) {
            throw new IllegalArgumentException("k must be >= 1, got " + k);
        }
        requireData();
        NearestSelection selection = new NearestSelection(Math.min(k, size));
        selection.reset(selection.capacity());
        nearestPositions(point, selection);
        int[] out = new int[selection.size()];
        for (int r = 0; r < out.length; r++) {
            out[r] = selection.index(r);
        }
        return out;
    }

    /**
     * Fills a selection with the situations nearest to a point of the task space.
     *
     * @param point d coordinates, checked by the caller
     * @param selection reset by the caller to the k wanted (modified)
     */
    void nearestPositions(double[] point, NearestSelection selection) {
        if (indexed) {
            positionIndex.nearest(positions, size, point, selection);
            return;
        }
        for (int i = 0; i < size; i++) {
            int base = i * dimension;
            double s = 0;
            for (int c = 0; c < dimension; c++) {
                double d = positions[base + c] - point[c];
                s += d * d;
            }
            selection.offer(s, i);
        }
    }

    /**
     * Fills a selection with the situations whose posture is nearest to a posture (wrapped joint
     * differences, {@link JointSpace}).
     *
     * @param posture n angles, each wrapped into [−π, π) by the caller
     * @param selection reset by the caller to the k wanted (modified)
     */
    void nearestPostures(double[] posture, NearestSelection selection) {
        if (indexed) {
            postureColumns.nearest(posture, selection);
            return;
        }
        for (int i = 0; i < size; i++) {
            double bound = selection.bound();
            double s = JointSpace.distanceSquared(wrapped, i, posture, bound);
            if (s < bound) {
                selection.offer(s, i);
            }
        }
    }

    /**
     * @return the postures, flat, n per situation, every angle wrapped into [−π, π) (the store's
     *     own array: not to be modified)
     */
    double[] wrappedPosturesView() {
        return wrapped;
    }

    /** @return the positions, flat, d per situation (the store's own array: not to be modified) */
    double[] positionsView() {
        return positions;
    }

    /** @throws IllegalStateException if the store is empty */
    void requireData() {
        if (size == 0) {
            throw new IllegalStateException("the sample store is empty: learn at least one situation first");
        }
    }

    @Override
    public String toString() {
        return "SampleStore[joints=" + joints + ", taskDimension=" + dimension + ", size=" + size + "]";
    }
}
