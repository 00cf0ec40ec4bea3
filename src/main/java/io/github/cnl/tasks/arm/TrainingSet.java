package io.github.cnl.tasks.arm;

import io.github.cnl.core.SeededRandom;
import io.github.cnl.tasks.Episode;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.Collections;
import java.util.List;
import java.util.Objects;

/**
 * The training data of an inverse model: postures of a {@link PlanarArm}, in radians, and the end
 * points the arm reaches with them. Every method of a comparison is trained on the same instance,
 * so that they differ by what they do with the data and not by the data.
 *
 * <p>Immutable: the postures are copied in and copied out.
 */
public final class TrainingSet {

    private final PlanarArm arm;
    private final double[][] postures;
    private final double[] xs;
    private final double[] ys;

    /**
     * A training set made of the given postures and the end points {@code arm} reaches with them.
     *
     * @param arm the arm the postures belong to
     * @param postures at least one posture, each of {@code arm.joints()} finite angles in radians
     * @throws IllegalArgumentException if there is no posture, or one has the wrong length or a
     *     non-finite angle
     */
    public TrainingSet(PlanarArm arm, List<double[]> postures) {
        this.arm = Objects.requireNonNull(arm, "arm");
        Objects.requireNonNull(postures, "postures");
        if (postures.isEmpty()) {
            throw new IllegalArgumentException("postures must hold >= 1 posture, got 0");
        }
        int n = arm.joints();
        int size = postures.size();
        this.postures = new double[size][];
        this.xs = new double[size];
        this.ys = new double[size];
        for (int i = 0; i < size; i++) {
            double[] posture = Objects.requireNonNull(postures.get(i), "posture " + i);
            if (posture.length != n) {
                throw new IllegalArgumentException(
                        "posture " + i + " must have " + n + " angles, got " + posture.length);
            }
            for (int k = 0; k < n; k++) {
                if (!Double.isFinite(posture[k])) {
                    throw new IllegalArgumentException(
                            "posture " + i + " angle " + k + " must be finite, got " + posture[k]);
                }
            }
            this.postures[i] = posture.clone();
            Point2 end = arm.endEffector(posture);
            xs[i] = end.x();
            ys[i] = end.y();
        }
    }

    /**
     * Draws {@code size} postures from an exploration.
     *
     * @param arm the arm
     * @param exploration the source of postures; advanced by {@code size} postures
     * @param size the number of postures, at least 1
     * @return the training set
     * @throws IllegalArgumentException if {@code size < 1}
     */
    public static TrainingSet explore(PlanarArm arm, Exploration exploration, int size) {
        Objects.requireNonNull(arm, "arm");
        Objects.requireNonNull(exploration, "exploration");
        if (size < 1) {
            throw new IllegalArgumentException("size must be >= 1, got " + size);
        }
        List<double[]> postures = new ArrayList<>(size);
        for (int i = 0; i < size; i++) {
            postures.add(exploration.nextPosture());
        }
        return new TrainingSet(arm, postures);
    }

    /**
     * The training postures of the learning episode with seed {@code episodeSeed}: the
     * first {@code size} postures of {@code new Exploration(arm.joints(), new SeededRandom(
     * SeededRandom.derive(episodeSeed, Episode.EXPLORATION_STREAM)))}, the stream the paper's
     * episode (the command line's {@code run}) learns from.
     *
     * @param arm the arm
     * @param size the number of postures, at least 1
     * @param episodeSeed the episode's seed
     * @return the training set
     * @throws IllegalArgumentException if {@code size < 1}
     */
    public static TrainingSet forEpisode(PlanarArm arm, int size, long episodeSeed) {
        Objects.requireNonNull(arm, "arm");
        SeededRandom rng = new SeededRandom(SeededRandom.derive(episodeSeed, Episode.EXPLORATION_STREAM));
        return explore(arm, new Exploration(arm.joints(), rng), size);
    }

    /** {@return the arm the postures belong to} */
    public PlanarArm arm() {
        return arm;
    }

    /** {@return the number of joints of each posture} */
    public int joints() {
        return arm.joints();
    }

    /** {@return the number of postures} */
    public int size() {
        return postures.length;
    }

    /**
     * {@return a copy of posture {@code i}, in radians}
     *
     * @param i a posture index in {@code [0, size())}
     */
    public double[] posture(int i) {
        return postures[i].clone();
    }

    /** {@return copies of all postures, in training order} */
    public List<double[]> postures() {
        List<double[]> copy = new ArrayList<>(postures.length);
        for (double[] p : postures) {
            copy.add(p.clone());
        }
        return Collections.unmodifiableList(copy);
    }

    /**
     * {@return the end point of posture {@code i}}
     *
     * @param i a posture index in {@code [0, size())}
     */
    public Point2 endPoint(int i) {
        return new Point2(xs[i], ys[i]);
    }

    /** {@return the end points of all postures, in training order} */
    public List<Point2> endPoints() {
        List<Point2> points = new ArrayList<>(postures.length);
        for (int i = 0; i < postures.length; i++) {
            points.add(endPoint(i));
        }
        return Collections.unmodifiableList(points);
    }

    /** {@return a copy of the end points' x coordinates, in training order} */
    public double[] endXs() {
        return xs.clone();
    }

    /** {@return a copy of the end points' y coordinates, in training order} */
    public double[] endYs() {
        return ys.clone();
    }

    /**
     * Two training sets are equal when they hold the same postures in the same order, for equal
     * arms (the same segment lengths).
     */
    @Override
    public boolean equals(Object o) {
        return o instanceof TrainingSet t && arm.equals(t.arm) && Arrays.deepEquals(postures, t.postures);
    }

    @Override
    public int hashCode() {
        return Arrays.deepHashCode(postures);
    }

    @Override
    public String toString() {
        return "TrainingSet[joints=" + arm.joints() + ", size=" + postures.length + "]";
    }
}
