package io.github.cnl.tasks.reach;

import io.github.cnl.core.ContextLearner;
import io.github.cnl.core.LearnerConfig;
import io.github.cnl.core.LearnerStatistics;
import io.github.cnl.core.SeededRandom;
import io.github.cnl.tasks.arm.AngleUnit;
import io.github.cnl.tasks.arm.Angles;
import java.util.ArrayList;
import java.util.List;
import java.util.Objects;

/**
 * The forward model θ → x of an arm learnt by context agents: perceptions are the n joint angles,
 * outputs the d coordinates of the end effector, each exogenous situation the observed position of
 * a posture. A context's affine model is then a row of a local Jacobian.
 *
 * <p>Angles enter the learners wrapped to [−π, π) and in the settings' {@link AngleUnit}: every
 * joint is an angle on the circle (θ<sub>1</sub> is drawn on the whole of it) and the position is
 * 2π-periodic in each, so wrapping loses nothing; a validity box never straddles the seam at ±π,
 * and {@link ContextJacobian} pools contexts from both sides of it through wrapped differences.
 *
 * <p>Today the learner has one output, so there is one {@link ContextLearner} per task coordinate,
 * all fed the same situations, learner i seeded with {@code SeededRandom.derive(seed, i)}. Not
 * thread-safe.
 */
public final class ForwardModel implements ObservationLearner {

    /**
     * The learners' parameters; the others keep {@link LearnerConfig}'s defaults.
     *
     * @param precisionRange ρ in (0, 1]
     * @param neighborhoodMultiplier k_N, finite and &ge; 0 (0: no cooperation)
     * @param errorMargin ε in length units, finite and &gt; 0: a context's prediction of a
     *     coordinate is good within ε
     * @param unit the unit of the angle perceptions
     * @param seed the seed from which each output's learner seed is derived
     */
    public record Settings(double precisionRange, double neighborhoodMultiplier, double errorMargin,
            AngleUnit unit, long seed) {

        /**
         * Validates the values as {@link LearnerConfig} does.
         *
         * @param precisionRange ρ in (0, 1]
         * @param neighborhoodMultiplier k_N, finite and &ge; 0
         * @param errorMargin ε in length units, finite and &gt; 0
         * @param unit the unit of the angle perceptions
         * @param seed the seed of the learners
         * @throws IllegalArgumentException naming the first value out of its range
         */
        public Settings {
            Objects.requireNonNull(unit, "unit");
            LearnerConfig.builder().perceptions(1).precisionRange(precisionRange)
                    .neighborhoodMultiplier(neighborhoodMultiplier).errorMargin(errorMargin).build();
        }

        /**
         * @param seed the learners' seed
         * @return the paper's ρ = 3 %, ε = 1 length unit, angles in centiradians, and no cooperation
         */
        public static Settings defaults(long seed) {
            return new Settings(LearnerConfig.DEFAULT_PRECISION_RANGE, 0, 1, AngleUnit.CENTIRADIAN, seed);
        }

        /**
         * @param kN another neighbourhood multiplier, finite and &ge; 0
         * @return these settings with {@code kN}
         */
        public Settings withNeighborhoodMultiplier(double kN) {
            return new Settings(precisionRange, kN, errorMargin, unit, seed);
        }

        LearnerConfig config(int joints, int output) {
            return LearnerConfig.builder().perceptions(joints).precisionRange(precisionRange)
                    .neighborhoodMultiplier(neighborhoodMultiplier).errorMargin(errorMargin)
                    .seed(SeededRandom.derive(seed, output)).build();
        }
    }

    private final int joints;
    private final Settings settings;
    private final List<ContextLearner> learners = new ArrayList<>();
    private final List<ContextMirror> mirrors = new ArrayList<>();
    private final long[] comparedVersions;
    private boolean shared;
    private final double[] perceptions;

    /**
     * A forward model that has learnt nothing yet.
     *
     * @param joints the number of joints n, &ge; 1
     * @param taskDimension the number of coordinates d, &ge; 1
     * @param settings the learners' parameters
     * @throws IllegalArgumentException if a count is below 1
     */
    public ForwardModel(int joints, int taskDimension, Settings settings) {
        if (joints < 1) {
            throw new IllegalArgumentException("joints must be >= 1, got " + joints);
        }
        if (taskDimension < 1) {
            throw new IllegalArgumentException("taskDimension must be >= 1, got " + taskDimension);
        }
        this.settings = Objects.requireNonNull(settings, "settings");
        this.joints = joints;
        for (int i = 0; i < taskDimension; i++) {
            ContextLearner learner = new ContextLearner(settings.config(joints, i));
            learners.add(learner);
            mirrors.add(new ContextMirror(learner, settings.unit()));
        }
        this.perceptions = new double[joints];
        this.comparedVersions = new long[taskDimension];
        java.util.Arrays.fill(comparedVersions, -1);
    }

    /** @return the number of joints n */
    public int joints() {
        return joints;
    }

    /** @return the number of coordinates d */
    public int taskDimension() {
        return learners.size();
    }

    /** @return the learners' parameters */
    public Settings settings() {
        return settings;
    }

    /** Learns the situation in every output's learner: one learning cycle each. */
    @Override
    public void learn(double[] posture, double[] position) {
        Vectors.check(posture, joints, "posture");
        Vectors.check(position, learners.size(), "position");
        double[] p = perceive(posture);
        for (int i = 0; i < learners.size(); i++) {
            learners.get(i).learn(p, position[i]);
            mirrors.get(i).cycleEnded(p);
        }
    }

    /**
     * The learnt model's prediction (each learner's answering context, ALGORITHM.md §5).
     *
     * @param posture n finite angles in radians (not modified)
     * @return the predicted position, d coordinates
     * @throws IllegalArgumentException if the posture is malformed
     * @throws IllegalStateException if nothing was learnt yet
     */
    public double[] predict(double[] posture) {
        Vectors.check(posture, joints, "posture");
        double[] p = perceive(posture);
        double[] x = new double[learners.size()];
        for (int i = 0; i < x.length; i++) {
            x[i] = learners.get(i).predict(p);
        }
        return x;
    }

    /** @return the number of situations learnt (every output's learner has learnt each of them) */
    public long learningCycles() {
        return learners.get(0).statistics().learningCycles();
    }

    /**
     * @param output a coordinate in [0, d)
     * @return the counters of that coordinate's learner
     * @throws IndexOutOfBoundsException if {@code output} is out of range
     */
    public LearnerStatistics statistics(int output) {
        return learners.get(output).statistics();
    }

    /**
     * What the contexts of one coordinate's learner hold now.
     *
     * @param output a coordinate in [0, d)
     * @return an immutable view of its contexts
     * @throws IndexOutOfBoundsException if {@code output} is out of range
     */
    public ContextCloud contexts(int output) {
        return mirror(output).copy();
    }

    /**
     * @param output a coordinate in [0, d)
     * @return the live view of its contexts, which later learning changes
     */
    ContextMirror mirror(int output) {
        return mirrors.get(output);
    }

    /**
     * Whether every coordinate's view holds the same contexts' centres (their learners, fed the
     * same situations, made the same contexts: the rule from about 6 joints on without
     * cooperation), so that one neighbour search serves every coordinate.
     *
     * @return whether every view has the centres of the first one, entries as they stand
     */
    boolean sharedCentres() {
        boolean changed = false;
        for (int i = 0; i < mirrors.size(); i++) {
            ContextMirror m = mirror(i);
            changed |= m.version() != comparedVersions[i];
            comparedVersions[i] = m.version();
        }
        if (changed) {
            shared = true;
            for (int i = 1; i < mirrors.size() && shared; i++) {
                shared = mirrors.get(i).sameCentres(mirrors.get(0));
            }
        }
        return shared;
    }

    private double[] perceive(double[] posture) {
        for (int j = 0; j < joints; j++) {
            perceptions[j] = settings.unit().toUnit(Angles.wrap(posture[j]));
        }
        return perceptions;
    }

    @Override
    public String toString() {
        return "ForwardModel[joints=" + joints + ", taskDimension=" + learners.size() + ", " + settings + "]";
    }
}
