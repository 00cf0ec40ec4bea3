package io.github.cnl.reach;

import io.github.cnl.core.ContextLearner;
import io.github.cnl.core.LearnerConfig;
import io.github.cnl.core.LearnerOptions;
import io.github.cnl.core.LearnerStatistics;
import io.github.cnl.core.SeededRandom;
import io.github.cnl.tasks.arm.AngleUnit;
import io.github.cnl.tasks.arm.Angles;
import java.util.Objects;
import java.util.function.UnaryOperator;

/**
 * The forward model θ → x of an arm learnt by context agents: one {@link ContextLearner} of d
 * outputs whose perceptions are the n joint angles and whose oracle is the d coordinates of the end
 * effector, each exogenous situation the observed position of a posture. A context's d affine
 * models are then the d rows of a local Jacobian, valid over one box.
 *
 * <p>Angles enter the learner wrapped to [−π, π) and in the settings' {@link AngleUnit}: every
 * joint is an angle on the circle (θ<sub>1</sub> is drawn on the whole of it) and the position is
 * 2π-periodic in each, so wrapping loses nothing; a validity box never straddles the seam at ±π,
 * and {@link ContextJacobian} pools contexts from both sides of it through wrapped differences.
 *
 * <p>The learner judges a context's prediction good when every coordinate is within the error
 * margin ε (docs/SPECIFICATION.md §8); it is seeded with {@code SeededRandom.derive(seed, 0)}. Not
 * thread-safe.
 */
public final class ForwardModel implements ObservationLearner {

    /**
     * The learner's parameters; the others keep {@link LearnerConfig}'s defaults.
     *
     * @param precisionRange ρ in (0, 1]
     * @param neighborhoodMultiplier k_N, finite and &ge; 0 (0: no cooperation)
     * @param errorMargin ε in length units, finite and &gt; 0, the margin of every coordinate: a
     *     context's prediction is good when each coordinate is within ε
     * @param unit the unit of the angle perceptions
     * @param seed the seed from which the learner's seed is derived
     */
    public record Settings(double precisionRange, double neighborhoodMultiplier, double errorMargin,
            AngleUnit unit, long seed) {

        /**
         * Validates the values by their declarations ({@link LearnerOptions}), as {@link LearnerConfig} does.
         *
         * @param precisionRange ρ in (0, 1]
         * @param neighborhoodMultiplier k_N, finite and &ge; 0
         * @param errorMargin ε in length units, finite and &gt; 0
         * @param unit the unit of the angle perceptions
         * @param seed the seed from which the learner's seed is derived
         * @throws IllegalArgumentException naming the first value out of its range
         */
        public Settings {
            Objects.requireNonNull(unit, "unit");
            LearnerOptions.PRECISION_RANGE.check(precisionRange);
            LearnerOptions.NEIGHBORHOOD_MULTIPLIER.check(neighborhoodMultiplier);
            LearnerOptions.ERROR_MARGIN.check(errorMargin);
        }

        /**
         * {@return the paper's ρ = 3 %, ε = 1 length unit, angles in centiradians, and no cooperation}
         *
         * @param seed the seed from which the learner's seed is derived
         */
        public static Settings defaults(long seed) {
            return new Settings(LearnerConfig.DEFAULT_PRECISION_RANGE, 0, 1, AngleUnit.CENTIRADIAN, seed);
        }

        /**
         * {@return these settings with {@code kN}}
         *
         * @param kN another neighbourhood multiplier, finite and &ge; 0
         */
        public Settings withNeighborhoodMultiplier(double kN) {
            return new Settings(precisionRange, kN, errorMargin, unit, seed);
        }

        LearnerConfig config(int joints, int outputs) {
            return LearnerConfig.builder().perceptions(joints).outputs(outputs).precisionRange(precisionRange)
                    .neighborhoodMultiplier(neighborhoodMultiplier).errorMargin(errorMargin)
                    .seed(SeededRandom.derive(seed, 0)).build();
        }
    }

    private final int joints;
    private final int dimension;
    private final Settings settings;
    private final ContextLearner learner;
    private final ContextMirror mirror;
    private final double[] perceptions;

    /**
     * A forward model that has learnt nothing yet.
     *
     * @param joints the number of joints n, &ge; 1
     * @param taskDimension the number of coordinates d, &ge; 1
     * @param settings the learner's parameters
     * @throws IllegalArgumentException if a count is below 1
     */
    public ForwardModel(int joints, int taskDimension, Settings settings) {
        this(joints, taskDimension, settings, UnaryOperator.identity());
    }

    /**
     * A forward model that has learnt nothing yet, whose learner has options beyond its parameters.
     *
     * @param joints the number of joints n, &ge; 1
     * @param taskDimension the number of coordinates d, &ge; 1
     * @param settings the learner's parameters
     * @param options sets the learner's options beyond those parameters (the update's weighting, the
     *     neighbourhood cap) on the configuration they give; it must keep n perceptions and d outputs
     * @throws IllegalArgumentException if a count is below 1 or the options change the perceptions
     *     or outputs
     */
    public ForwardModel(int joints, int taskDimension, Settings settings, UnaryOperator<LearnerConfig> options) {
        if (joints < 1) {
            throw new IllegalArgumentException("joints must be >= 1, got " + joints);
        }
        if (taskDimension < 1) {
            throw new IllegalArgumentException("taskDimension must be >= 1, got " + taskDimension);
        }
        this.settings = Objects.requireNonNull(settings, "settings");
        this.joints = joints;
        this.dimension = taskDimension;
        this.learner = new ContextLearner(settings.config(joints, taskDimension).withOptions(options));
        this.mirror = new ContextMirror(learner, settings.unit());
        this.perceptions = new double[joints];
    }

    /**
     * A forward model of a learner restored from its state (a reacher's file), which continues as
     * the saved one would have.
     *
     * @param settings the learner's parameters it was made with (its angle unit is read)
     * @param learner the restored learner: n perceptions (the joint angles), d outputs
     * @throws IllegalArgumentException if the learner has fewer than 1 perception or output
     */
    ForwardModel(Settings settings, ContextLearner learner) {
        this.settings = Objects.requireNonNull(settings, "settings");
        this.learner = Objects.requireNonNull(learner, "learner");
        this.joints = learner.perceptions();
        this.dimension = learner.outputs();
        this.mirror = new ContextMirror(learner, settings.unit());
        this.perceptions = new double[joints];
    }

    /** @return the learner's complete state, for its file */
    io.github.cnl.core.LearnerState exportState() {
        return learner.exportState();
    }

    /** {@return the number of joints n} */
    public int joints() {
        return joints;
    }

    /** {@return the number of coordinates d} */
    public int taskDimension() {
        return dimension;
    }

    /** {@return the learner's parameters} */
    public Settings settings() {
        return settings;
    }

    /** Learns the situation: one learning cycle of the learner, whose oracle is the whole position. */
    @Override
    public void learn(double[] posture, double[] position) {
        Vectors.check(posture, joints, "posture");
        Vectors.check(position, dimension, "position");
        double[] p = perceive(posture);
        learner.learn(p, position);
        mirror.cycleEnded(p);
    }

    /**
     * The learnt model's prediction (the answering context's d models, docs/SPECIFICATION.md §6).
     *
     * @param posture n finite angles in radians (not modified)
     * @return the predicted position, d coordinates
     * @throws IllegalArgumentException if the posture is malformed
     * @throws IllegalStateException if nothing was learnt yet
     */
    public double[] predict(double[] posture) {
        Vectors.check(posture, joints, "posture");
        return learner.predictAll(perceive(posture));
    }

    /** {@return the number of situations learnt} */
    public long learningCycles() {
        return learner.statistics().learningCycles();
    }

    /** {@return the learner's counters} */
    public LearnerStatistics statistics() {
        return learner.statistics();
    }

    /** {@return the learner's configuration: n perceptions, d outputs} */
    public LearnerConfig config() {
        return learner.config();
    }

    /**
     * What the contexts hold now.
     *
     * @return an immutable view of the contexts: centres, values and local Jacobians
     */
    ContextCloud contexts() {
        return mirror.copy();
    }

    /** @return the live view of the contexts, which later learning changes */
    ContextMirror mirror() {
        return mirror;
    }

    private double[] perceive(double[] posture) {
        for (int j = 0; j < joints; j++) {
            perceptions[j] = settings.unit().toUnit(Angles.wrap(posture[j]));
        }
        return perceptions;
    }

    @Override
    public String toString() {
        return "ForwardModel[joints=" + joints + ", taskDimension=" + dimension + ", " + settings + "]";
    }
}
