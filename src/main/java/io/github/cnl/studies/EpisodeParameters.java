package io.github.cnl.studies;

import io.github.cnl.core.LearnerConfig;
import io.github.cnl.core.LearnerOptions;
import io.github.cnl.tasks.Protocol;
import io.github.cnl.tasks.arm.AngleUnit;
import io.github.cnl.tasks.arm.ArmTask;
import io.github.cnl.tasks.arm.GoalSampling;
import io.github.cnl.tasks.arm.PlanarArm;
import java.util.Objects;

/**
 * The parameters of one learning episode of the arm study (docs/SPECIFICATION.md §11): the arm, the
 * learner's parameters, the protocol and the seed. Immutable, validated by {@link #builder()} and
 * by the canonical constructor alike.
 *
 * @param joints the number of joints n of an arm of equal segments, at least 2
 * @param armLength the stretched length L of the arm, finite and &gt; 0
 * @param precisionRange the learner's ρ, in (0, 1]
 * @param neighborhoodMultiplier the learner's k<sub>N</sub>, finite and &ge; 0 (0: no cooperation)
 * @param errorMargin the learner's ε, finite and &gt; 0, in hundredths of a radian
 * @param endogenousWeight the learner's w<sub>endo</sub>, in [{@value LearnerConfig#MIN_WEIGHT}, 1)
 * @param trainingCycles the number of exogenous learning situations, at least 1
 * @param exploitationCycles the number of goals asked for, at least 1
 * @param goals how the goals are drawn in the reachable zone
 * @param seed the seed from which every random stream of the episode is derived
 */
public record EpisodeParameters(
        int joints,
        double armLength,
        double precisionRange,
        double neighborhoodMultiplier,
        double errorMargin,
        double endogenousWeight,
        int trainingCycles,
        int exploitationCycles,
        GoalSampling goals,
        long seed) {

    /**
     * Validates every parameter; the messages name the parameter and the accepted range.
     *
     * @param joints the number of joints n of an arm of equal segments, at least 2
     * @param armLength the stretched length L of the arm, finite and &gt; 0
     * @param precisionRange the learner's ρ, in (0, 1]
     * @param neighborhoodMultiplier the learner's k<sub>N</sub>, finite and &ge; 0 (0: no cooperation)
     * @param errorMargin the learner's ε, finite and &gt; 0, in hundredths of a radian
     * @param endogenousWeight the learner's w<sub>endo</sub>, in [{@value LearnerConfig#MIN_WEIGHT}, 1)
     * @param trainingCycles the number of exogenous learning situations, at least 1
     * @param exploitationCycles the number of goals asked for, at least 1
     * @param goals how the goals are drawn in the reachable zone
     * @param seed the seed from which every random stream of the episode is derived
     * @throws IllegalArgumentException naming the first parameter out of its range
     */
    public EpisodeParameters {
        checkJoints(joints);
        checkArmLength(armLength);
        LearnerOptions.PRECISION_RANGE.check(precisionRange);
        LearnerOptions.NEIGHBORHOOD_MULTIPLIER.check(neighborhoodMultiplier);
        LearnerOptions.ERROR_MARGIN.check(errorMargin);
        LearnerOptions.ENDOGENOUS_WEIGHT.check(endogenousWeight);
        checkTrainingCycles(trainingCycles);
        checkExploitationCycles(exploitationCycles);
        Objects.requireNonNull(goals, "goals");
    }

    /**
     * {@return a builder with the paper's defaults: 3 joints, L = 50, ρ = 0.03, k<sub>N</sub> = 0,
     *     ε = 1, w<sub>endo</sub> = 0.1, 1000 training and 200 exploitation cycles, goals uniform over
     *     the area, seed 0}
     */
    public static Builder builder() {
        return new Builder();
    }

    /** {@return a builder holding these parameters} */
    public Builder toBuilder() {
        return new Builder()
                .joints(joints)
                .armLength(armLength)
                .precisionRange(precisionRange)
                .neighborhoodMultiplier(neighborhoodMultiplier)
                .errorMargin(errorMargin)
                .endogenousWeight(endogenousWeight)
                .trainingCycles(trainingCycles)
                .exploitationCycles(exploitationCycles)
                .goals(goals)
                .seed(seed);
    }

    /**
     * {@return these parameters with another seed}
     *
     * @param newSeed the seed of the new parameters
     */
    public EpisodeParameters withSeed(long newSeed) {
        return new EpisodeParameters(joints, armLength, precisionRange, neighborhoodMultiplier,
                errorMargin, endogenousWeight, trainingCycles, exploitationCycles, goals, newSeed);
    }

    /**
     * {@return the task of these parameters: a planar arm of {@code joints} equal segments of total
     *     length {@code armLength}, angles in centiradians, goals drawn as {@code goals} says}
     */
    public ArmTask task() {
        return ArmTask.planar(joints, armLength, AngleUnit.CENTIRADIAN, goals);
    }

    /** {@return the protocol of these parameters: their cycle counts, open loop} */
    public Protocol protocol() {
        return new Protocol(trainingCycles, exploitationCycles, 1);
    }

    private static void checkJoints(int joints) {
        if (joints < 2) {
            throw new IllegalArgumentException("joints must be >= 2 (a redundant arm), got " + joints);
        }
    }

    private static void checkArmLength(double armLength) {
        if (!(armLength > 0) || !Double.isFinite(armLength)) {
            throw new IllegalArgumentException("armLength must be finite and > 0, got " + armLength);
        }
    }

    private static void checkTrainingCycles(int cycles) {
        if (cycles < 1) {
            throw new IllegalArgumentException("trainingCycles must be >= 1, got " + cycles);
        }
    }

    private static void checkExploitationCycles(int cycles) {
        if (cycles < 1) {
            throw new IllegalArgumentException("exploitationCycles must be >= 1, got " + cycles);
        }
    }

    /**
     * Builds {@link EpisodeParameters}, starting from the paper's defaults. Each setter checks its
     * argument at once and throws {@link IllegalArgumentException} naming it.
     */
    public static final class Builder {
        private int joints = 3;
        private double armLength = PlanarArm.DEFAULT_TOTAL_LENGTH;
        private double precisionRange = LearnerOptions.PRECISION_RANGE.defaultValue();
        private double neighborhoodMultiplier = LearnerOptions.NEIGHBORHOOD_MULTIPLIER.defaultValue();
        private double errorMargin = LearnerOptions.ERROR_MARGIN.defaultValue();
        private double endogenousWeight = LearnerOptions.ENDOGENOUS_WEIGHT.defaultValue();
        private int trainingCycles = 1000;
        private int exploitationCycles = 200;
        private GoalSampling goals = GoalSampling.AREA;
        private long seed;

        private Builder() {
        }

        /**
         * {@return this builder}
         *
         * @param n the number of joints, at least 2
         */
        public Builder joints(int n) {
            checkJoints(n);
            this.joints = n;
            return this;
        }

        /**
         * {@return this builder}
         *
         * @param length the stretched length of the arm, finite and &gt; 0
         */
        public Builder armLength(double length) {
            checkArmLength(length);
            this.armLength = length;
            return this;
        }

        /**
         * {@return this builder}
         *
         * @param rho ρ in (0, 1]
         */
        public Builder precisionRange(double rho) {
            this.precisionRange = LearnerOptions.PRECISION_RANGE.check(rho);
            return this;
        }

        /**
         * {@return this builder}
         *
         * @param kN k<sub>N</sub>, finite and &ge; 0
         */
        public Builder neighborhoodMultiplier(double kN) {
            this.neighborhoodMultiplier = LearnerOptions.NEIGHBORHOOD_MULTIPLIER.check(kN);
            return this;
        }

        /**
         * {@return this builder}
         *
         * @param margin ε, finite and &gt; 0
         */
        public Builder errorMargin(double margin) {
            this.errorMargin = LearnerOptions.ERROR_MARGIN.check(margin);
            return this;
        }

        /**
         * {@return this builder}
         *
         * @param w w<sub>endo</sub> in [{@value LearnerConfig#MIN_WEIGHT}, 1)
         */
        public Builder endogenousWeight(double w) {
            this.endogenousWeight = LearnerOptions.ENDOGENOUS_WEIGHT.check(w);
            return this;
        }

        /**
         * {@return this builder}
         *
         * @param cycles the number of training cycles, at least 1
         */
        public Builder trainingCycles(int cycles) {
            checkTrainingCycles(cycles);
            this.trainingCycles = cycles;
            return this;
        }

        /**
         * {@return this builder}
         *
         * @param cycles the number of exploitation cycles, at least 1
         */
        public Builder exploitationCycles(int cycles) {
            checkExploitationCycles(cycles);
            this.exploitationCycles = cycles;
            return this;
        }

        /**
         * {@return this builder}
         *
         * @param sampling how goals are drawn
         */
        public Builder goals(GoalSampling sampling) {
            this.goals = Objects.requireNonNull(sampling, "goals");
            return this;
        }

        /**
         * {@return this builder}
         *
         * @param seed the seed of the episode
         */
        public Builder seed(long seed) {
            this.seed = seed;
            return this;
        }

        /** {@return the parameters} */
        public EpisodeParameters build() {
            return new EpisodeParameters(joints, armLength, precisionRange, neighborhoodMultiplier,
                    errorMargin, endogenousWeight, trainingCycles, exploitationCycles, goals, seed);
        }
    }
}
